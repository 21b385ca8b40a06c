// The shaders' first lines as text, without GL (CPU-tested): the header of
// desktop OpenGL 3.3 core or of OpenGL ES 3.0 (WebGL2), and the rewrite that
// puts it in place of a file's own #version line, whatever version that
// line says. gpu/gl_features.hpp picks the header for the current context.
#pragma once

#include <string>

namespace lightlab {

// "#version 330 core", or "#version 300 es" and the default precisions ES
// needs (highp throughout: the lab's numbers must match the CPU reference).
const std::string& glsl_header_text(bool es);

// The 0-based line of `source`'s #version directive: the first line that,
// outside comments, starts with `#version` (or `# version`); -1 when none.
int glsl_version_line(const std::string& source);

// `source` with that directive (from its '#' to the line's end) removed and
// `header` put first (GLSL ES wants
// #version on the very first line; comments may come before it in a file,
// and a #line after the header keeps the messages' line numbers). A source
// without a #version line is returned as it is.
std::string replace_glsl_version(const std::string& source, const std::string& header);

// `source` with every uniform's initializer taken out (`uniform vec3
// light_pos = vec3(0, 5, 5);` becomes `uniform vec3 light_pos;`), newlines
// kept: GLSL ES 3.00 has no uniform initializers, and the course's own
// shaders give them. The checker sets every uniform it knows anyway; one it
// does not know is warned about as never set.
std::string without_uniform_initializers(const std::string& source);

}  // namespace lightlab
