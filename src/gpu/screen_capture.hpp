// Reading the window's back buffer into an image (F12 and --screenshot).
// See also gpu/framebuffer.hpp, which reads offscreen targets.
#pragma once

#include "scene/image.hpp"

#include <array>
#include <cstdint>

namespace lightlab {

// The default framebuffer's back buffer, width x height pixels, as RGB with
// the top row first. Call after drawing and before the swap.
Image read_back_buffer(int width, int height);

// One pixel of the back buffer, GL coordinates (y from the bottom): the
// GPU's colour beside the probe's CPU reference.
std::array<std::uint8_t, 3> read_back_pixel(int x, int y);

}  // namespace lightlab
