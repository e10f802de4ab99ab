#pragma once

namespace waymark {

/// Runs the editor window: `waymark [project.waymark] [--screenshot out.png [--map ID] [--select POI]
/// [--topology] [--size WxH]]`. With --screenshot it renders the window once and exits (used by
/// scripts/screenshots under Xvfb).
int runGui(int argc, char** argv);

} // namespace waymark
