// The window's one panel (Dear ImGui): view settings, objects, lights,
// files and messages. It edits scene structs and panel state and returns
// requests (save, load, screenshot...) for the frame loop to carry out; it
// never calls GL (gpu/ does, for the frame loop of app/window_app.cpp).
// See also docs/controls.md for the keys behind each request.
#pragma once

#include "lighting/lighting.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>
#include <vector>

namespace lightlab {

// A line on screen: an error stays until dismissed, info fades with time.
struct PanelMessage {
    std::string text;
    bool error = false;
    double shown_at = 0.0;  // seconds since the window opened
};

// What the panel shows and edits besides the scene itself.
struct PanelState {
    // Selection
    int selected_object = -1;
    int selected_light = -1;

    // View
    ViewLayout layout = ViewLayout::Single;
    Pitfalls pitfalls;  // used by the views (all of them unless PitfallSplit)
    bool vsync = true;
    bool show_shadow_map = false;  // a window with the shadow map as the light sees it
    bool auto_orbit = false;
    float auto_orbit_degrees_per_second = 20.0f;
    bool fly_mode = false;  // shown; the C key or the checkbox toggles
    float fly_speed = 3.0f;

    // Files
    std::string scene_path;       // where Ctrl+S saves; empty: not saved yet
    std::string load_path;        // the path field (Ctrl+O focuses it)
    bool focus_load_field = false;
    std::string new_model_path;   // "add a model file" field
    int add_shape_kind = 1;       // the "add shape" choice: plane, sphere, torus, cube, teapot
    std::string last_screenshot;  // shown after F12
    std::map<int, std::string> hidden_textures;  // texture paths switched off, by object index

    // Status (set by the frame loop)
    double frame_ms = 0.0;        // smoothed, every frame
    double shown_frame_ms = 0.0;  // what the panel shows: frame_ms, taken twice a second
    std::string gl_renderer;
    std::size_t triangles = 0;
    std::string shader_error;  // the last failed reload's log, file:line; empty when good
    std::vector<PanelMessage> messages;

    void error(const std::string& text, double now) { messages.push_back({text, true, now}); }
    void info(const std::string& text, double now) { messages.push_back({text, false, now}); }
};

// What the user asked for this frame; the frame loop does it.
struct PanelRequests {
    bool save = false;
    bool load = false;            // load state.load_path
    bool reload_shaders = false;
    bool screenshot = false;
    bool frame_selection = false;
    bool reset_camera = false;
    bool toggle_camera_mode = false;
    bool vsync_changed = false;
    bool add_model = false;       // state.new_model_path
};

// The panel, docked on the left, `width` points wide and the window's
// height tall. Edits apply to `scene` at once.
// The panel draws no background: the caller clears its strip to this
// colour first (the style's window background over `behind`, blended).
glm::vec3 panel_background(const glm::vec3& behind);
PanelRequests draw_scene_panel(Scene& scene, PanelState& state, float width, float height);

// Messages and the shader error over the scene area (bottom left of it),
// drawn even when the panel is hidden. `now` in seconds; info lines go after 6 s.
void draw_messages(PanelState& state, double now, float left, float bottom, float width);

// A label in the top-left corner of a view (grid cells, split halves), in
// window coordinates, wrapped to the view's width `max_width`.
void draw_view_label(float x, float y, const char* text, float max_width);
// The height two rows of view labels take: windows that open at the top of
// the views (the probe) open below it, so no label runs under their header.
float view_label_rows_height();

// A new object of a built-in kind with the scene's usual look (not Mesh).
Object make_object(ShapeKind kind, int serial);

}  // namespace lightlab
