#pragma once

#include <QIcon>

namespace waymark {

enum class ToolIcon { Select, Move, Rotate, AddPoi, AddSwitchingNode, Delete };

/// Icons drawn in code, so the toolbar looks the same on a bare Debian without an icon theme.
QIcon toolIcon(ToolIcon icon);

} // namespace waymark
