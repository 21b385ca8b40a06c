// The interactive window's frame loop: `lightlab [--scene FILE]`. Events ->
// camera and shortcuts, panel edits -> scene, renderer draws the views,
// ImGui on top; shader files watched and reloaded; screenshots and saves.
// Scriptable for tests (--frames, --screenshot, --window-size, --view, ...).
// The "equation made visible" modules join here: the pixel probe
// (ui/probe.hpp, a click or P), the overlays (gpu/overlay_renderer.hpp:
// normals, wireframe F1, light gizmos, the probe's arrows), the false-colour
// views and the language (ui/overlay_panel.hpp, ui/strings.hpp).
#pragma once

#include "app/cli.hpp"
#include "gpu/renderer.hpp"
#include "scene/scene.hpp"
#include "ui/scene_panel.hpp"

namespace lightlab {

// Open the window and run until closed, Esc, or --frames. Returns the exit
// code; a bad scene file throws SceneError (the CLI prints its one line).
int run_window(const RunConfig& cfg);

}  // namespace lightlab
