#include "route_panel.h"

#include <QComboBox>
#include <QDateTime>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QTimeEdit>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

enum Column { Step, Map, FromTo, Length, Time, ColumnCount };

QString duration(double seconds) {
    const long long s = std::llround(seconds);
    if (s < 60)
        return QStringLiteral("%1 s").arg(s);
    return QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

/// Rows as high as their text wrapped to its column's width (the tree itself measures one line).
class WrappingDelegate : public QStyledItemDelegate {
public:
    explicit WrappingDelegate(QTreeView* view)
        : QStyledItemDelegate(view)
        , m_view(view) {}

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override {
        QStyleOptionViewItem o(option);
        initStyleOption(&o, index);
        const QSize single = QStyledItemDelegate::sizeHint(option, index);
        const int width = std::max(24, m_view->columnWidth(index.column()) - 10);
        const QRect wrapped =
            o.fontMetrics.boundingRect(QRect(0, 0, width, 100000), Qt::TextWordWrap, o.text);
        return {single.width(), std::max(single.height(), wrapped.height() + 6)};
    }

private:
    QTreeView* m_view;
};

void selectById(QComboBox* box, const QString& id) {
    box->setCurrentIndex(box->findData(id));
}

} // namespace

RoutePanel::RoutePanel(Document* document, LiveTopology* topology, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
    , m_topology(topology)
    , m_from(new QComboBox(this))
    , m_to(new QComboBox(this))
    , m_day(new QComboBox(this))
    , m_time(new QTimeEdit(this))
    , m_summary(new QLabel(this))
    , m_legs(new QTreeWidget(this)) {
    for (QComboBox* box : {m_from, m_to}) {
        box->setPlaceholderText(tr("Choose a POI"));
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(16);
    }
    m_from->setAccessibleName(tr("Start"));
    m_to->setAccessibleName(tr("Goal"));
    for (const QString& day : {tr("Monday"), tr("Tuesday"), tr("Wednesday"), tr("Thursday"), tr("Friday"),
                               tr("Saturday"), tr("Sunday")})
        m_day->addItem(day);
    m_time->setDisplayFormat(QStringLiteral("HH:mm"));
    auto* swap = new QToolButton(this);
    swap->setText(QStringLiteral("⇅"));
    swap->setToolTip(tr("Swap start and goal"));
    auto* now = new QPushButton(tr("Now"), this);
    now->setToolTip(tr("Leave now"));

    auto* form = new QFormLayout;
    form->addRow(tr("From"), m_from);
    auto* toRow = new QHBoxLayout;
    toRow->addWidget(m_to, 1);
    toRow->addWidget(swap);
    form->addRow(tr("To"), toRow);
    auto* whenRow = new QHBoxLayout;
    whenRow->addWidget(m_day, 1);
    whenRow->addWidget(m_time);
    whenRow->addWidget(now);
    form->addRow(tr("Leaving"), whenRow);

    m_summary->setObjectName(QStringLiteral("summary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_legs->setColumnCount(ColumnCount);
    m_legs->setHeaderLabels({tr("#"), tr("Map"), tr("From → to"), tr("Length"), tr("Time")});
    m_legs->setRootIsDecorated(false);
    m_legs->setAlternatingRowColors(true);
    // Names wrap rather than being cut: the map and the way share what the numbers leave.
    m_legs->setWordWrap(true);
    m_legs->setTextElideMode(Qt::ElideNone);
    m_legs->setItemDelegate(new WrappingDelegate(m_legs));
    m_legs->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_legs->header()->setStretchLastSection(false);
    m_legs->header()->setSectionResizeMode(Map, QHeaderView::Stretch);
    m_legs->header()->setSectionResizeMode(FromTo, QHeaderView::Stretch);
    // Rows are as high as their wrapped text only if laid out again when the columns change width.
    connect(m_legs->header(), &QHeaderView::sectionResized, m_legs, [this] {
        if (m_relayoutQueued)
            return;
        m_relayoutQueued = true;
        QMetaObject::invokeMethod(
            m_legs,
            [this] {
                m_relayoutQueued = false;
                m_legs->doItemsLayout();
            },
            Qt::QueuedConnection);
    });
    m_legs->setToolTip(tr("Click a leg to open its map with the path drawn"));

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_summary);
    layout->addWidget(m_legs, 1);

    const QDateTime current = QDateTime::currentDateTime();
    setDeparture(weekTime(current.date().dayOfWeek(), current.time().hour(), current.time().minute()));
    refillPois();
    recompute();

    connect(m_from, &QComboBox::currentIndexChanged, this, [this] { recompute(); });
    connect(m_to, &QComboBox::currentIndexChanged, this, [this] { recompute(); });
    connect(m_day, &QComboBox::currentIndexChanged, this, [this] { recompute(); });
    connect(m_time, &QTimeEdit::timeChanged, this, [this] { recompute(); });
    connect(swap, &QToolButton::clicked, this, [this] {
        const QString from = start(), to = goal();
        m_refilling = true;
        selectById(m_from, to);
        selectById(m_to, from);
        m_refilling = false;
        recompute();
    });
    connect(now, &QPushButton::clicked, this, [this] {
        const QDateTime t = QDateTime::currentDateTime();
        setDeparture(weekTime(t.date().dayOfWeek(), t.time().hour(), t.time().minute()));
    });
    connect(m_legs, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) { activateLeg(item); });
    connect(m_legs, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) { activateLeg(item); });
    connect(topology, &LiveTopology::topologyChanged, this, [this] { recompute(); });
    connect(document, &Document::changed, this, [this](const Change& change) {
        if (change.kind == ObjectKind::Poi &&
            (change.type != Change::Type::Modified || change.property == Property::Name))
            refillPois();
        // A schedule's multiplier may change the route without changing the topology.
        if (change.type == Change::Type::ScheduleChanged || change.property == Property::Schedule)
            recompute();
    });
}

