// Reading the window's back buffer into an image (F12 and --screenshot).
// See also gpu/framebuffer.hpp, which reads offscreen targets.
#pragma once

#include "scene/image.hpp"

namespace lightlab {

// The default framebuffer's back buffer, width x height pixels, as RGB with
// the top row first. Call after drawing and before the swap.
Image read_back_buffer(int width, int height);

}  // namespace lightlab
