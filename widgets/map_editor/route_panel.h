#pragma once

#include "model/document.h"
#include "model/live_topology.h"
#include "model/router.h"

#include <QPointF>
#include <QVector>
#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QTimeEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace waymark {

/// The Route panel of the map editor: pick a start and a goal POI and a departure time; the panel shows
/// the fastest route over the live topology, one row per leg (map, from → to, length, time), or why
/// there is none. It follows the document: the POI lists and the route update as the project is edited.
/// Clicking a leg asks for its map to be opened with the leg's path drawn (legActivated).
class RoutePanel : public QWidget {
    Q_OBJECT

public:
    RoutePanel(Document* document, LiveTopology* topology, QWidget* parent = nullptr);

    void setStart(const QString& poiId);
    void setGoal(const QString& poiId);
    QString start() const;
    QString goal() const;
    void setDeparture(WeekTime departure);
    WeekTime departure() const;

    /// The route shown, if there is one.
    const std::optional<Route>& route() const { return m_route; }
    /// Why there is no route (empty when there is one, or no start or goal is chosen).
    QString failureReason() const { return m_failure; }

Q_SIGNALS:
    /// A local leg was clicked: the main window opens `mapId` and draws `path` (metres, map frame) on it.
    void legActivated(const QString& mapId, const QVector<QPointF>& path);
    /// The route was recomputed: a new start, goal or departure, or the topology changed.
    void routeChanged();

private:
    void refillPois();
    void recompute();
    void showRoute();
    void activateLeg(QTreeWidgetItem* item);
    QString nodeName(const QString& id) const;

    Document* m_document;
    LiveTopology* m_topology;
    QComboBox* m_from;
    QComboBox* m_to;
    QComboBox* m_day;
    QTimeEdit* m_time;
    QLabel* m_summary;
    QTreeWidget* m_legs;
    bool m_relayoutQueued = false;
    std::optional<Route> m_route;
    QString m_failure;
    bool m_refilling = false;
};

} // namespace waymark
