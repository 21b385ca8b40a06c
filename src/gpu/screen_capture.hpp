// Reading the window's back buffer into an image (F12 and --screenshot).
// See also gpu/framebuffer.hpp, which reads offscreen targets.
#pragma once

#include "scene/image.hpp"

namespace lightlab {

// The default framebuffer's back buffer, width x height pixels, as RGB with
// the top row first. Call after drawing and before the swap.
Image read_back_buffer(int width, int height);

// The bound read framebuffer's pixels from (0, 0), width x height, as RGB
// with the top row first. Read as RGBA bytes, the one format OpenGL ES 3.0
// (WebGL2) must accept, and packed to RGB here.
Image read_rgb_top_first(int width, int height);

}  // namespace lightlab
