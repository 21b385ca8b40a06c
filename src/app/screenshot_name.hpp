// The name F12 gives a screenshot (docs/controls.md).
#pragma once

#include <string>

namespace lightlab {

// `lightlab-YYYYMMDD-HHMMSS.png` in the current folder, local time, as an
// absolute path; `-2`, `-3`, ... appended while a file of that name exists.
std::string screenshot_name();

}  // namespace lightlab
