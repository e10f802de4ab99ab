#include "schedule_editor.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTimeEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace waymark {

namespace {

const char* const kDays[] = {"Mo", "Tu", "We", "Th", "Fr", "Sa", "Su"};
enum Role { KindRole = Qt::UserRole + 1, IdRole };

QTime timeOf(int minute) {
    return minute >= 1440 ? QTime(23, 59) : QTime(minute / 60, minute % 60);
}

} // namespace

ScheduleEditor::ScheduleEditor(Document* document, QWidget* parent)
    : QDialog(parent)
    , m_document(document)
    , m_list(new QListWidget(this))
    , m_name(new QLineEdit(this))
    , m_windows(new QTableWidget(0, ColumnCount, this))
    , m_assigned(new QTreeWidget(this))
    , m_problem(new QLabel(this)) {
    setWindowTitle(tr("Edge-cost schedules"));
    setObjectName(QStringLiteral("ScheduleEditor"));
    auto* add = new QPushButton(tr("Add"), this);
    auto* remove = new QPushButton(tr("Remove"), this);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(new QLabel(tr("Schedules"), this));
    leftLayout->addWidget(m_list, 1);
    auto* listButtons = new QHBoxLayout;
    listButtons->addWidget(add);
    listButtons->addWidget(remove);
    leftLayout->addLayout(listButtons);

    QStringList headers;
    for (const char* d : kDays)
        headers << tr(d);
    headers << tr("From") << tr("To") << tr("× time");
    m_windows->setHorizontalHeaderLabels(headers);
    m_windows->verticalHeader()->hide();
    for (int c = FirstDay; c < From; ++c)
        m_windows->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    m_windows->horizontalHeader()->setSectionResizeMode(From, QHeaderView::ResizeToContents);
    m_windows->horizontalHeader()->setSectionResizeMode(To, QHeaderView::ResizeToContents);
    m_windows->horizontalHeader()->setSectionResizeMode(Multiplier, QHeaderView::Stretch);
    m_windows->setToolTip(tr("Between From and To on the ticked days, travel takes “× time” as long"));
    auto* addWindowButton = new QPushButton(tr("Add window"), this);
    auto* removeWindowButton = new QPushButton(tr("Remove window"), this);
    m_assigned->setHeaderLabels({tr("Applies to")});
    m_assigned->setRootIsDecorated(true);
    m_problem->setStyleSheet(QStringLiteral("color: #b01010"));
    m_problem->setWordWrap(true);

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    auto* nameRow = new QHBoxLayout;
    nameRow->addWidget(new QLabel(tr("Name"), this));
    nameRow->addWidget(m_name, 1);
    rightLayout->addLayout(nameRow);
    rightLayout->addWidget(m_windows, 2);
    auto* windowButtons = new QHBoxLayout;
    windowButtons->addWidget(addWindowButton);
    windowButtons->addWidget(removeWindowButton);
    windowButtons->addStretch(1);
    rightLayout->addLayout(windowButtons);
    rightLayout->addWidget(m_problem);
    rightLayout->addWidget(m_assigned, 1);

    auto* splitter = new QSplitter(this);
    splitter->addWidget(left);
    splitter->addWidget(right);
    splitter->setStretchFactor(1, 3);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter, 1);
    layout->addWidget(close);
    resize(760, 520);

    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(add, &QPushButton::clicked, this, [this] { addSchedule(); });
    connect(remove, &QPushButton::clicked, this, &ScheduleEditor::removeCurrent);
    connect(addWindowButton, &QPushButton::clicked, this, &ScheduleEditor::addWindow);
    connect(removeWindowButton, &QPushButton::clicked, this,
            [this] { removeWindow(m_windows->currentRow()); });
    connect(m_list, &QListWidget::currentRowChanged, this, [this] {
        if (!m_filling)
            showCurrent();
    });
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        if (m_name->isModified() && !m_name->text().trimmed().isEmpty()) {
            m_name->setModified(false);
            commit(tr("name"));
        }
    });
    connect(m_windows, &QTableWidget::itemChanged, this, [this] {
        if (!m_filling)
            commit(tr("days"));
    });
    connect(m_assigned, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item) {
        if (m_filling || !item->data(0, KindRole).isValid())
            return;
        m_document->setProperty(ObjectKind(item->data(0, KindRole).toInt()), item->data(0, IdRole).toString(),
                                Property::Schedule,
                                item->checkState(0) == Qt::Checked ? currentId() : QString());
    });
    // Follows every change, undo included; later, as the change may come from one of the table's own
    // editors, which the rebuild replaces.
    connect(m_document, &Document::changed, this, [this](const Change& c) {
        if (m_rebuildQueued ||
            !(c.type == Change::Type::ScheduleChanged || c.property == Property::Schedule ||
              c.type != Change::Type::Modified || c.property == Property::Name))
            return;
        m_rebuildQueued = true;
        QMetaObject::invokeMethod(
            this,
            [this] {
                m_rebuildQueued = false;
                rebuildList();
            },
            Qt::QueuedConnection);
    });
    rebuildList();
}

