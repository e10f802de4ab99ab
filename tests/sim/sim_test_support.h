#pragma once

#include "sim/fleet_simulator.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace waymark::test {

/// The bundled demo hospital with its maps loaded.
Project loadDemoProject();
QString demoProjectPath();

/// A message the simulator sent, its payload read back.
struct Sent {
    int robot = -1;
    Vda5050Topic topic = Vda5050Topic::State;
    QString topicName;
    qint64 simMs = 0;
    QJsonObject message;
};

/// Collects everything a simulator sends.
struct SimRecorder {
    explicit SimRecorder(sim::FleetSimulator& simulator);
    std::vector<Sent> sent;
    std::vector<QByteArray> payloads;
};

/// Runs Debian's python3-jsonschema on one message per line of `jsonl` against the official schema
/// (resources/vda5050/<version>/<topic>.schema); empty when all pass, else the validator's complaint.
QString validateWithJsonSchema(const QString& version, const QString& topic, const QString& jsonl);

} // namespace waymark::test
