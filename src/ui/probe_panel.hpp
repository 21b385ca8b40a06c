// The pixel probe's numbers as a Dear ImGui panel: the surface point, n, e,
// a table per light (toLight, distance, attenuation, di, r or h, si, the
// diffuse and specular contributions), the ambient term, Gouraud's vertex
// values and weights, and the final colour from the CPU reference beside the
// GPU's pixel. Widgets only (no GL calls); labels from ui/strings.hpp.
// See also ui/probe.hpp (the numbers) and ui/overlay.hpp (the arrows' colours).
#pragma once

#include "ui/probe.hpp"

#include <array>
#include <cstdint>
#include <optional>

namespace lightlab {

using Rgb8 = std::array<std::uint8_t, 3>;

// Emit the probe's widgets into the current ImGui window (the caller owns
// Begin/End or a collapsing header). `probe` empty: a hint to click a
// surface, or "background" when `probed_background`. `gpu_pixel`: the GPU's
// colour at the probed pixel (read back by the window), shown beside the CPU
// reference's with the difference in levels.
void draw_probe_panel(const std::optional<ProbeResult>& probe, const std::optional<Rgb8>& gpu_pixel,
                      bool probed_background = false);

}  // namespace lightlab
