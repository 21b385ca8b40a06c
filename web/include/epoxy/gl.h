// The web build's <epoxy/gl.h>: in a browser GL is WebGL2, which emscripten
// exposes as OpenGL ES 3.0 with its own headers and no loader. The sources
// include <epoxy/gl.h> on both platforms; what ES 3.0 lacks is behind
// LIGHTLAB_GLES in the code (gpu/gl_features.hpp), never declared here.
#pragma once
#include <GLES3/gl3.h>
#define LIGHTLAB_GLES 1