void RoutePanel::setStart(const QString& poiId) {
    selectById(m_from, poiId);
}

void RoutePanel::setGoal(const QString& poiId) {
    selectById(m_to, poiId);
}

QString RoutePanel::start() const {
    return m_from->currentData().toString();
}

QString RoutePanel::goal() const {
    return m_to->currentData().toString();
}

void RoutePanel::setDeparture(WeekTime departure) {
    const long long t = std::llround(wrapWeekTime(departure)) % 604800;
    m_refilling = true;
    m_day->setCurrentIndex(int(t / 86400));
    m_time->setTime(QTime(int(t % 86400 / 3600), int(t % 3600 / 60)));
    m_refilling = false;
    recompute();
}

WeekTime RoutePanel::departure() const {
    return weekTime(m_day->currentIndex() + 1, m_time->time().hour(), m_time->time().minute());
}

void RoutePanel::refillPois() {
    // Sorted by name; the choices survive renames and other POIs coming and going.
    const QString from = start(), to = goal();
    std::vector<const Poi*> pois;
    for (const Poi& p : m_document->project().pois)
        pois.push_back(&p);
    std::sort(pois.begin(), pois.end(),
              [](const Poi* a, const Poi* b) { return QString::localeAwareCompare(a->name, b->name) < 0; });
    m_refilling = true;
    for (QComboBox* box : {m_from, m_to}) {
        box->clear();
        for (const Poi* p : pois)
            box->addItem(p->name, p->id);
    }
    selectById(m_from, from);
    selectById(m_to, to);
    m_refilling = false;
    if (start() != from || goal() != to)
        recompute();
}

void RoutePanel::recompute() {
    if (m_refilling)
        return;
    m_route.reset();
    m_failure.clear();
    if (!start().isEmpty() && !goal().isEmpty()) {
        auto route = m_topology->route(start(), goal(), departure());
        if (route)
            m_route = std::move(route).value();
        else
            m_failure = route.error().message;
    }
    showRoute();
    Q_EMIT routeChanged();
}

QString RoutePanel::nodeName(const QString& id) const {
    const Project& p = m_document->project();
    if (const Poi* poi = p.find<Poi>(id))
        return poi->name;
    if (const SwitchingNode* s = p.find<SwitchingNode>(id))
        return s->name.isEmpty() ? tr("tag %1").arg(s->tagId) : s->name;
    return id;
}

