// The window's second ImGui window, at the top right: the overlays'
// settings and the pixel probe's numbers (ui/overlay_panel.hpp,
// ui/probe_panel.hpp), folded until the first probe. Widgets only, no GL.
// See also ui/shadow_map_window.hpp and ui/load_progress_bar.hpp, the
// window's other small ImGui windows.
#pragma once

#include "ui/overlay.hpp"
#include "ui/probe.hpp"
#include "ui/probe_panel.hpp"

#include <optional>

namespace lightlab {

// What the probe window shows, and what it edits.
struct ProbeWindowContent {
    OverlaySettings& overlays;
    DebugView& debug_view;                    // the false-colour views
    const std::optional<ProbeResult>& probe;  // the last probe; empty: none, or the background
    const std::optional<Rgb8>& gpu_pixel;     // the GPU's pixel at the probe, once read back
    bool probed_background = false;
};

// `unfold`: open it this frame (a probe was just taken). `window_width`,
// `window_height`: the window's size in points (it starts at the top right).
void draw_probe_window(const ProbeWindowContent& content, bool unfold, float window_width, float window_height);

}  // namespace lightlab
