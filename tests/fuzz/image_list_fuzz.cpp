// An exploration run's images.txt (io/exploration_run: "stamp filename" lines), in a folder where a few
// of the names it may list exist.
#include "fuzz_input.h"

#include "io/exploration_run.h"

#include <QDir>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark::fuzz;
    static const QString folder = [] {
        QDir(scratchDir()).mkpath(QStringLiteral("run/images"));
        for (const char* name : {"run/images/000000.jpg", "run/images/000001.jpg", "run/images/000002.jpg",
                                 "run/images/000000.png", "run/images/000001.png", "run/a.png"})
            writeInput(QString::fromLatin1(name), QByteArray("\xff\xd8\xff"));
        return scratchDir() + QStringLiteral("/run");
    }();
    (void)waymark::readImageList(writeInput(QStringLiteral("run/images.txt"), data, size), folder);
    return 0;
}
