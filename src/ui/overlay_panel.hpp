// The overlays' settings as a Dear ImGui panel: vertex and face normals and
// their length, wireframe, lights in the scene, the probe's arrows and their
// length, the false-colour view (di, si, normal) and the UI language.
// Widgets only (no GL calls); labels from ui/strings.hpp.
#pragma once

#include "lighting/lighting.hpp"
#include "ui/overlay.hpp"

namespace lightlab {

// Emit the widgets into the current ImGui window. `false_colour` is the
// view's ViewSettings::debug_view. Switching the language calls
// set_language(). Returns true when anything changed this frame.
bool draw_overlay_panel(OverlaySettings& settings, DebugView& false_colour);

}  // namespace lightlab
