// Issue #7: 1000 simulated robots × 10 Hz visualization + 1 Hz state through a real Mosquitto broker into
// the fleet model (LiveLink + FleetModel, as the app runs them), with the simulator publishing on its own
// thread as one gateway connection. Reported: state messages sent and applied per robot (goal: none
// lost), receive-to-model latency median and p99 (goals < 5 ms and < 50 ms), from the message's own
// timestamp and from the publisher's microsecond clock, and the ingest rate and CPU per message next to
// mosquitto_sub receiving the same stream in the same run.
#include "sim/sim_runner.h"

#include "support/mosquitto_broker.h"

#include "io/live/live_link.h"
#include "io/project_file.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QProcess>
#include <QThread>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

using namespace waymark;
using namespace waymark::sim;

namespace {

qint64 nowUs() {
    return std::chrono::duration_cast<std::chrono::microseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

/// Runs the event loop for a while (sleeping in it: the benchmark's own thread must not eat a core).
void serve(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

/// CPU seconds a thread of this process used (utime + stime from /proc).
double threadCpuS(long tid) {
    QFile f(QStringLiteral("/proc/self/task/%1/stat").arg(tid));
    if (tid <= 0 || !f.open(QIODevice::ReadOnly))
        return 0.0;
    const QByteArray stat = f.readAll();
    const QList<QByteArray> fields = stat.mid(stat.lastIndexOf(')') + 2).split(' ');
    // Fields after the command: state is 0, utime 11, stime 12.
    return fields.size() > 12 ? (fields[11].toDouble() + fields[12].toDouble()) / double(sysconf(_SC_CLK_TCK))
                              : 0.0;
}

double percentile(std::vector<double>& v, double p) {
    if (v.empty())
        return 0.0;
    const std::size_t k = std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

/// Send times by robot and header id, written by the simulator's thread, read by the ingest thread.
class SendTimes {
public:
    SendTimes(int robots, int maxId)
        : m_maxId(maxId)
        , m_times(std::size_t(robots) * std::size_t(maxId)) {}
    void set(int robot, qint64 id, qint64 us) {
        if (id > 0 && id < m_maxId)
            m_times[index(robot, id)].store(us, std::memory_order_release);
    }
    qint64 get(int robot, qint64 id) const {
        return id > 0 && id < m_maxId ? m_times[index(robot, id)].load(std::memory_order_acquire) : 0;
    }

private:
    std::size_t index(int robot, qint64 id) const {
        return std::size_t(robot) * std::size_t(m_maxId) + std::size_t(id);
    }
    int m_maxId;
    std::vector<std::atomic<qint64>> m_times;
};

int robotIndexOf(const QString& serial) {
    return serial.startsWith(QLatin1String("robot-")) ? QStringView(serial).mid(6).toInt() - 1 : -1;
}

void BM_FleetThroughMosquittoIntoTheFleetModel(benchmark::State& state) {
    const int robots = int(state.range(0));
    const int windowS = int(state.range(1));
    constexpr int kWarmUpS = 3;
    const QString projectPath = QStringLiteral(WAYMARK_SOURCE_DIR "/resources/demo/bispebjerg.waymark");

    for (auto _ : state) {
        test::MosquittoBroker broker(false);
        if (!broker.start()) {
            state.SkipWithError("mosquitto did not start");
            return;
        }
        // The receiving side, as the app has it.
        FleetModel fleet;
        std::vector<std::atomic<qint64>> statesApplied(static_cast<std::size_t>(robots));
        SendTimes stateSent(robots, 4 * (kWarmUpS + windowS + 30)),
            vizSent(robots, 12 * (kWarmUpS + windowS + 30));
        std::atomic<qint64> windowStartUs{std::numeric_limits<qint64>::max()}, windowEndUs{0};
        std::vector<double> stateLatencyMs, vizLatencyMs, stateStampMs, vizStampMs;
        stateLatencyMs.reserve(std::size_t(robots) * std::size_t(windowS + 10) * 2);
        vizLatencyMs.reserve(std::size_t(robots) * std::size_t(windowS + 10) * 11);
        stateStampMs.reserve(stateLatencyMs.capacity());
        vizStampMs.reserve(vizLatencyMs.capacity());
        std::atomic<long> ingestTid{0};
        std::atomic<qint64> appliedInWindow{0};
        fleet.setAppliedObserver([&](FleetModel::ReportKind kind, const MessageHeader& h) {
            const qint64 now = nowUs();
            if (!ingestTid)
                ingestTid = long(syscall(SYS_gettid));
            const int robot = robotIndexOf(h.robot.serialNumber);
            if (robot < 0 || robot >= robots || kind == FleetModel::ReportKind::Connection)
                return;
            const bool isState = kind == FleetModel::ReportKind::State;
            if (isState)
                ++statesApplied[std::size_t(robot)];
            const qint64 sentUs = (isState ? stateSent : vizSent).get(robot, h.headerId);
            if (sentUs < windowStartUs || sentUs > windowEndUs.load() || windowEndUs == 0)
                return;
            ++appliedInWindow;
            const double precise = double(now - sentUs) / 1000.0;
            const double stamped = double(now / 1000 - h.timestamp.toMSecsSinceEpoch());
            (isState ? stateLatencyMs : vizLatencyMs).push_back(precise);
            (isState ? stateStampMs : vizStampMs).push_back(stamped);
        });
        LiveLink link(fleet);
        MqttSettings settings;
        settings.host = QStringLiteral("127.0.0.1");
        settings.port = broker.port();
        settings.clientId = QStringLiteral("waymark-bench");
        settings.persistentSession = false;
        if (link.connectMqtt(settings)) {
            state.SkipWithError("cannot connect");
            return;
        }
        for (int i = 0; i < 500 && link.statuses().front()->state() != LinkStatus::State::Connected; ++i)
            serve(10);

        // The simulator on its own thread: one gateway connection for every robot.
        auto read = readProjectFile(projectPath);
        Project project = std::move(read).value();
        loadProjectMaps(project, projectPath);
        FleetSimOptions options;
        options.robots = robots;
        options.start = weekTime(2, 11, 0);
        auto created = FleetSimulator::create(std::move(project), options);
        if (!created) {
            state.SkipWithError("cannot create the simulator");
            return;
        }
        std::unique_ptr<FleetSimulator> simulator = std::move(created).value();
        QThread simThread;
        simThread.start();
        QObject context;
        context.moveToThread(&simThread);
        SimRunner* runner = nullptr;
        std::atomic<long> simTid{0};
        QMetaObject::invokeMethod(
            &context,
            [&] {
                simTid = long(syscall(SYS_gettid));
                runner = new SimRunner(*simulator);
                MqttSettings pub = settings;
                pub.clientId = QStringLiteral("waymark-bench-sim");
                runner->setTransport(std::make_unique<MqttSimTransport>(*simulator, pub, true));
                runner->setObserver([&](const SimMessage& m) {
                    if (m.robot < 0)
                        return;
                    const qint64 id = simulator->sent(m.robot, m.topic);
                    if (m.topic == Vda5050Topic::State)
                        stateSent.set(m.robot, id, nowUs());
                    else if (m.topic == Vda5050Topic::Visualization)
                        vizSent.set(m.robot, id, nowUs());
                });
                runner->start();
            },
            Qt::BlockingQueuedConnection);

        serve(kWarmUpS * 1000);
        // The measuring window, with mosquitto_sub receiving the same stream next to it.
        const qint64 expected = qint64(robots) * 11 * windowS;
        QProcess sub;
        sub.setStandardOutputFile(QProcess::nullDevice());
        sub.start(QStringLiteral("/usr/bin/time"),
                  {QStringLiteral("-f"), QStringLiteral("%e %U %S"), QStringLiteral("/usr/bin/mosquitto_sub"),
                   QStringLiteral("-h"), QStringLiteral("127.0.0.1"), QStringLiteral("-p"),
                   QString::number(broker.port()), QStringLiteral("-t"), QStringLiteral("uagv/v2/#"),
                   QStringLiteral("-C"), QString::number(expected)});
        sub.waitForStarted();
        const FleetSimulator::Counts sentBefore = simulator->counts();
        const double ingestCpuBefore = threadCpuS(ingestTid), simCpuBefore = threadCpuS(simTid);
        windowStartUs = nowUs();
        windowEndUs = std::numeric_limits<qint64>::max();
        QElapsedTimer window;
        window.start();
        serve(windowS * 1000);
        windowEndUs = nowUs();
        const double windowSeconds = double(window.elapsed()) / 1000.0;
        const double ingestCpu = threadCpuS(ingestTid) - ingestCpuBefore,
                     simCpu = threadCpuS(simTid) - simCpuBefore;
        const FleetSimulator::Counts sentAfter = simulator->counts();
        const qint64 sentInWindow =
            (sentAfter.state - sentBefore.state) + (sentAfter.visualization - sentBefore.visualization);
        const qint64 appliedWindow = appliedInWindow.load();

        for (int i = 0; i < 3000 && sub.state() != QProcess::NotRunning; ++i)
            serve(10);
        double subWall = 0, subUser = 0, subSys = 0;
        if (sub.state() == QProcess::NotRunning) {
            const QList<QByteArray> t = sub.readAllStandardError().trimmed().split('\n').last().split(' ');
            if (t.size() == 3) {
                subWall = t[0].toDouble();
                subUser = t[1].toDouble();
                subSys = t[2].toDouble();
            }
        } else {
            sub.kill();
            sub.waitForFinished();
        }

        QMetaObject::invokeMethod(
            &context,
            [&] {
                runner->stop();
                delete runner;
            },
            Qt::BlockingQueuedConnection);
        simThread.quit();
        simThread.wait();
        serve(2000); // the last messages in flight
        link.stop();

        qint64 stateSentTotal = 0, stateAppliedTotal = 0, lost = 0;
        for (int r = 0; r < robots; ++r) {
            const qint64 s = simulator->sent(r, Vda5050Topic::State);
            const qint64 a = statesApplied[std::size_t(r)];
            stateSentTotal += s;
            stateAppliedTotal += a;
            lost += std::max<qint64>(0, s - a);
        }
        std::vector<double> all = stateLatencyMs;
        all.insert(all.end(), vizLatencyMs.begin(), vizLatencyMs.end());
        std::vector<double> allStamped = stateStampMs;
        allStamped.insert(allStamped.end(), vizStampMs.begin(), vizStampMs.end());
        const MessageCounts counts = fleet.counts();

        state.counters["robots"] = robots;
        state.counters["state_sent"] = double(stateSentTotal);
        state.counters["state_applied"] = double(stateAppliedTotal);
        state.counters["state_lost"] = double(lost);
        state.counters["median_ms"] = percentile(all, 0.5);
        state.counters["p99_ms"] = percentile(all, 0.99);
        state.counters["median_ms_by_timestamp"] = percentile(allStamped, 0.5);
        state.counters["p99_ms_by_timestamp"] = percentile(allStamped, 0.99);
        state.counters["ingest_msg_per_s"] = double(appliedWindow) / windowSeconds;
        state.counters["mosquitto_sub_msg_per_s"] = subWall > 0 ? double(expected) / subWall : 0.0;
        state.SetIterationTime(windowSeconds);

        std::printf("\n%d robots, %d s measured after %d s warm-up, one gateway connection, QoS 1 state, QoS "
                    "0 visualization\n",
                    robots, windowS, kWarmUpS);
        std::printf("  offered:         %.0f msg/s (%lld state + visualization in the window)\n",
                    double(sentInWindow) / windowSeconds, sentInWindow);
        std::printf("  state messages:  %lld sent, %lld applied, %lld lost (all robots, whole run); model: "
                    "%lld received, %lld rejected, %lld dropped\n",
                    stateSentTotal, stateAppliedTotal, lost, counts.received, counts.rejected,
                    counts.dropped);
        std::printf(
            "  latency (publisher's clock, us):   state median %.2f ms p99 %.2f ms; visualization median "
            "%.2f ms p99 %.2f ms; all median %.2f ms p99 %.2f ms max %.1f ms\n",
            percentile(stateLatencyMs, 0.5), percentile(stateLatencyMs, 0.99), percentile(vizLatencyMs, 0.5),
            percentile(vizLatencyMs, 0.99), percentile(all, 0.5), percentile(all, 0.99),
            all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()));
        std::printf("  latency (message timestamp, ms):   all median %.0f ms p99 %.0f ms (timestamps have ms "
                    "resolution)\n",
                    percentile(allStamped, 0.5), percentile(allStamped, 0.99));
        std::printf("  ingest (LiveLink + FleetModel): %.0f msg/s, %.1f us CPU per message on its thread\n",
                    double(appliedWindow) / windowSeconds,
                    appliedWindow ? ingestCpu * 1e6 / double(appliedWindow) : 0.0);
        if (subWall > 0)
            std::printf(
                "  mosquitto_sub -C %lld > /dev/null: %.0f msg/s, %.1f us CPU per message (%.2f s, user "
                "%.2f s, sys %.2f s)\n",
                expected, double(expected) / subWall, (subUser + subSys) * 1e6 / double(expected), subWall,
                subUser, subSys);
        else
            std::printf("  mosquitto_sub did not receive %lld messages within 30 s after the window\n",
                        expected);
        std::printf("  simulator thread: %.1f us CPU per message sent\n\n",
                    sentInWindow ? simCpu * 1e6 / double(sentInWindow) : 0.0);
    }
}

BENCHMARK(BM_FleetThroughMosquittoIntoTheFleetModel)
    ->Args({1000, 30})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
