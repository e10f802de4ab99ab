#include "annotations_dock.h"

#include "annotations_model.h"

#include "model/live_topology.h"
#include "model/project_validator.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

namespace waymark {

/// Text filter over all columns plus a filter by kind.
class AnnotationsFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void setKind(std::optional<ObjectKind> kind) {
        m_kind = kind;
        invalidateFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
        const QModelIndex first = sourceModel()->index(row, 0, parent);
        if (m_kind && ObjectKind(first.data(AnnotationsModel::RefKindRole).toInt()) != *m_kind)
            return false;
        return QSortFilterProxyModel::filterAcceptsRow(row, parent);
    }

private:
    std::optional<ObjectKind> m_kind;
};

AnnotationsDock::AnnotationsDock(SelectionModel* selection, QWidget* parent)
    : QDockWidget(QStringLiteral("Annotations"), parent)
    , m_selection(selection)
    , m_model(new AnnotationsModel(this))
    , m_proxy(new AnnotationsFilter(this))
    , m_filter(new QLineEdit)
    , m_kind(new QComboBox)
    , m_table(new QTableView)
    , m_problems(new QListWidget)
    , m_checkTimer(new QTimer(this)) {
    setObjectName(QStringLiteral("AnnotationsDock"));
    m_proxy->setSourceModel(m_model);
    m_proxy->setFilterKeyColumn(-1);
    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_proxy->setSortRole(Qt::EditRole);
    m_filter->setPlaceholderText(QStringLiteral("Filter by name, map, floor, tag…"));
    m_filter->setClearButtonEnabled(true);
    m_kind->addItems({QStringLiteral("All"), QStringLiteral("POIs"), QStringLiteral("Switching nodes")});
    m_table->setModel(m_proxy);
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(AnnotationsModel::Name, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->setWordWrap(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(AnnotationsModel::Name, QHeaderView::Stretch);
    m_problems->setWordWrap(true);

    auto* top = new QWidget;
    auto* topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(0, 0, 0, 0);
    auto* filters = new QHBoxLayout;
    filters->addWidget(m_filter, 1);
    filters->addWidget(m_kind);
    topLayout->addLayout(filters);
    topLayout->addWidget(m_table);
    auto* bottom = new QWidget;
    auto* bottomLayout = new QVBoxLayout(bottom);
    bottomLayout->setContentsMargins(0, 0, 0, 0);
    bottomLayout->addWidget(new QLabel(QStringLiteral("Problems")));
    bottomLayout->addWidget(m_problems);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(top);
    split->addWidget(bottom);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    setWidget(split);

    m_checkTimer->setSingleShot(true);
    m_checkTimer->setInterval(250);
    connect(m_checkTimer, &QTimer::timeout, this, &AnnotationsDock::checkNow);
    connect(m_filter, &QLineEdit::textChanged, m_proxy, &QSortFilterProxyModel::setFilterFixedString);
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_proxy->setKind(i == 1   ? std::optional(ObjectKind::Poi)
                         : i == 2 ? std::optional(ObjectKind::SwitchingNode)
                                  : std::nullopt);
    });
    connect(m_table, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
        const int row = m_proxy->mapToSource(index).row();
        Q_EMIT activated(m_model->refAt(row), m_model->mapIdAt(row));
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &AnnotationsDock::tableSelectionChanged);
    connect(m_selection, &SelectionModel::selectionChanged, this, &AnnotationsDock::selectionModelChanged);
    connect(m_problems, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
        const ObjectRef ref{ObjectKind(item->data(Qt::UserRole).toInt()),
                            item->data(Qt::UserRole + 1).toString()};
        Q_EMIT activated(ref, QString());
    });
}

void AnnotationsDock::setDocument(Document* document) {
    if (m_document)
        disconnect(m_document, nullptr, m_checkTimer, nullptr);
    m_document = document;
    m_model->setDocument(document);
    if (m_document)
        connect(m_document, &Document::changed, m_checkTimer, qOverload<>(&QTimer::start));
    checkNow();
}

void AnnotationsDock::setTopology(LiveTopology* topology) {
    if (m_topology)
        disconnect(m_topology, nullptr, m_checkTimer, nullptr);
    m_topology = topology;
    if (m_topology)
        connect(m_topology, &LiveTopology::topologyChanged, m_checkTimer, qOverload<>(&QTimer::start));
    m_checkTimer->start();
}

void AnnotationsDock::checkNow() {
    m_checkTimer->stop();
    m_problems->clear();
    if (!m_document)
        return;
    const Project& project = m_document->project();
    std::vector<Problem> problems = validateProject(project);
    if (m_topology)
        for (const Problem& p : m_topology->problems())
            if (std::find(problems.begin(), problems.end(), p) == problems.end())
                problems.push_back(p);
    for (const Problem& p : problems) {
        auto* item = new QListWidgetItem(p.toString(project), m_problems);
        item->setData(Qt::UserRole, int(p.kind));
        item->setData(Qt::UserRole + 1, p.id);
        item->setForeground(p.severity == Problem::Severity::Error ? QColor(176, 16, 16)
                                                                   : QColor(150, 100, 0));
    }
    if (m_problems->count() == 0)
        new QListWidgetItem(QStringLiteral("No problems found."), m_problems);
}

void AnnotationsDock::tableSelectionChanged() {
    if (m_syncing)
        return;
    QList<ObjectRef> refs;
    for (const QModelIndex& index : m_table->selectionModel()->selectedRows()) {
        const ObjectRef ref = m_model->refAt(m_proxy->mapToSource(index).row());
        if (!refs.contains(ref))
            refs << ref;
    }
    m_syncing = true;
    m_selection->setSelection(refs);
    m_syncing = false;
}

void AnnotationsDock::selectionModelChanged() {
    if (m_syncing)
        return;
    m_syncing = true;
    QItemSelection rows;
    for (const ObjectRef& ref : m_selection->selected())
        for (int row : m_model->rowsOf(ref)) {
            const QModelIndex index = m_proxy->mapFromSource(m_model->index(row, 0));
            if (index.isValid())
                rows.select(index, index.siblingAtColumn(AnnotationsModel::ColumnCount - 1));
        }
    m_table->selectionModel()->select(rows, QItemSelectionModel::ClearAndSelect);
    m_syncing = false;
}

} // namespace waymark
