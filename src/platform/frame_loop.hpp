// The frame loop's driver: a plain loop on the desktop
// (platform/frame_loop.cpp); in a browser the page's animation frames
// (platform/frame_loop_web.cpp: emscripten_set_main_loop), since a page that
// never returns to the browser shows nothing (docs/web.md). What else the
// page offers (its status, downloads, the clipboard) is
// platform/page_services.hpp.
#pragma once

#include <functional>

namespace lightlab {

// Calls `frame` until it returns false, then returns `finish()`. In a
// browser this returns at once and the frames go on from the page's event
// loop; `finish` runs after the last one. The functions own what they
// capture (by value: the caller's stack is gone in a browser).
int run_frame_loop(std::function<bool()> frame, std::function<int()> finish);

}  // namespace lightlab
