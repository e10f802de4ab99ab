// waymark-demo-gen <dir>: writes the demo hospital (resources/demo/ is its output, committed).
#include "demo_hospital.h"

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    if (args.size() != 2 || args[1].startsWith(QLatin1Char('-'))) {
        std::fputs("Usage: waymark-demo-gen <output-dir>\n"
                   "Writes bispebjerg.waymark and maps/*.yaml|pgm, the same bytes on every run.\n",
                   args.size() == 2 ? stdout : stderr);
        return args.size() == 2 ? 0 : 2;
    }
    if (auto error = waymark::demo::writeDemoHospital(args[1])) {
        std::fprintf(stderr, "waymark-demo-gen: %s\n", qPrintable(error->toString()));
        return 2;
    }
    std::printf("wrote the demo hospital to %s\n", qPrintable(args[1]));
    return 0;
}