QString ScheduleEditor::currentId() const {
    return m_list->currentItem() ? m_list->currentItem()->data(IdRole).toString() : QString();
}

void ScheduleEditor::selectSchedule(const QString& id) {
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->data(IdRole).toString() == id)
            m_list->setCurrentRow(i);
}

QString ScheduleEditor::addSchedule() {
    EdgeCostSchedule s;
    s.id = m_document->project().uniqueId(QStringLiteral("schedule"));
    s.name = tr("Schedule %1").arg(m_document->project().schedules.size() + 1);
    s.windows = {ScheduleWindow{0x1f, 9 * 60, 10 * 60, 2.0}};
    m_document->setSchedule(s.id, s);
    rebuildList();
    selectSchedule(s.id);
    return s.id;
}

void ScheduleEditor::removeCurrent() {
    if (!currentId().isEmpty())
        m_document->setSchedule(currentId(), std::nullopt);
}

void ScheduleEditor::addWindow() {
    if (currentId().isEmpty())
        return;
    EdgeCostSchedule s = fromTable();
    s.windows.push_back(ScheduleWindow{0x1f, 12 * 60, 13 * 60, 1.5});
    m_document->setSchedule(s.id, s, tr("windows"));
}

void ScheduleEditor::removeWindow(int row) {
    EdgeCostSchedule s = fromTable();
    if (currentId().isEmpty() || row < 0 || row >= int(s.windows.size()))
        return;
    s.windows.erase(s.windows.begin() + row);
    m_document->setSchedule(s.id, s, tr("windows"));
}

void ScheduleEditor::rebuildList() {
    const QString current = currentId();
    m_filling = true;
    m_list->clear();
    for (const EdgeCostSchedule& s : m_document->project().schedules) {
        auto* item = new QListWidgetItem(s.name, m_list);
        item->setData(IdRole, s.id);
    }
    m_filling = false;
    selectSchedule(current);
    if (!m_list->currentItem() && m_list->count() > 0)
        m_list->setCurrentRow(0);
    showCurrent();
}