void RoutePanel::showRoute() {
    m_legs->clear();
    QPalette palette = m_summary->palette();
    palette.setColor(QPalette::WindowText,
                     m_failure.isEmpty() ? this->palette().color(QPalette::WindowText) : QColor(170, 20, 20));
    m_summary->setPalette(palette);
    if (!m_route) {
        m_summary->setText(m_failure.isEmpty()
                               ? tr("Choose a start and a goal.")
                               : m_failure.left(1).toUpper() + m_failure.mid(1) + QLatin1Char('.'));
        return;
    }
    const Project& project = m_document->project();
    int maps = 0, switches = 0;
    for (std::size_t i = 0; i < m_route->legs.size(); ++i) {
        const RouteLeg& leg = m_route->legs[i];
        QString where;
        if (leg.kind == RouteLeg::Kind::Local) {
            const LocalMap* m = project.find<LocalMap>(leg.mapId);
            where = m && !m->name.isEmpty() ? m->name : leg.mapId;
            ++maps;
        } else {
            const Connector* c = project.find<Connector>(leg.connectorId);
            where = c && !c->name.isEmpty() ? c->name : leg.connectorId;
        }
        auto* item = new QTreeWidgetItem(m_legs);
        item->setText(Step, QString::number(i + 1));
        item->setText(Map, where);
        item->setText(FromTo, QStringLiteral("%1 → %2").arg(nodeName(leg.fromId), nodeName(leg.toId)));
        item->setToolTip(FromTo, item->text(FromTo));
        item->setText(Length, leg.kind == RouteLeg::Kind::Local ? tr("%1 m").arg(leg.lengthM, 0, 'f', 1)
                                                                : QStringLiteral("—"));
        item->setText(Time, duration(leg.durationS));
        // The schedule in force where the leg starts, when it is not the nominal cost.
        const QString scheduleId =
            leg.kind == RouteLeg::Kind::Local
                ? (project.find<LocalMap>(leg.mapId) ? project.find<LocalMap>(leg.mapId)->scheduleId
                                                     : QString())
                : (project.find<Connector>(leg.connectorId)
                       ? project.find<Connector>(leg.connectorId)->scheduleId
                       : QString());
        if (const EdgeCostSchedule* schedule = project.schedule(scheduleId)) {
            const WeekTime at = wrapWeekTime(m_route->departure + leg.departS);
            const double multiplier = ScheduleProfile(*schedule).multiplierAt(at);
            if (multiplier != 1.0)
                item->setText(
                    Time, QStringLiteral("%1 (×%2)").arg(duration(leg.durationS)).arg(multiplier, 0, 'g', 3));
            item->setToolTip(Time, tr("Schedule “%1”: ×%2 at %3")
                                       .arg(schedule->name)
                                       .arg(multiplier, 0, 'g', 3)
                                       .arg(formatWeekTime(at)));
        }
        item->setTextAlignment(Length, Qt::AlignRight | Qt::AlignVCenter);
        item->setTextAlignment(Time, Qt::AlignRight | Qt::AlignVCenter);
        item->setData(Step, Qt::UserRole, int(i));
        item->setToolTip(Map, leg.kind == RouteLeg::Kind::Local
                                  ? tr("Map %1; click to open it").arg(leg.mapId)
                                  : tr("Connector %1").arg(leg.connectorId));
    }
    for (const RouteNode& n : m_route->nodes)
        switches += n.kind == TopologyNode::Kind::SwitchingNode;
    const auto count = [](int n, const QString& one, const QString& many) {
        return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many);
    };
    m_summary->setText(
        tr("%1 m, %2, arriving %3 — %4, %5")
            .arg(m_route->lengthM, 0, 'f', 1)
            .arg(duration(m_route->durationS), formatWeekTime(m_route->departure + m_route->durationS))
            .arg(count(switches, tr("switching node"), tr("switching nodes")),
                 count(maps, tr("map"), tr("maps"))));
}

void RoutePanel::activateLeg(QTreeWidgetItem* item) {
    if (!item || !m_route)
        return;
    const int i = item->data(Step, Qt::UserRole).toInt();
    if (i < 0 || i >= int(m_route->legs.size()))
        return;
    const RouteLeg& leg = m_route->legs[std::size_t(i)];
    if (leg.kind != RouteLeg::Kind::Local)
        return;
    QVector<QPointF> path;
    path.reserve(qsizetype(leg.path.size()));
    for (const Point2D& p : leg.path)
        path.append(QPointF(p.x, p.y));
    Q_EMIT legActivated(leg.mapId, path);
}

} // namespace waymark
