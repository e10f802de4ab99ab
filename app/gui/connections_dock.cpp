#include "connections_dock.h"

#include "live_session.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace waymark {

namespace {

/// Asks for a broker; remembers the answers.
std::optional<MqttSettings> askBroker(QWidget* parent) {
    QSettings settings;
    QDialog dialog(parent);
    dialog.setWindowTitle(QStringLiteral("Connect to an MQTT broker"));
    auto* host =
        new QLineEdit(settings.value(QStringLiteral("mqtt/host"), QStringLiteral("localhost")).toString());
    auto* port = new QSpinBox;
    port->setRange(1, 65535);
    port->setValue(settings.value(QStringLiteral("mqtt/port"), 1883).toInt());
    auto* clientId = new QLineEdit(settings.value(QStringLiteral("mqtt/clientId")).toString());
    clientId->setPlaceholderText(QStringLiteral("waymark-<pid>"));
    auto* user = new QLineEdit(settings.value(QStringLiteral("mqtt/user")).toString());
    auto* password = new QLineEdit;
    password->setEchoMode(QLineEdit::Password);
    auto* ca = new QLineEdit(settings.value(QStringLiteral("mqtt/caFile")).toString());
    ca->setPlaceholderText(QStringLiteral("no TLS"));
    auto* browse = new QPushButton(QStringLiteral("…"));
    QObject::connect(browse, &QPushButton::clicked, &dialog, [&] {
        const QString file = QFileDialog::getOpenFileName(&dialog, QStringLiteral("CA certificate"));
        if (!file.isEmpty())
            ca->setText(file);
    });
    auto* caRow = new QHBoxLayout;
    caRow->addWidget(ca);
    caRow->addWidget(browse);
    auto* form = new QFormLayout(&dialog);
    form->addRow(QStringLiteral("Host"), host);
    form->addRow(QStringLiteral("Port"), port);
    form->addRow(QStringLiteral("Client id"), clientId);
    form->addRow(QStringLiteral("User name"), user);
    form->addRow(QStringLiteral("Password"), password);
    form->addRow(QStringLiteral("TLS CA file"), caRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(QStringLiteral("Connect"));
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    settings.setValue(QStringLiteral("mqtt/host"), host->text());
    settings.setValue(QStringLiteral("mqtt/port"), port->value());
    settings.setValue(QStringLiteral("mqtt/clientId"), clientId->text());
    settings.setValue(QStringLiteral("mqtt/user"), user->text());
    settings.setValue(QStringLiteral("mqtt/caFile"), ca->text());
    MqttSettings s;
    s.host = host->text();
    s.port = port->value();
    s.clientId = clientId->text();
    s.username = user->text();
    s.password = password->text();
    s.caFile = ca->text();
    return s;
}

} // namespace

ConnectionsDock::ConnectionsDock(LiveSession* session, QWidget* parent)
    : QDockWidget(QStringLiteral("Connections"), parent)
    , m_session(session)
    , m_summary(new QLabel)
    , m_problems(new QListWidget)
    , m_mqttButton(new QPushButton(QStringLiteral("Connect to MQTT broker…")))
    , m_buttons(new QVBoxLayout) {
    setObjectName(QStringLiteral("ConnectionsDock"));
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_problems->setWordWrap(true);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->addWidget(m_summary);
    m_buttons->addWidget(m_mqttButton);
    layout->addLayout(m_buttons);
    layout->addWidget(new QLabel(QStringLiteral("Problems (the latest of each kind)")));
    layout->addWidget(m_problems, 1);
    setWidget(body);
    connect(m_mqttButton, &QPushButton::clicked, this, [this] {
        if (m_session->mqttConnected())
            m_session->disconnectMqtt();
        else
            connectMqtt();
    });
    connect(m_session, &LiveSession::fleetUpdated, this, &ConnectionsDock::refresh);
    connect(m_session, &LiveSession::statusChanged, this, &ConnectionsDock::refresh);
    refresh();
}

void ConnectionsDock::addLinkAction(QAction* action) {
    auto* button = new QToolButton;
    button->setDefaultAction(action);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    m_buttons->addWidget(button);
}

void ConnectionsDock::connectMqtt() {
    if (const auto settings = askBroker(this))
        if (Status s = m_session->connectMqtt(*settings))
            m_problems->insertItem(0, s->toString());
}

void ConnectionsDock::refresh() {
    const MessageCounts counts = m_session->fleet().counts();
    const qint64 now = m_session->fleet().now();
    // Rates over the last second or more (the session refreshes at least once a second).
    if (now - m_lastCountsMs >= 1000) {
        const double seconds = m_lastCountsMs ? (now - m_lastCountsMs) / 1000.0 : 0.0;
        if (seconds > 0)
            m_rates = QStringLiteral("%1 msg/s received, %2/s rejected, %3/s dropped")
                          .arg((counts.received - m_lastCounts.received) / seconds, 0, 'f', 1)
                          .arg((counts.rejected - m_lastCounts.rejected) / seconds, 0, 'f', 1)
                          .arg((counts.dropped - m_lastCounts.dropped) / seconds, 0, 'f', 1);
        m_lastCounts = counts;
        m_lastCountsMs = now;
    }
    QString html;
    for (LinkStatus* s : m_session->statuses()) {
        const LinkStatus::State state = s->state();
        const char* colour = state == LinkStatus::State::Connected ? "#1a7f37"
                             : state == LinkStatus::State::Error   ? "#b01010"
                                                                   : "#9a6700";
        html += QStringLiteral("<b>%1</b>: <span style='color:%2'>%3</span> — %4<br>")
                    .arg(s->name().toHtmlEscaped(), QLatin1String(colour), toString(state),
                         s->detail().toHtmlEscaped());
    }
    html += QStringLiteral("%1 robot(s); %2 received, %3 rejected, %4 dropped in all<br>%5")
                .arg(m_session->robots().size())
                .arg(counts.received)
                .arg(counts.rejected)
                .arg(counts.dropped)
                .arg(m_rates);
    m_summary->setText(html);
    m_mqttButton->setText(m_session->mqttConnected() ? QStringLiteral("Disconnect from the MQTT broker")
                                                     : QStringLiteral("Connect to MQTT broker…"));

    QList<LinkStatus::Problem> problems;
    for (LinkStatus* s : m_session->statuses())
        problems += s->problems();
    std::sort(problems.begin(), problems.end(),
              [](const auto& a, const auto& b) { return a.lastMs > b.lastMs; });
    m_problems->clear();
    for (const LinkStatus::Problem& p : problems) {
        auto* item = new QListWidgetItem(
            QStringLiteral("%1 (×%2)\n    %3").arg(p.message).arg(p.count).arg(p.hint), m_problems);
        item->setToolTip(p.hint);
    }
}

} // namespace waymark
