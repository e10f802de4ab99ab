#include "find_dialog.h"

#include "live_session.h"

#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMap>
#include <QTabWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace waymark {

namespace {
enum Role { KindRole = Qt::UserRole + 1, IdRole, RobotRole };
constexpr int kMaxResults = 200;
} // namespace

FindDialog::FindDialog(Document* document, LiveSession* live, QWidget* parent)
    : QDialog(parent)
    , m_document(document)
    , m_live(live)
    , m_query(new QLineEdit(this))
    , m_tabs(new QTabWidget(this))
    , m_results(new QListWidget(this))
    , m_directory(new QTreeWidget(this)) {
    setWindowTitle(tr("Find anything"));
    setObjectName(QStringLiteral("FindDialog"));
    m_query->setPlaceholderText(tr("POI, room, department, map, floor, tag or robot…"));
    m_query->setClearButtonEnabled(true);
    m_query->installEventFilter(this);
    m_results->setAlternatingRowColors(true);
    m_directory->setHeaderLabels({tr("Floor / department / room"), tr("Map")});
    m_directory->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_directory->header()->setStretchLastSection(false);
    m_directory->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_tabs->addTab(m_results, tr("Results"));
    m_tabs->addTab(m_directory, tr("Directory"));
    auto* hint = new QLabel(tr("↑ ↓ to pick, Enter to jump, Esc to close"), this);
    hint->setEnabled(false);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_query);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(hint);
    resize(560, 520);

    connect(m_query, &QLineEdit::textChanged, this, [this] {
        m_tabs->setCurrentWidget(m_results);
        refresh();
    });
    connect(m_query, &QLineEdit::returnPressed, this,
            [this] { choose(m_results->currentItem() ? m_results->currentItem() : m_results->item(0)); });
    connect(m_results, &QListWidget::itemActivated, this, &FindDialog::choose);
    connect(m_results, &QListWidget::itemClicked, this, &FindDialog::choose);
    connect(m_directory, &QTreeWidget::itemActivated, this, &FindDialog::chooseInDirectory);
    connect(m_directory, &QTreeWidget::itemClicked, this, &FindDialog::chooseInDirectory);
}

void FindDialog::reset() {
    m_entries = searchEntries(m_document->project());
    for (const RobotStatus& r : m_live->robots()) {
        SearchEntry e;
        e.robot = true;
        e.id = r.key.toString();
        e.title = r.key.serialNumber;
        e.detail = r.position ? tr("Robot · %1 · on %2").arg(r.key.manufacturer, r.position->mapId)
                              : tr("Robot · %1").arg(r.key.manufacturer);
        e.fields = {e.id, r.key.manufacturer};
        m_entries.push_back(std::move(e));
    }
    fillDirectory();
    m_query->clear();
    refresh();
    m_query->setFocus();
}

void FindDialog::refresh() {
    m_results->clear();
    const QString text = m_query->text().trimmed();
    if (text.isEmpty())
        return;
    int shown = 0;
    for (const SearchEntry& e : search(m_entries, text)) {
        if (++shown > kMaxResults)
            break;
        auto* item = new QListWidgetItem(QStringLiteral("%1\n%2").arg(e.title, e.detail), m_results);
        item->setData(KindRole, int(e.kind));
        item->setData(IdRole, e.id);
        item->setData(RobotRole, e.robot);
        item->setToolTip(e.detail);
    }
    m_results->setCurrentRow(0);
}

void FindDialog::fillDirectory() {
    // Building -> floor (top first) -> department -> room: what the POIs' doorplates say (vCard ORG/ADR).
    m_directory->clear();
    const Project& project = m_document->project();
    auto* building =
        new QTreeWidgetItem(m_directory, {project.name.isEmpty() ? tr("Building") : project.name});
    auto floors = project.floorsByOrder();
    std::reverse(floors.begin(), floors.end());
    auto addFloor = [&](const QString& floorId, const QString& label) {
        QMap<QString, std::vector<const Poi*>> departments;
        for (const LocalMap* m : project.mapsOnFloor(floorId))
            for (const Poi* p : project.poisOnMap(m->id))
                departments[p->department.isEmpty() ? tr("No department") : p->department].push_back(p);
        if (departments.isEmpty())
            return;
        auto* floorItem = new QTreeWidgetItem(building, {label});
        if (!floorId.isEmpty()) {
            floorItem->setData(0, KindRole, int(ObjectKind::Floor));
            floorItem->setData(0, IdRole, floorId);
        }
        for (auto it = departments.begin(); it != departments.end(); ++it) {
            auto* department = new QTreeWidgetItem(floorItem, {it.key()});
            std::sort(it->begin(), it->end(), [](const Poi* a, const Poi* b) {
                return QString::localeAwareCompare(a->room + a->name, b->room + b->name) < 0;
            });
            for (const Poi* p : *it) {
                const LocalMap* map = project.find<LocalMap>(p->mapId);
                auto* room = new QTreeWidgetItem(
                    department,
                    {p->room.isEmpty() ? p->name : QStringLiteral("%1 · %2").arg(p->room, p->name),
                     map ? map->name : p->mapId});
                room->setData(0, KindRole, int(ObjectKind::Poi));
                room->setData(0, IdRole, p->id);
            }
        }
    };
    for (const Floor* f : floors)
        addFloor(f->id, f->name);
    addFloor(QString(), tr("Not on a floor"));
    m_directory->expandAll();
}

void FindDialog::choose(QListWidgetItem* item) {
    if (!item)
        return;
    const QString id = item->data(IdRole).toString();
    accept();
    if (item->data(RobotRole).toBool())
        Q_EMIT robotChosen(id);
    else
        Q_EMIT objectChosen({ObjectKind(item->data(KindRole).toInt()), id});
}

void FindDialog::chooseInDirectory(QTreeWidgetItem* item) {
    if (!item || !item->data(0, KindRole).isValid())
        return;
    const ObjectRef ref{ObjectKind(item->data(0, KindRole).toInt()), item->data(0, IdRole).toString()};
    accept();
    Q_EMIT objectChosen(ref);
}

bool FindDialog::eventFilter(QObject* watched, QEvent* event) {
    // Up and down in the query move through the results, as in a launcher.
    if (watched == m_query && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if ((key == Qt::Key_Down || key == Qt::Key_Up) && m_results->count() > 0) {
            const int row = std::clamp(m_results->currentRow() + (key == Qt::Key_Down ? 1 : -1), 0,
                                       m_results->count() - 1);
            m_results->setCurrentRow(row);
            return true;
        }
    }
    return QDialog::eventFilter(watched, event);
}

} // namespace waymark
