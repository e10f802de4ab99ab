#pragma once

#include <QStringList>

namespace waymark::cli {

// The entry points of the commands, one file each; the table in cli.cpp names them.
int runMapInfo(const QStringList& args);
int runValidate(const QStringList& args);
int runExport(const QStringList& args);
int runMonitor(const QStringList& args);
int runDoorplates(const QStringList& args);
int runMarkers(const QStringList& args);
int runTag(const QStringList& args);
int runFloors(const QStringList& args);
int runPressureMap(const QStringList& args);
int runRenderStack(const QStringList& args);
int runRoute(const QStringList& args);
int runTopology(const QStringList& args);
int runAlign(const QStringList& args);
int runAnnotate(const QStringList& args);
int runDecode(const QStringList& args);
int runLocalize(const QStringList& args);

} // namespace waymark::cli
