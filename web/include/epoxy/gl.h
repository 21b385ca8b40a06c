// The web build's <epoxy/gl.h>: in a browser GL is WebGL2, which emscripten
// exposes as OpenGL ES 3.0 with its own headers and no loader. The sources
// include <epoxy/gl.h> on both platforms; what ES 3.0 lacks is decided at
// run time from the context (gpu/gl_features.hpp).
#pragma once
#include <GLES3/gl3.h>
