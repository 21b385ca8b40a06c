// The interactive window's frame loop: `lightlab [--scene FILE]`. Events ->
// camera and shortcuts, panel edits -> scene, renderer draws the views,
// ImGui on top; shader files watched and reloaded; screenshots and saves.
// Scriptable for tests (--frames, --screenshot, --window-size, --view, ...).
#pragma once

#include "app/cli.hpp"
#include "gpu/renderer.hpp"
#include "scene/scene.hpp"
#include "ui/scene_panel.hpp"

#include <functional>

union SDL_Event;

namespace lightlab {

// Extension points of the frame loop for the "equation made visible"
// modules (probe, overlays, language): each is called if set. They let those
// modules join without the loop knowing their insides.
struct WindowHooks {
    // After the scene is drawn into one view: overlays (wireframe, normals,
    // light gizmos, false colour) draw into the same viewport.
    std::function<void(const Scene&, const ViewSettings&, const Viewport&)> draw_overlays;
    // An SDL event the loop did not use itself (probe clicks, F1 and other
    // overlay keys); return true if taken. `ui_wants_mouse` as ImGui says.
    std::function<bool(const SDL_Event&, bool ui_wants_mouse)> on_event;
    // Inside the frame, after the scene panel: extra ImGui panels (the probe panel).
    std::function<void(Scene&)> draw_panels;
};

// Open the window and run until closed, Esc, or --frames. Returns the exit
// code; a bad scene file throws SceneError (the CLI prints its one line).
int run_window(const RunConfig& cfg, const WindowHooks& hooks = {});

}  // namespace lightlab
