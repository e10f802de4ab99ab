#pragma once

#include "model/fleet_model.h"

#include <QDockWidget>

class QAction;
class QLabel;
class QListWidget;
class QPushButton;
class QVBoxLayout;

namespace waymark {

class LiveSession;

/// Each transport's state (listening, connected, reconnecting, error), the message rates, and the
/// problems the links met, each with a hint.
class ConnectionsDock : public QDockWidget {
    Q_OBJECT

public:
    ConnectionsDock(LiveSession* session, QWidget* parent = nullptr);

    QLabel* summary() const { return m_summary; }
    QListWidget* problems() const { return m_problems; }
    /// A button for another way robots arrive (the simulated fleet), under the broker's.
    void addLinkAction(QAction* action);

private:
    void refresh();
    void connectMqtt();

    LiveSession* m_session;
    QLabel* m_summary;
    QListWidget* m_problems;
    QPushButton* m_mqttButton;
    QVBoxLayout* m_buttons;
    MessageCounts m_lastCounts;
    qint64 m_lastCountsMs = 0;
    QString m_rates;
};

} // namespace waymark
