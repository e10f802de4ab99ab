#include "sim_test_support.h"

#include "support/test_files.h"

#include "io/project_file.h"

#include <QJsonDocument>
#include <QProcess>

#include <gtest/gtest.h>

namespace waymark::test {

QString demoProjectPath() {
    return sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
}

Project loadDemoProject() {
    auto project = readProjectFile(demoProjectPath());
    EXPECT_TRUE(project) << project.error().toString().toStdString();
    Project p = project ? std::move(project).value() : Project{};
    EXPECT_TRUE(loadProjectMaps(p, demoProjectPath()).empty());
    return p;
}

SimRecorder::SimRecorder(sim::FleetSimulator& simulator) {
    simulator.setSink([this](const sim::SimMessage& m) {
        payloads.push_back(m.payload);
        sent.push_back({m.robot, m.topic, m.topicName, m.simMs, QJsonDocument::fromJson(m.payload).object()});
    });
}

QString validateWithJsonSchema(const QString& version, const QString& topic, const QString& jsonl) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral("/usr/bin/python3"),
            {sourcePath(QStringLiteral("tests/live/validate_vda5050.py")),
             sourcePath(QStringLiteral("resources/vda5050/%1/%2.schema").arg(version, topic)), jsonl});
    if (!p.waitForFinished(120000))
        return QStringLiteral("the validator did not finish");
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return QString::fromUtf8(p.readAll()) + QStringLiteral(" (exit %1)").arg(p.exitCode());
    return {};
}

} // namespace waymark::test
