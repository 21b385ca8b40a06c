// One pixel of the bound read framebuffer, for the probe panel's "GPU pixel"
// beside the CPU reference's colour (ui/probe_panel.hpp).
#pragma once

#include "gpu/renderer.hpp"

#include <array>
#include <cstdint>
#include <optional>

namespace lightlab {

// The RGB of pixel (x, y) of `viewport` (y from the viewport's top, as
// probe_pixel() counts) in the framebuffer bound for reading; empty outside
// the viewport. Read after drawing and before swapping buffers. Compare with
// a probe only where the view was drawn with one sample per pixel: with
// multisampling, silhouette pixels are blends.
std::optional<std::array<std::uint8_t, 3>> read_pixel(const Viewport& viewport, int x, int y);

}  // namespace lightlab