void ScheduleEditor::showCurrent() {
    const Project& project = m_document->project();
    const EdgeCostSchedule* s = project.schedule(currentId());
    m_filling = true;
    m_name->setEnabled(s);
    m_windows->setEnabled(s);
    m_assigned->setEnabled(s);
    m_name->setText(s ? s->name : QString());
    m_name->setModified(false);
    m_windows->setRowCount(0);
    m_assigned->clear();
    m_problem->clear();
    if (s) {
        m_windows->setRowCount(int(s->windows.size()));
        for (int row = 0; row < int(s->windows.size()); ++row) {
            const ScheduleWindow& w = s->windows[std::size_t(row)];
            for (int day = 1; day <= 7; ++day) {
                auto* cell = new QTableWidgetItem;
                cell->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
                cell->setCheckState(w.appliesOn(day) ? Qt::Checked : Qt::Unchecked);
                m_windows->setItem(row, FirstDay + day - 1, cell);
            }
            for (const auto& [column, minute] :
                 {std::pair{int(From), w.startMinute}, std::pair{int(To), w.endMinute}}) {
                auto* time = new QTimeEdit(timeOf(minute), m_windows);
                time->setDisplayFormat(QStringLiteral("HH:mm"));
                time->setKeyboardTracking(false);
                if (column == To)
                    time->setSpecialValueText(QString()); // 23:59 stands for the end of the day
                connect(time, &QTimeEdit::timeChanged, this, [this] {
                    if (!m_filling)
                        commit(tr("times"));
                });
                m_windows->setCellWidget(row, column, time);
            }
            auto* multiplier = new QDoubleSpinBox(m_windows);
            multiplier->setRange(0.1, 100);
            multiplier->setDecimals(2);
            multiplier->setSingleStep(0.25);
            multiplier->setPrefix(QStringLiteral("× "));
            multiplier->setKeyboardTracking(false);
            multiplier->setValue(w.multiplier);
            connect(multiplier, &QDoubleSpinBox::valueChanged, this, [this] {
                if (!m_filling)
                    commit(tr("multiplier"));
            });
            m_windows->setCellWidget(row, Multiplier, multiplier);
        }
        // What it applies to: the maps by floor, and the connectors.
        const auto addGroup = [&](const QString& title) {
            auto* group = new QTreeWidgetItem(m_assigned, {title});
            group->setFlags(Qt::ItemIsEnabled);
            return group;
        };
        QTreeWidgetItem* maps = addGroup(tr("Maps (their local edges)"));
        for (const LocalMap& m : project.maps) {
            const Floor* floor = project.find<Floor>(m.floorId);
            auto* item = new QTreeWidgetItem(
                maps, {floor ? QStringLiteral("%1 (%2)").arg(m.name, floor->name) : m.name});
            item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
            item->setCheckState(0, m.scheduleId == s->id ? Qt::Checked : Qt::Unchecked);
            item->setData(0, KindRole, int(ObjectKind::Map));
            item->setData(0, IdRole, m.id);
            if (!m.scheduleId.isEmpty() && m.scheduleId != s->id)
                if (const EdgeCostSchedule* other = project.schedule(m.scheduleId))
                    item->setToolTip(0, tr("Now on “%1”; ticking moves it here").arg(other->name));
        }
        QTreeWidgetItem* connectors = addGroup(tr("Connectors (elevators, stairs, ramps)"));
        for (const Connector& c : project.connectors) {
            auto* item = new QTreeWidgetItem(connectors, {c.name});
            item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
            item->setCheckState(0, c.scheduleId == s->id ? Qt::Checked : Qt::Unchecked);
            item->setData(0, KindRole, int(ObjectKind::Connector));
            item->setData(0, IdRole, c.id);
        }
        m_assigned->expandAll();
    }
    m_filling = false;
}

EdgeCostSchedule ScheduleEditor::fromTable() const {
    EdgeCostSchedule s;
    if (const EdgeCostSchedule* current = m_document->project().schedule(currentId()))
        s = *current;
    s.name = m_name->text().trimmed().isEmpty() ? s.name : m_name->text().trimmed();
    s.windows.clear();
    for (int row = 0; row < m_windows->rowCount(); ++row) {
        ScheduleWindow w;
        w.days = 0;
        for (int day = 0; day < 7; ++day)
            if (m_windows->item(row, FirstDay + day) &&
                m_windows->item(row, FirstDay + day)->checkState() == Qt::Checked)
                w.days |= std::uint8_t(1u << day);
        const auto minuteOf = [&](int column) {
            const QTime t = qobject_cast<QTimeEdit*>(m_windows->cellWidget(row, column))->time();
            return column == To && t == QTime(23, 59) ? 1440 : t.hour() * 60 + t.minute();
        };
        w.startMinute = minuteOf(From);
        w.endMinute = minuteOf(To);
        w.multiplier = qobject_cast<QDoubleSpinBox*>(m_windows->cellWidget(row, Multiplier))->value();
        s.windows.push_back(w);
    }
    return s;
}

void ScheduleEditor::commit(const QString& what) {
    if (currentId().isEmpty())
        return;
    const EdgeCostSchedule s = fromTable();
    if (const QString problem = s.problem(); !problem.isEmpty()) {
        m_problem->setText(tr("Not applied: %1").arg(problem));
        return;
    }
    m_problem->clear();
    m_document->setSchedule(s.id, s, what);
}

} // namespace waymark
