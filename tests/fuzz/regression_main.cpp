// Runs every file named on the command line (or found directly in a folder named there) once through
// the target's LLVMFuzzerTestOneInput: the fuzz corpus and the crashes found, replayed by ctest in the
// normal build, where there is no libFuzzer. A crash or sanitizer report fails the test.
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cstdint>
#include <cstdio>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    QStringList files;
    for (int i = 1; i < argc; ++i) {
        const QString arg = QString::fromLocal8Bit(argv[i]);
        const QFileInfo info(arg);
        if (info.isDir()) {
            for (const QFileInfo& entry : QDir(arg).entryInfoList(QDir::Files, QDir::Name))
                files << entry.filePath();
        } else if (info.exists()) {
            files << arg;
        } else {
            // A target without kept crashes has no regressions/<target> folder in git.
            std::fprintf(stderr, "no %s: skipped\n", qPrintable(arg));
        }
    }
    for (const QString& path : files) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) {
            std::fprintf(stderr, "cannot read %s\n", qPrintable(path));
            return 1;
        }
        const QByteArray bytes = file.readAll();
        std::fprintf(stderr, "running %s (%lld bytes)\n", qPrintable(path),
                     static_cast<long long>(bytes.size()));
        // A buffer of exactly the input's size, as libFuzzer passes it, so that reading past the end is
        // caught.
        std::vector<std::uint8_t> input(bytes.begin(), bytes.end());
        LLVMFuzzerTestOneInput(input.data(), input.size());
    }
    std::fprintf(stderr, "%lld input(s) ran\n", static_cast<long long>(files.size()));
    // No input at all means the paths are wrong, not that all is well.
    return files.isEmpty() ? 1 : 0;
}
