// The main window's state and its frame steps, declared for the files that
// define them: app/window_app.cpp (the frame loop: Init, Events, Update, UI,
// Draw, Present), app/window_loads.cpp (loads applied, models queued,
// shaders, saving) and app/window_pitfalls.cpp (the pitfall split's
// measurement and its demonstration scenes). Only those files include it;
// the rest of the program calls run_window() (app/window_app.hpp).
#pragma once

#include "app/cli.hpp"
#include "app/data_dir.hpp"
#include "app/camera_input.hpp"
#include "app/key_bindings.hpp"
#include "app/load_queue.hpp"
#include "app/pitfall_visibility.hpp"
#include "app/shader_watcher.hpp"
#include "app/ui_layer.hpp"
#include "app/view_layout.hpp"
#include "app/window_probe.hpp"
#include "app/window_session.hpp"
#include "gpu/overlay_renderer.hpp"
#include "gpu/renderer.hpp"
#include "gpu/texture.hpp"
#include "platform/frame_events.hpp"
#include "scene/asset_cache.hpp"
#include "scene/geometry.hpp"
#include "scene/scene.hpp"
#include "scene/scene_file.hpp"
#include "ui/overlay.hpp"
#include "ui/scene_panel.hpp"

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

using WindowClock = std::chrono::steady_clock;

inline double seconds_since(WindowClock::time_point start) {
    return std::chrono::duration<double>(WindowClock::now() - start).count();
}

// The first scene, read before the window opens: a bad file (SceneError)
// or a model that does not load (GeometryError) ends the program, exit 2.
struct FirstScene {
    std::string path;
    Scene scene;
    std::vector<std::string> warnings;
    std::map<std::string, ObjectGeometry> models;  // its model files, processed (progress on stderr)
};
FirstScene load_first_scene(const RunConfig& cfg);

// The window's sizes this frame.
struct FrameLayout {
    WindowSize drawable, win;  // pixels; window coordinates (points)
    float pixel_scale = 1.0f;  // pixels per point
    int panel_px = 0;          // the panel strip's width (0: hidden)
    int gap = 1;               // pixels between views
};

// GL's debug output, installed before the first GL object is made. WebGL2
// has none (the browser's console reports GL errors itself).
struct GlDebugOutput {
#ifndef __EMSCRIPTEN__
    GlDebugOutput() { install_gl_debug_output(false); }
#endif
};

// The pitfall split's measurement (app/pitfall_visibility.hpp) and the
// demonstration scene shown from its notice (app/window_pitfalls.cpp).
struct PitfallSplitState {
    std::vector<PitfallShown> shown;  // measured when `key` changes
    std::string key;                  // what the last measurement was of; empty: measure again
    std::string said;                 // the last line said on stderr, said again only when it changes
    int notice_frames = 0;            // frames the notice has been on screen
    struct DemoReturn {  // the user's scene, kept while a demonstration scene is shown
        Scene scene;
        std::string path;
        Pitfalls pitfalls;
    };
    std::optional<DemoReturn> demo_return;
    std::string demo_path;
};

class WindowApp {
public:
    WindowApp(const RunConfig& cfg, FirstScene first);

    bool quit() const { return quit_; }
    // Events: false when the window is minimized (nothing to draw this time).
    bool handle_events();
    FrameLayout update();          // time, camera, animation, shader files; the sizes
    void build_ui(const FrameLayout& f);  // panel edits and finished loads applied; the probe
    void draw(const FrameLayout& f);      // the views, their overlays, the UI
    void present(const FrameLayout& f);   // screenshots, then the frame on screen
    int finish();                         // --timing; the exit code

private:
    // Events
    void handle_mouse(const SDL_Event& e, bool ui_mouse);
    void handle_key(const KeyBinding& binding);
    // UI
    PanelRequests draw_windows(const FrameLayout& f);
    void refresh_shadow_view();
    void carry_out(const PanelRequests& rq);
    void draw_labels(const FrameLayout& f);
    void sync_scene(Scene before);
    // The pitfall split on a scene that cannot show a mistake (app/window_pitfalls.cpp)
    void check_pitfalls(const FrameLayout& f);
    std::string pitfall_key() const;
    void show_demonstration(std::string_view pitfall);
    void back_from_demonstration();
    // Files: scenes, models, shaders, the scene saved (app/window_loads.cpp)
    void add_model(const std::string& path);
    void open_dropped(const std::string& path);
    void queue_model_edits(const Scene& before);
    void load(const std::string& path);
    void queue_load(LoadRequest request);
    void pump_loads(bool take_finished);
    void apply_load(ReadyLoad ready);
    void apply_scene(SceneLoadResult r, const std::string& path);
    void apply_objects(LoadRequest& done);
    std::vector<std::string> sync_assets(const Scene& scene);
    void reload_shaders();
    void save();
    void frame_selection();
    std::vector<std::string> watched_shaders() const;
    void message_error(const std::string& text);
    void message_info(const std::string& text);

    static constexpr float kPanelWidth = 400.0f;  // points

    const RunConfig cfg_;  // a copy: in a browser the frames outlive run_window()'s caller
    const WindowClock::time_point start_ = WindowClock::now();
    Scene scene_;
    PanelState st_;
    WindowSession session_;  // the window, ImGui (made once the scene is read), timing, screenshots
    SdlWindow& window_ = session_.window();
    [[maybe_unused]] GlDebugOutput gl_debug_;  // nothing in a browser
    Renderer renderer_{shader_dir()};
    OverlayRenderer overlays_{shader_dir()};
    UiLayer ui_layer_{shader_dir()};  // the panel, redrawn only when it changes
    AssetCache assets_;  // the meshes and images the renderer uploads, the probe and the overlays read
    CameraController camera_;
    OverlaySettings overlay_settings_;
    DebugView debug_view_ = DebugView::Shaded;
    WindowProbe probe_;
    ShaderWatcher watcher_;
    FrameEvents events_;
    Texture shadow_view_;  // the shadow map window's image, refreshed twice a second
    bool has_shadow_view_ = false;
    WindowClock::time_point shadow_view_time_ = WindowClock::now() - std::chrono::seconds(1);
    LoadQueue loads_;  // destroyed (cancelled, joined) before the window

    double now_ = 0.0, last_poll_ = 0.0, last_frame_ = 0.0, shown_ms_at_ = 0.0;
    double animation_seconds_ = 0.0;  // the scene's clock for spins (scene/animation.hpp)
    bool panel_visible_, quit_ = false, screenshot_now_ = false;
    bool panel_on_screen_ = false;  // the window shows the panel of the last frame presented
    bool views_only_ = false;       // this frame presents only the views (the panel stays on screen)
    bool probe_opens_window_ = false;  // a probe unfolds the probe window
    bool click_down_ = false;          // a left press that may become a probe click
    int click_x_ = 0, click_y_ = 0;
    int frame_ = 0, exit_code_ = 0;
    float pixel_scale_ = 1.0f;
    float panel_points_ = kPanelWidth;  // the panel strip's width last frame, in window coordinates
    Viewport area_{0, 0, 1, 1};         // the scene area, right of the panel
    std::vector<ViewCell> cells_;       // this frame's views
    Scene drawn_;                       // this frame's scene, posed (spins, lights that follow objects)
    PitfallSplitState pitfalls_;
};

}  // namespace lightlab
