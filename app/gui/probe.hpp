#pragma once
// --probe FILE: the workbench's state and where its named widgets are, as text, for the tests that
// drive the real window with real input events (xdotool) and must know where to click and what
// changed. One "key value" a line; items as "item NAME x0 y0 x1 y1" (pixels, top left origin).
// The frame loop appends the window's last key events ("key_event ..." lines,
// gui/key_event_log.hpp).
#include <string>

#include "gui/workbench.hpp"

namespace gaittrust::gui {

std::string probe_text(const Workbench& wb);

}  // namespace gaittrust::gui
