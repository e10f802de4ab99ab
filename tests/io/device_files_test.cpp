// Issue 15, fault 1: every reader of a file a user names refuses what is not a regular file (a device
// reports a size of 0 and never ends, opening a FIFO waits for a writer) within bounded time and memory.
// Each read runs in a child process with an alarm and an address-space limit, so a reader that loops
// or blocks fails the test instead of hanging it.
#include "io/camera_calibration.h"
#include "io/exploration_run.h"
#include "io/pgm_image.h"
#include "io/plate_logo.h"
#include "io/pressure_log.h"
#include "io/project_file.h"
#include "io/ros_map.h"
#include "io/ros_map_yaml.h"
#include "io/tum_trajectory.h"

#include "support/test_files.h"

#include <QDir>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <functional>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace waymark;

namespace {

constexpr unsigned kSecondsAllowed = 5;
constexpr rlim_t kAddressSpaceAllowed = rlim_t(4) << 30; // the test binary maps ~1 GiB of libraries

/// Runs `read` in a child process; the child exits 0 when `read` returned an error whose text contains
/// "not a regular file", 1 for another error or success, and is killed past the time or memory allowed.
std::string refusedInChild(const std::function<std::optional<QString>()>& read) {
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        alarm(kSecondsAllowed);
        const rlimit limit{kAddressSpaceAllowed, kAddressSpaceAllowed};
        setrlimit(RLIMIT_AS, &limit);
        const std::optional<QString> error = read();
        _exit(error && error->contains(QStringLiteral("not a regular file")) ? 0 : 1);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status))
        return WEXITSTATUS(status) == 0 ? std::string() : std::string("read without the expected error");
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (time or memory exceeded)";
}

template <class R> std::optional<QString> errorOf(const R& result) {
    if (result)
        return std::nullopt;
    return result.error().toString();
}

class DeviceFilesTest : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        m_fifo = m_dir.filePath(QStringLiteral("fifo"));
        ASSERT_EQ(mkfifo(QFile::encodeName(m_fifo).constData(), 0600), 0);
    }
    /// The device or FIFO the test is about.
    QString target() const {
        const QString name = QString::fromLatin1(GetParam());
        return name == QLatin1String("fifo") ? m_fifo : name;
    }
    /// A file in the test folder with `content`, where `@` stands for the target's path.
    QString fileWith(const QString& name, QByteArray content) const {
        const QString path = m_dir.filePath(name);
        waymark::test::writeFile(path, content.replace('@', target().toUtf8()));
        return path;
    }

    QTemporaryDir m_dir;
    QString m_fifo;
};

} // namespace

TEST_P(DeviceFilesTest, MapYamlAndItsImage) {
    EXPECT_EQ(refusedInChild([&] { return errorOf(readMapYaml(target())); }), "");
    EXPECT_EQ(refusedInChild([&] { return errorOf(loadRosMap(target())); }), "");
    const QString yaml =
        fileWith(QStringLiteral("m.yaml"), "image: @\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    EXPECT_EQ(refusedInChild([&] { return errorOf(loadRosMap(yaml)); }), "");
}

TEST_P(DeviceFilesTest, PgmImage) {
    EXPECT_EQ(refusedInChild([&] { return errorOf(readPgmImage(target())); }), "");
}

TEST_P(DeviceFilesTest, ProjectAndTheMapFileItNames) {
    EXPECT_EQ(refusedInChild([&] { return errorOf(readProjectFile(target())); }), "");
    // The probe's case: a project whose map file is the device. Loading reports the map's error and
    // keeps the project.
    const QString project = fileWith(QStringLiteral("p.waymark"),
                                     R"({"format": "waymark-project", "version": 1, "name": "P",
            "floors": [{"id": "f", "name": "F", "order": 0, "elevation_m": 0}],
            "maps": [{"id": "m", "name": "M", "floor": "f", "file": "@"}]})");
    EXPECT_EQ(refusedInChild([&]() -> std::optional<QString> {
                  auto loaded = readProjectFile(project);
                  if (!loaded)
                      return loaded.error().toString();
                  const std::vector<Error> errors = loadProjectMaps(loaded.value(), project);
                  return errors.empty() ? std::nullopt : std::optional<QString>(errors.front().toString());
              }),
              "");
}

TEST_P(DeviceFilesTest, PressureLogLogoAndExplorationFiles) {
    EXPECT_EQ(refusedInChild([&] { return errorOf(readPressureLog(target())); }), "");
    EXPECT_EQ(refusedInChild([&]() -> std::optional<QString> {
                  QString error;
                  return PlateLogo::load(target(), &error) ? std::nullopt : std::optional<QString>(error);
              }),
              "");
    const QString svg = fileWith(QStringLiteral("logo.svg"), "");
    QFile::remove(svg);
    ASSERT_TRUE(QFile::link(target(), svg));
    EXPECT_EQ(refusedInChild([&]() -> std::optional<QString> {
                  QString error;
                  return PlateLogo::load(svg, &error) ? std::nullopt : std::optional<QString>(error);
              }),
              "");
    EXPECT_EQ(refusedInChild([&] { return errorOf(readCameraCalibration(target())); }), "");
    EXPECT_EQ(refusedInChild([&] { return errorOf(readTumTrajectory(target())); }), "");
    EXPECT_EQ(refusedInChild([&] { return errorOf(readImageList(target(), m_dir.path())); }), "");
}

INSTANTIATE_TEST_SUITE_P(Devices, DeviceFilesTest, ::testing::Values("/dev/zero", "/dev/urandom", "fifo"),
                         [](const auto& info) {
                             return std::string(info.param) == "fifo"        ? std::string("Fifo")
                                    : std::string(info.param) == "/dev/zero" ? std::string("DevZero")
                                                                             : std::string("DevUrandom");
                         });
