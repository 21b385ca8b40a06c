// A student's GLSL made to finish: every for and while loop's condition
// also asks lightlab_loop_guard(), which lets one shader invocation run at
// most `limit` loop iterations in all (GLSL has no recursion, so loops are
// the only way a shader never ends). Used in a browser, where the check
// runs in the page's own WebGL context and a shader that never finishes
// would hang the page (docs/web.md); the desktop's check runs the shaders
// in a child process with a time limit instead (app/exercise_command.cpp).
// Pure text; the original is compiled first, so its messages keep their
// line numbers, and only a program that built is guarded.
#pragma once

#include "scene/image.hpp"

#include <optional>
#include <string>

namespace lightlab {

inline constexpr int kLoopGuardLimit = 4096;  // iterations per vertex or fragment, all loops together

// `source` with its loops guarded and its main() renamed, and a new main()
// that calls it, then runs `when_capped` (a GLSL statement, e.g. writing a
// marker colour) if the guard stopped a loop. Nullopt when `source` has no
// `void main(` to wrap.
std::optional<std::string> guard_loops(const std::string& source, int limit, const std::string& when_capped);

// The name of the fragment shader's vec4 output ("out vec4 NAME;"), or
// empty when there is no such single declaration.
std::string fragment_output_name(const std::string& source);

// What the guarded fragment shader writes where the guard stopped a loop
// (magenta, 255 0 255), and whether a picture has such a pixel. The
// guarded vertex shader puts its vertex outside the view instead.
inline constexpr const char* kLoopCappedColour = "vec4(1.0, 0.0, 1.0, 1.0)";
bool shows_capped_loop(const Image& image);

}  // namespace lightlab
