// The interactive window's frame loop (see window_app.hpp): run_window()
// reads as Init, then per frame Events / Update / UI / Draw / Present; the
// steps are WindowApp's methods below, the concepts they use live in their
// own files (app/load_queue, app/view_layout, app/key_bindings,
// platform/frame_events, app/shader_watcher, app/screenshot_name,
// app/frame_timing, app/selection_bounds, ui/probe_window,
// ui/shadow_map_window, ui/load_progress_bar, gpu/frame_target,
// app/imgui_session).
#include "app/window_app.hpp"

#include "app/camera_input.hpp"
#include "app/data_dir.hpp"
#include "platform/frame_events.hpp"
#include "platform/frame_loop.hpp"
#include "app/frame_timing.hpp"
#include "app/imgui_session.hpp"
#include "app/key_bindings.hpp"
#include "app/load_progress.hpp"
#include "app/load_queue.hpp"
#include "app/pitfall_visibility.hpp"
#include "app/screenshot_name.hpp"
#include "app/selection_bounds.hpp"
#include "app/shader_watcher.hpp"
#include "app/ui_layer.hpp"
#include "app/view_layout.hpp"
#include "gpu/frame_target.hpp"
#include "gpu/overlay_renderer.hpp"
#include "gpu/screen_capture.hpp"
#include "gpu/texture.hpp"
#include "platform/sdl_window.hpp"
#include "scene/animation.hpp"
#include "scene/asset_cache.hpp"
#include "scene/geometry.hpp"
#include "scene/geometry_job.hpp"
#include "scene/model_import.hpp"
#include "scene/scene_file.hpp"
#include "ui/load_progress_bar.hpp"
#include "ui/overlay.hpp"
#include "ui/pitfall_notice.hpp"
#include "ui/probe.hpp"
#include "ui/probe_window.hpp"
#include "ui/shadow_map_window.hpp"
#include "ui/strings.hpp"

#include <SDL.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <system_error>
#include <vector>

namespace lightlab {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr float kPanelWidth = 400.0f;        // points
constexpr double kShaderPollSeconds = 0.5;   // how often shader files' mtimes are checked
constexpr float kGridGapPoints = 4.0f;
constexpr float kGapGrey = 32.0f / 255.0f;   // the grid PNG's margin colour
// While a model loads in the background, frames come at most this often, so
// the loader gets the CPU the drawing (llvmpipe's threads) would take.
constexpr double kLoadingFrameSeconds = 0.1;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void apply_overrides(Scene& s, const RunConfig& cfg) {
    if (cfg.shading) s.shading = *cfg.shading;
    if (cfg.terms) s.terms = *cfg.terms;
    if (cfg.specular_model) s.specular_model = *cfg.specular_model;
}

// The first scene, read before the window opens: a bad file (SceneError)
// or a model that does not load (GeometryError) ends the program, exit 2.
struct FirstScene {
    std::string path;
    Scene scene;
    std::vector<std::string> warnings;
    std::map<std::string, ObjectGeometry> models;  // its model files, processed (progress on stderr)
};

FirstScene load_first_scene(const RunConfig& cfg) {
    FirstScene first;
    first.path = cfg.scene_path.empty() ? default_scene_path() : cfg.scene_path;
    SceneLoadResult loaded = load_scene_file(first.path);
    first.scene = std::move(loaded.scene);
    first.warnings = std::move(loaded.warnings);
    apply_overrides(first.scene, cfg);
    first.scene.light_animations.resize(first.scene.lights.size());
    // Before the window opens, so that no window stands frozen meanwhile.
    StderrLoadProgress progress;
    for (const Object& o : objects_to_load(first.scene, {}))
        first.models.emplace(geometry_key(first.scene, o), build_geometry(first.scene, o, std::ref(progress)));
    return first;
}

// A probe asked for (a click, P) at a point in window coordinates, done once
// the frame's scene and views are known.
struct ProbeRequest {
    bool pending = false;
    bool report = false;       // print the result once this frame has the GPU's pixel
    float x = 0.0f, y = 0.0f;  // window coordinates, y from the top
};

// The probe's state between frames.
struct ProbeState {
    std::optional<ProbeResult> result;
    bool background = false;
    std::optional<Rgb8> gpu_pixel;
    int cell = -1;             // the view it was taken in
    bool read_pending = false;
    bool in_page_status = false;  // this result's numbers are in the page's status (platform/frame_loop.hpp)
};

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

class WindowApp {
public:
    WindowApp(const RunConfig& cfg, FirstScene first);
    ~WindowApp();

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
    void add_model(const std::string& path);
    void open_dropped(const std::string& path);
    void handle_key(const KeyBinding& binding);
    // UI
    PanelRequests draw_windows(const FrameLayout& f);
    void carry_out(const PanelRequests& rq);
    void queue_model_edits(const Scene& before);
    void draw_labels(const FrameLayout& f);
    void sync_scene(Scene before);
    void take_probe(const FrameLayout& f);
    // The pitfall split on a scene that cannot show a mistake (app/pitfall_visibility.hpp)
    void check_pitfalls(const FrameLayout& f);
    void show_demonstration(std::string_view pitfall);
    void back_from_demonstration();
    void report_probe();
    // Files: scenes, models, shaders, the scene saved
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

    const RunConfig cfg_;  // a copy: in a browser the frames outlive run_window()'s caller
    const Clock::time_point start_ = Clock::now();
    Scene scene_;
    PanelState st_;
    SdlWindow window_;
    std::optional<ImGuiSession> imgui_;  // made once the scene's fonts are known, gone before the window
    [[maybe_unused]] GlDebugOutput gl_debug_;  // nothing in a browser
    Renderer renderer_{shader_dir()};
    OverlayRenderer overlays_{shader_dir()};
    UiLayer ui_layer_{shader_dir()};  // the panel, redrawn only when it changes
    AssetCache assets_;  // the meshes and images the renderer uploads, the probe and the overlays read
    CameraController camera_;
    OverlaySettings overlay_settings_;
    DebugView debug_view_ = DebugView::Shaded;
    ProbeRequest probe_request_;
    ProbeState probe_;
    ShaderWatcher watcher_;
    FrameTiming timing_;
    FrameEvents events_;
    Texture shadow_view_;  // the shadow map window's image, refreshed twice a second
    bool has_shadow_view_ = false;
    Clock::time_point shadow_view_time_ = Clock::now() - std::chrono::seconds(1);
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
    std::vector<PitfallShown> pitfalls_shown_;  // measured twice a second in the pitfall split
    double pitfalls_measured_at_ = -1.0;
    std::string pitfalls_said_;  // the last line said on stderr, said again only when it changes
    int notice_frames_ = 0;      // frames the notice has been on screen
    struct DemoReturn {  // the user's scene, kept while a demonstration scene is shown
        Scene scene;
        std::string path;
        Pitfalls pitfalls;
    };
    std::optional<DemoReturn> demo_return_;
    std::string demo_path_;
};

// ---------------------------------------------------------------------------
// Init
// ---------------------------------------------------------------------------

WindowApp::WindowApp(const RunConfig& cfg, FirstScene first)
    : cfg_(cfg),
      scene_(std::move(first.scene)),
      window_("LightLab: " + fs::path(first.path).filename().string(), cfg.window.width, cfg.window.height),
      camera_(scene_.camera),
      timing_(cfg.window.timing, cfg.window.frames),
      panel_visible_(cfg.window.panel) {
    debug_view_ = cfg.debug_view;
    st_.scene_path = st_.load_path = first.path;
    st_.layout = layout_from_name(cfg.window.view);
    st_.pitfalls = cfg.window.pitfalls;
    st_.vsync = cfg.window.vsync;
    for (const std::string& w : first.warnings) {
        std::fprintf(stderr, "warning: %s\n", w.c_str());
        st_.error(w, 0.0);
    }
    if (!window_.set_vsync(st_.vsync) && st_.vsync) st_.vsync = window_.vsync();
    // Adding, removing or retyping a light never waits for a compile: the
    // faster fixed-count program is built once the lights are left alone.
    renderer_.set_specialisation_delay(std::chrono::milliseconds(500));
    for (auto& [key, g] : first.models) {
        assets_.provide(key, std::move(g));
    }
    for (const std::string& w : sync_assets(scene_)) {  // a GeometryError here is a bad scene: exit 2
        std::fprintf(stderr, "warning: %s\n", w.c_str());
        st_.error(w, 0.0);
    }
    st_.gl_renderer = window_.renderer();
    pixel_scale_ = float(window_.drawable_size().width) / float(std::max(1, window_.window_size().width));
    set_language(cfg.window.hungarian ? Language::Hungarian : Language::English);

    std::string font_error;
    imgui_.emplace(window_, &font_error);  // ImGui with DejaVu Sans (ő and ű) at the display's pixel density
    if (!font_error.empty()) st_.error(font_error, 0.0);

    watcher_.changed(watched_shaders());  // first look: remember the times
}

WindowApp::~WindowApp() { imgui_.reset(); }  // ImGui's GL objects go while the context is there

int WindowApp::finish() {
    if (timing_.enabled()) timing_.print(panel_visible_, window_.drawable_size(), ui_layer_.stats());
    return exit_code_;
}

// ---------------------------------------------------------------------------
// Events: ImGui first, then the camera (mouse), then the key table
// ---------------------------------------------------------------------------

bool WindowApp::handle_events() {
    const ImGuiIO& io = ImGui::GetIO();
    events_.begin_frame();
    SDL_Event e;
    while (events_.next(e)) {
        imgui_->process_event(e);
        if (e.type == SDL_QUIT) quit_ = true;
        if (e.type == SDL_DROPFILE && e.drop.file) {
            const std::string dropped = e.drop.file;
            SDL_free(e.drop.file);  // the event's copy is ours to free
            open_dropped(dropped);
            continue;
        }
        if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) quit_ = true;
        if (e.type == SDL_WINDOWEVENT) panel_on_screen_ = false;  // exposed, resized, restored: send it whole
        // ImGui's flag is a frame old; the panel's strip is known now, so a
        // click or wheel over it never reaches the camera, however slow the frame.
        int mouse_x = 0;
        if (e.type == SDL_MOUSEBUTTONDOWN) mouse_x = e.button.x;
        else if (e.type == SDL_MOUSEWHEEL) SDL_GetMouseState(&mouse_x, nullptr);
        const bool over_panel = panel_visible_ && (e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEWHEEL) &&
                                float(mouse_x) < panel_points_;
        const bool ui_mouse = over_panel || (panel_visible_ && io.WantCaptureMouse);
        const bool ui_keys = panel_visible_ && io.WantCaptureKeyboard;
        handle_mouse(e, ui_mouse);
        if (camera_.handle_event(e, ui_mouse, float(area_.height) / std::max(pixel_scale_, 1e-3f))) continue;
        if (e.type != SDL_KEYDOWN || ui_keys) continue;
        if (const KeyBinding* b = find_pressed_key(e.key.keysym.sym, e.key.keysym.mod)) handle_key(*b);
    }
    // A minimized window draws nothing: sleep until something happens.
    if (window_.minimized() && !quit_) {
        SDL_WaitEvent(nullptr);
        return false;
    }
    return true;
}

// A left click that does not move (a drag orbits) probes the pixel under it.
void WindowApp::handle_mouse(const SDL_Event& e, bool ui_mouse) {
    if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT && !ui_mouse) {
        click_down_ = true;
        click_x_ = e.button.x;
        click_y_ = e.button.y;
    }
    if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT && click_down_) {
        click_down_ = false;
        if (std::abs(e.button.x - click_x_) <= 2 && std::abs(e.button.y - click_y_) <= 2)
            probe_request_ = {true, false, float(e.button.x), float(e.button.y)};
    }
}

// What a pressed key does (app/key_bindings.hpp; docs/controls.md).
void WindowApp::handle_key(const KeyBinding& binding) {
    switch (binding.action) {
        case KeyAction::Quit: quit_ = true; break;
        case KeyAction::ShadingFlat: scene_.shading = ShadingMode::Flat; break;
        case KeyAction::ShadingGouraud: scene_.shading = ShadingMode::Gouraud; break;
        case KeyAction::ShadingPhong: scene_.shading = ShadingMode::Phong; break;
        case KeyAction::TermsA: scene_.terms = TermSet::A; break;
        case KeyAction::TermsAD: scene_.terms = TermSet::AD; break;
        case KeyAction::TermsADS: scene_.terms = TermSet::ADS; break;
        case KeyAction::ToggleGrid:
            st_.layout = st_.layout == ViewLayout::Grid ? ViewLayout::Single : ViewLayout::Grid;
            break;
        case KeyAction::ToggleCameraMode: camera_.toggle_mode(); break;
        case KeyAction::FrameSelection: frame_selection(); break;
        case KeyAction::ResetCamera: camera_.reset(); break;
        case KeyAction::TogglePanel: panel_visible_ = !panel_visible_; break;
        case KeyAction::ToggleWireframe: overlay_settings_.wireframe = !overlay_settings_.wireframe; break;
        case KeyAction::ProbeUnderMouse: {
            int mx = 0, my = 0;
            SDL_GetMouseState(&mx, &my);
            probe_request_ = {true, false, float(mx), float(my)};
            break;
        }
        case KeyAction::Screenshot: screenshot_now_ = true; break;
        case KeyAction::Save: save(); break;
        case KeyAction::FocusLoadField: panel_visible_ = st_.focus_load_field = true; break;
        case KeyAction::ReloadShaders: reload_shaders(); break;
        default: break;  // held keys: the fly camera reads them (camera_input.cpp)
    }
}

// ---------------------------------------------------------------------------
// Update: time, camera, animation, shader files; the frame's sizes
// ---------------------------------------------------------------------------

FrameLayout WindowApp::update() {
    now_ = seconds_since(start_);
    const double real_ms = (now_ - last_frame_) * 1000.0;
    if (frame_ > 0) st_.frame_ms = st_.frame_ms == 0.0 ? real_ms : st_.frame_ms * 0.9 + real_ms * 0.1;  // smoothed
    // The panel's figure changes twice a second, not every frame: a
    // still panel is then drawn once and copied (app/ui_layer.hpp).
    if (now_ - shown_ms_at_ >= 0.5 || st_.shown_frame_ms == 0.0) {
        st_.shown_frame_ms = st_.frame_ms;
        shown_ms_at_ = now_;
    }
    timing_.add(frame_, real_ms);
    float dt = float(std::min(now_ - last_frame_, 0.25));  // a stall must not throw the camera away
    if (cfg_.window.frame_time_ms > 0.0) dt = float(cfg_.window.frame_time_ms / 1000.0);  // --frame-time: reproducible
    last_frame_ = now_;
    camera_.auto_orbit = st_.auto_orbit;
    camera_.auto_orbit_degrees_per_second = st_.auto_orbit_degrees_per_second;
    camera_.fly_speed = st_.fly_speed;
    camera_.update(dt, panel_visible_ && ImGui::GetIO().WantCaptureKeyboard);
    scene_.camera = camera_.camera();
    animate_lights(scene_, dt);
    animation_seconds_ += dt;
    if (now_ - last_poll_ >= kShaderPollSeconds) {
        last_poll_ = now_;
        if (watcher_.changed(watched_shaders())) reload_shaders();
    }

    // The scene area right of the panel, and its views.
    FrameLayout f;
    f.drawable = window_.drawable_size();
    f.win = window_.window_size();
    f.pixel_scale = pixel_scale_ = float(f.drawable.width) / float(std::max(1, f.win.width));
    f.panel_px = panel_visible_ ? std::min(int(kPanelWidth * f.pixel_scale), f.drawable.width / 2) : 0;
    f.gap = std::max(1, int(kGridGapPoints * f.pixel_scale));
    panel_points_ = float(f.panel_px) / f.pixel_scale;
    area_ = {f.panel_px, 0, std::max(1, f.drawable.width - f.panel_px), std::max(1, f.drawable.height)};
    return f;
}

// ---------------------------------------------------------------------------
// UI: finished loads and panel edits apply to the scene before it is drawn
// ---------------------------------------------------------------------------

// The views of the scene as it is now (the panel's layout and pitfalls).
std::vector<ViewCell> views_of(const Scene& scene, const PanelState& st, DebugView debug_view, const Viewport& area,
                               int gap) {
    ViewSettings base = ViewSettings::from_scene(scene);
    base.pitfalls = st.pitfalls;
    base.debug_view = debug_view;  // the false-colour views apply to every cell
    return layout_views(st.layout, area, base, gap);
}

void WindowApp::build_ui(const FrameLayout& f) {
    cells_ = views_of(scene_, st_, debug_view_, area_, f.gap);  // the labels: as the frame began
    imgui_->new_frame();
    pump_loads(true);  // a finished background load is applied before this frame's edits
    Scene before = scene_;  // restored if an edit cannot be built (a model that does not load)
    if (panel_visible_) carry_out(draw_windows(f));
    queue_model_edits(before);
    draw_labels(f);
    sync_scene(std::move(before));
    cells_ = views_of(scene_, st_, debug_view_, area_, f.gap);  // after the panel's edits
    drawn_ = posed(scene_, animation_seconds_);  // spins and lights that follow objects
    check_pitfalls(f);
    take_probe(f);
    ImGui::Render();
}

// In the pitfall split, each mistake switched on is measured on the scene
// as drawn (twice a second, small: a few ms); where it does not show, a
// notice at the bottom of the right half says why and offers a
// demonstration scene. The user's scene is kept meanwhile, and restored by
// "Back to your scene".
void WindowApp::check_pitfalls(const FrameLayout& f) {
    if (st_.layout != ViewLayout::PitfallSplit || cells_.size() < 2) {
        pitfalls_shown_.clear();
        pitfalls_measured_at_ = -1.0;
        return;
    }
    if (pitfalls_measured_at_ < 0.0 || now_ - pitfalls_measured_at_ >= 0.5) {
        pitfalls_measured_at_ = now_;
        pitfalls_shown_ = measure_pitfalls(renderer_, drawn_, cells_[1].view);
    }
    std::vector<PitfallNotice> notices;
    std::vector<std::string_view> hidden;
    std::string line;
    if (demo_return_) {
        notices.push_back({std::string(tr(StringId::BackToScene)) + "###demo_back",
                           std::string(tr(StringId::DemonstrationOf)) + " " + fs::path(demo_path_).filename().string()});
        line = "showing the demonstration " + demo_path_;
    } else {
        for (const PitfallShown& p : pitfalls_shown_) {
            if (p.visible) continue;
            hidden.push_back(p.name);
            notices.push_back({std::string(tr(StringId::ShowDemonstration)) + "###demo_" + std::string(p.name),
                               std::string(tr(StringId::PitfallNotShown)) + " " + pitfall_needs(p.name)});
            line += (line.empty() ? "" : "; ") + std::string(p.name) + " does not show on this scene (" +
                    std::to_string(p.pixels_over) + " pixels differ by more than " + std::to_string(kVisibleLevels) +
                    " levels)";
        }
    }
    const Viewport& right = cells_[1].viewport;  // drawable pixels, y up
    const float x = float(right.x) / f.pixel_scale + 8.0f, width = float(right.width) / f.pixel_scale - 16.0f;
    const float bottom = float(f.drawable.height - right.y) / f.pixel_scale - 8.0f;
    NoticePoint button;
    const int clicked = draw_pitfall_notices(x, bottom, width, notices, &button);
    // For scripts: what, and where to click, once the notice has its place
    // (ImGui sizes a new window in its first frame and places it in the next).
    const std::string said = line + " button at (" + std::to_string(int(button.x)) + ", " + std::to_string(int(button.y)) + ")";
    if (notices.empty()) notice_frames_ = 0;
    else if (++notice_frames_ >= 3 && said != pitfalls_said_) {
        std::fprintf(stderr, "pitfall-split: %s; %s button at (%d, %d)\n", line.c_str(),
                     demo_return_ ? "back" : "demonstration", int(button.x), int(button.y));
        pitfalls_said_ = said;
    }
    if (clicked < 0) return;
    if (demo_return_) back_from_demonstration();
    else show_demonstration(hidden[std::size_t(clicked)]);
}

void WindowApp::show_demonstration(std::string_view pitfall) {
    const PitfallDemo demo = pitfall_demo(pitfall);
    DemoReturn back{scene_, st_.scene_path, st_.pitfalls};
    load(demo.scene_path);  // no model files: applied at once, or a one-line error and the scene stays
    if (st_.scene_path != demo.scene_path) return;
    st_.pitfalls = demo.pitfalls;
    demo_return_ = std::move(back);
    demo_path_ = demo.scene_path;
    pitfalls_measured_at_ = -1.0;
}

void WindowApp::back_from_demonstration() {
    DemoReturn back = std::move(*demo_return_);
    demo_return_.reset();
    try {
        for (const std::string& w : sync_assets(back.scene)) message_error(w);
        scene_ = std::move(back.scene);
        st_.scene_path = back.path;
        st_.pitfalls = back.pitfalls;
        st_.selected_object = st_.selected_light = -1;
        probe_ = ProbeState{};
        camera_.restart(scene_.camera);
        window_.set_title("LightLab: " + fs::path(back.path).filename().string());
        message_info("back to " + (back.path.empty() ? std::string("the default scene") : back.path));
    } catch (const std::exception& e) {  // GeometryError: the demonstration stays
        message_error(e.what());
    }
    pitfalls_measured_at_ = -1.0;
}

// The panel, the probe window and the shadow map window; the panel's requests.
PanelRequests WindowApp::draw_windows(const FrameLayout& f) {
    st_.fly_mode = camera_.mode() == CameraMode::Fly;
    st_.triangles = renderer_.triangle_count();
    PanelRequests rq = draw_scene_panel(scene_, st_, float(f.panel_px) / f.pixel_scale, float(f.win.height));
    draw_probe_window({overlay_settings_, debug_view_, probe_.result, probe_.gpu_pixel, probe_.background},
                      probe_opens_window_, float(f.win.width), float(f.win.height));
    probe_opens_window_ = false;
    if (st_.show_shadow_map) {
        // Read back at most twice a second: the 2048x2048 map drawn into a
        // 512x512 image, then that image read (gpu/shadow_pass.hpp).
        const Clock::time_point now = Clock::now();
        if (now - shadow_view_time_ > std::chrono::milliseconds(500)) {
            shadow_view_time_ = now;
            try {
                Image map = renderer_.shadow_map_image();
                has_shadow_view_ = !map.empty() && scene_.shadows;
                if (has_shadow_view_) shadow_view_ = Texture(map);
            } catch (const std::exception& e) {  // shadow_map_view.frag did not build: said, the window closes
                message_error(e.what());
                st_.show_shadow_map = false;
                has_shadow_view_ = false;
            }
            ui_layer_.invalidate();  // new pixels behind the same kind of draw data
        }
        draw_shadow_map_window(st_.show_shadow_map, has_shadow_view_ ? shadow_view_.id() : 0u);
    }
    return rq;
}

void WindowApp::carry_out(const PanelRequests& rq) {
    if (rq.save) save();
    if (rq.load) load(st_.load_path);
    if (rq.reload_shaders) reload_shaders();
    if (rq.screenshot) screenshot_now_ = true;
    if (rq.frame_selection) frame_selection();
    if (rq.reset_camera) camera_.reset();
    if (rq.toggle_camera_mode) camera_.toggle_mode();
    if (rq.vsync_changed && !window_.set_vsync(st_.vsync)) {
        message_error("vsync: the driver refused the change");
        st_.vsync = window_.vsync();
    }
    if (rq.add_model && !st_.new_model_path.empty()) add_model(st_.new_model_path);
}

void WindowApp::add_model(const std::string& path) {
    // Added once its model is loaded (in the background): queued behind other loads.
    Object o;
    o.shape = ShapeKind::Mesh;
    std::error_code ec;
    fs::path p = fs::absolute(path, ec).lexically_normal();
    o.params.mesh = p.string();  // absolute while queued: the scene's folder may change meanwhile
    o.name = p.stem().string();
    LoadRequest add;
    add.added.push_back(o);
    queue_load(std::move(add));
}

// A file dropped on the window, or opened with the page's file input in a
// browser (web/shell.html sends it as the same SDL_DROPFILE): a scene file
// replaces the scene, any other file is added as a model.
void WindowApp::open_dropped(const std::string& path) {
    if (lower_extension(path) == ".json") {  // scene/model_import.hpp
        st_.load_path = path;
        load(path);
    } else {
        add_model(path);
    }
}

// An edit that needs a model file processed again (a normal map asks for
// tangents; a changed path): the object keeps its current geometry and
// edit until the background load has the new one (then applied as queued).
void WindowApp::queue_model_edits(const Scene& before) {
    if (scene_.objects.size() != before.objects.size()) return;
    LoadRequest edit;
    const std::vector<std::string>& built = assets_.keys();
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
        const Object& o = scene_.objects[i];
        if (o.shape != ShapeKind::Mesh) continue;
        if (std::find(built.begin(), built.end(), geometry_key(scene_, o)) != built.end()) continue;
        edit.replaced.emplace_back(i, o);
        scene_.objects[i] = before.objects[i];
    }
    if (!edit.replaced.empty()) queue_load(std::move(edit));
}

// Labels and messages stay when the panel is hidden (Tab, --no-panel).
void WindowApp::draw_labels(const FrameLayout& f) {
    for (const ViewCell& c : cells_)
        if (!c.label.empty())
            draw_view_label(c.viewport.x / f.pixel_scale,
                            (f.drawable.height - c.viewport.y - c.viewport.height) / f.pixel_scale, c.label.c_str(),
                            c.viewport.width / f.pixel_scale);
    draw_messages(st_, now_, area_.x / f.pixel_scale, float(f.win.height), area_.width / f.pixel_scale);
    if (const GeometryJob* job = loads_.running())
        draw_load_progress(job->progress(), loads_.waiting(), area_.x / f.pixel_scale, 32.0f,
                           area_.width / f.pixel_scale);
}

// The renderer and the CPU geometry follow the edited scene; an edit whose
// geometry cannot be built (GeometryError) is undone.
void WindowApp::sync_scene(Scene before) {
    try {
        for (const std::string& w : sync_assets(scene_)) message_error(w);
    } catch (const std::exception& ex) {
        message_error(ex.what());
        scene_ = std::move(before);
        st_.selected_object = std::min(st_.selected_object, int(scene_.objects.size()) - 1);
    }
}

// The probe: the pixel under a click, in the view it fell in.
void WindowApp::take_probe(const FrameLayout& f) {
    if (!probe_request_.pending) return;
    probe_request_.pending = false;
    probe_request_.report = true;
    const int px = int(probe_request_.x * f.pixel_scale);
    const int py_bottom = f.drawable.height - 1 - int(probe_request_.y * f.pixel_scale);
    for (int i = 0; i < int(cells_.size()); ++i) {
        const Viewport& vp = cells_[std::size_t(i)].viewport;
        if (px < vp.x || px >= vp.x + vp.width || py_bottom < vp.y || py_bottom >= vp.y + vp.height) continue;
        const int x = px - vp.x, y_top = vp.y + vp.height - 1 - py_bottom;
        probe_.result = probe_pixel(drawn_, assets_.geometry(), cells_[std::size_t(i)].view, vp.width, vp.height, x,
                                    y_top, &assets_.textures());
        probe_.background = !probe_.result;
        probe_.gpu_pixel.reset();
        probe_.in_page_status = false;
        probe_.cell = i;
        probe_.read_pending = probe_.result.has_value();
        probe_opens_window_ = true;
        break;
    }
}

// The probe's result on stderr too, for scripts, once the GPU's pixel is in.
void WindowApp::report_probe() {
    if (probe_.result && probe_.gpu_pixel && !probe_.in_page_status) {
        // The page's status carries the probe's numbers (a browser has no stderr to read).
        probe_.in_page_status = true;
        const ProbeResult& r = *probe_.result;
        const auto v3 = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
        nlohmann::json lights = nlohmann::json::array();
        for (const ProbeLight& l : r.at_point.lights)
            lights.push_back({{"light", l.index}, {"di", l.terms.di}, {"si", l.terms.si},
                              {"diffuse", v3(l.terms.diffuse)}, {"specular", v3(l.terms.specular)}});
        page_status_probe(nlohmann::json{{"view", probe_.cell}, {"x", r.x}, {"y", r.y}, {"object", r.object},
                                         {"triangle", r.triangle}, {"ambient", v3(r.at_point.ambient)},
                                         {"lights", lights}, {"lit", v3(r.at_point.lit)}, {"cpu", r.color8},
                                         {"gpu", *probe_.gpu_pixel}}
                              .dump());
    }
    if (probe_request_.report && probe_.result && probe_.gpu_pixel) {
        const ProbeResult& r = *probe_.result;
        std::fprintf(stderr, "probe: view %d pixel (%d, %d) object %zu triangle %d: CPU (%d, %d, %d) GPU (%d, %d, %d)\n",
                     probe_.cell, r.x, r.y, r.object, r.triangle, r.color8[0], r.color8[1], r.color8[2],
                     (*probe_.gpu_pixel)[0], (*probe_.gpu_pixel)[1], (*probe_.gpu_pixel)[2]);
    } else if (probe_request_.report && probe_.background) {
        std::fprintf(stderr, "probe: view %d: background\n", probe_.cell);
    }
    probe_request_.report = false;
}

// ---------------------------------------------------------------------------
// Draw: the views, their overlays, the UI
// ---------------------------------------------------------------------------

void WindowApp::draw(const FrameLayout& f) {
    // The whole frame, or only the views while the panel repeats the last
    // frame's and the window still shows it (a region present,
    // platform/sdl_window.hpp). A screenshot reads the whole back buffer,
    // so its frame is drawn whole.
    const bool ui_same = ui_layer_.prepare(ImGui::GetDrawData(), f.drawable.width, f.drawable.height);
    const bool last_frame_now = quit_ || (cfg_.window.frames > 0 && frame_ + 1 >= cfg_.window.frames);
    const bool takes_screenshot = screenshot_now_ || (last_frame_now && !cfg_.window.screenshot_path.empty());
    views_only_ = f.panel_px > 0 && ui_same && panel_on_screen_ && window_.can_present_region() && !takes_screenshot;

    clear_frame(f.drawable.width, f.drawable.height, glm::vec3(kGapGrey));
    if (f.panel_px > 0 && !views_only_)  // the panel's background (scene_panel.hpp)
        clear_rect({0, 0, f.panel_px, f.drawable.height}, panel_background(glm::vec3(kGapGrey)));
    for (int i = 0; i < int(cells_.size()); ++i) {
        const ViewCell& c = cells_[std::size_t(i)];
        renderer_.draw(drawn_, c.view, c.viewport);
        if (probe_.read_pending && probe_.cell == i) {  // the GPU's pixel, before any overlay covers it
            probe_.gpu_pixel = read_back_buffer_pixel(c.viewport, probe_.result->x, probe_.result->y);
            probe_.read_pending = false;
        }
        overlays_.draw(build_overlay(drawn_, assets_.geometry(), c.view, overlay_settings_, probe_.result), drawn_.camera,
                       c.viewport);
    }
    report_probe();
    use_whole_frame(f.drawable.width, f.drawable.height);
    if (views_only_)
        ui_layer_.draw_outside({0, 0, f.panel_px, f.drawable.height});  // what of the UI lies over the views
    else
        ui_layer_.draw();
}

// ---------------------------------------------------------------------------
// Present: screenshots (F12 now, --screenshot on the last frame), the frame
// ---------------------------------------------------------------------------

void WindowApp::present(const FrameLayout& f) {
    ++frame_;
    if (cfg_.window.frames > 0 && frame_ >= cfg_.window.frames) quit_ = true;
    if (screenshot_now_) {
        screenshot_now_ = false;
        std::string path = screenshot_name();
        try {
            write_png(read_back_buffer(f.drawable.width, f.drawable.height), path);
            st_.last_screenshot = path;
            message_info("screenshot " + path);
            page_offer_download(path);  // in a browser: saved to the user's downloads
        } catch (const ImageError& ex) {
            message_error(ex.what());
        }
    }
    if (page_capture_requested()) {  // a browser test's (platform/frame_loop.hpp)
        try {
            write_png(read_back_buffer(f.drawable.width, f.drawable.height), kPageCapturePath);
            page_capture_written();
        } catch (const ImageError& ex) {
            message_error(ex.what());
        }
    }
    if (quit_ && !cfg_.window.screenshot_path.empty()) {
        try {
            write_png(read_back_buffer(f.drawable.width, f.drawable.height), cfg_.window.screenshot_path);
        } catch (const ImageError& ex) {
            std::fprintf(stderr, "%s\n", ex.what());
            exit_code_ = 2;
        }
    }
    if (views_only_)
        window_.present_region(f.panel_px, 0, f.drawable.width - f.panel_px, f.drawable.height);
    else
        window_.swap();
    page_status_frame(st_.gl_renderer);  // the page's <pre id="status"> (platform/frame_loop.hpp)
    panel_on_screen_ = f.panel_px > 0;
    if (loads_.busy()) {  // a load runs: leave it the CPU
        const double spare = kLoadingFrameSeconds - (seconds_since(start_) - now_);
        if (spare > 0.0) SDL_Delay(Uint32(spare * 1000.0));
    }
}

// ---------------------------------------------------------------------------
// Files: scenes and models (through the load queue), shaders, saving
// ---------------------------------------------------------------------------

void WindowApp::load(const std::string& path) {
    try {
        SceneLoadResult r = load_scene_file(path);
        r.scene.light_animations.resize(r.scene.lights.size());
        // A scene load replaces whatever was waiting: those belong to the scene it replaces.
        for (const std::string& line : loads_.load_scene(std::move(r), path)) message_info(line);
        pump_loads(false);
        if (!loads_.empty()) message_info("loading " + path);
    } catch (const std::exception& e) {  // SceneError: the current scene stays
        message_error(e.what());
    }
}

void WindowApp::queue_load(LoadRequest request) {
    loads_.push(std::move(request));
    pump_loads(false);  // starts it unless another one runs
}

// The front request: taken when its job is done (once a frame), then the
// next ones started, or applied at once while they need no model loaded.
void WindowApp::pump_loads(bool take_finished) {
    if (take_finished)
        if (std::optional<ReadyLoad> ready = loads_.take_finished()) apply_load(std::move(*ready));
    while (std::optional<ReadyLoad> ready = loads_.start_next(scene_, assets_.keys())) apply_load(std::move(*ready));
}

void WindowApp::apply_load(ReadyLoad ready) {
    if (!ready.error.empty()) {  // GeometryError, LoadCancelled: the request is dropped
        message_error(ready.error);
        return;
    }
    for (auto& [key, g] : ready.geometry) {
        assets_.provide(key, std::move(g));
    }
    if (ready.request.scene_load) apply_scene(std::move(ready.request.loaded), ready.request.path);
    else apply_objects(ready.request);
}

void WindowApp::apply_scene(SceneLoadResult r, const std::string& path) {
    try {
        std::vector<std::string> warnings = sync_assets(r.scene);  // throws before changing the scene
        if (demo_return_ && path != demo_path_) demo_return_.reset();  // another scene: the demonstration is over
        scene_ = std::move(r.scene);
        probe_ = ProbeState{};
        st_.scene_path = path;
        st_.selected_object = st_.selected_light = -1;
        st_.hidden_textures.clear();
        camera_.restart(scene_.camera);
        window_.set_title("LightLab: " + fs::path(path).filename().string());
        for (const std::string& w : r.warnings) message_error(w);
        for (const std::string& w : warnings) message_error(w);
        message_info("loaded " + path);
    } catch (const std::exception& e) {  // SceneError, GeometryError: the current scene stays
        message_error(e.what());
    }
}

void WindowApp::apply_objects(LoadRequest& done) {
    Scene before = scene_;
    merge_objects(scene_, done);
    try {
        for (const std::string& w : sync_assets(scene_)) message_error(w);
        if (!done.added.empty()) st_.selected_object = int(scene_.objects.size()) - 1;
        for (const Object& o : done.added) message_info("loaded " + scene_.resolve(o.params.mesh));
        for (const auto& [i, o] : done.replaced) message_info("loaded " + scene_.resolve(o.params.mesh));
    } catch (const std::exception& ex) {  // GeometryError: keep the scene as it was
        message_error(ex.what());
        scene_ = std::move(before);
    }
}

// The scene's files read and decoded into the cache (scene/asset_cache.hpp),
// then uploaded; the warnings of both. Throws GeometryError (a model that
// does not load) before the cache changes.
std::vector<std::string> WindowApp::sync_assets(const Scene& scene) {
    std::vector<std::string> warnings = assets_.update(scene);
    for (std::string& w : renderer_.sync(scene, assets_)) warnings.push_back(std::move(w));
    return warnings;
}

void WindowApp::reload_shaders() {
    std::string log, overlay_log;
    const bool scene_ok = renderer_.reload_shaders(&log);
    const bool overlay_ok = overlays_.reload_shaders(&overlay_log);
    if (!overlay_ok) log += (log.empty() ? "" : "\n") + overlay_log;
    if (scene_ok && overlay_ok) {
        st_.shader_error.clear();
        message_info("lightlab: shaders reloaded");
    } else {
        st_.shader_error = log;
        std::fprintf(stderr, "lightlab: shader error, keeping the last good shaders:\n%s\n", log.c_str());
    }
    watcher_.changed(watched_shaders());
}

// shader_files() names them relative to the shader folder.
std::vector<std::string> WindowApp::watched_shaders() const {
    std::vector<std::string> paths = shader_paths(renderer_.shader_dir(), renderer_.shader_files());
    for (std::string& p : shader_paths(renderer_.shader_dir(), overlays_.shader_files())) paths.push_back(std::move(p));
    return paths;
}

void WindowApp::save() {
    try {
        save_scene_file(scene_, st_.scene_path);
        message_info("saved " + st_.scene_path);
        page_offer_download(st_.scene_path);  // in a browser: saved to the user's downloads
    } catch (const SceneError& e) {
        message_error(e.what());
    }
}

// F: from the meshes already built, when they are in step with the scene
// (an object added or removed this frame is not yet): no model loaded again.
void WindowApp::frame_selection() {
    try {
        static const std::vector<ObjectGeometry> none;
        const std::vector<ObjectGeometry>& built =
            assets_.geometry().size() == scene_.objects.size() ? assets_.geometry() : none;
        camera_.frame(selection_bounds(scene_, built, st_.selected_object),
                      float(area_.width) / float(std::max(1, area_.height)));
    } catch (const std::exception& e) {
        message_error(e.what());
    }
}

void WindowApp::message_error(const std::string& text) {
    std::fprintf(stderr, "%s\n", text.c_str());
    st_.error(text, seconds_since(start_));
    page_status_error(text);
}

void WindowApp::message_info(const std::string& text) {
    std::fprintf(stderr, "%s\n", text.c_str());
    st_.info(text, seconds_since(start_));
}

}  // namespace

// ---------------------------------------------------------------------------
// The frame loop
// ---------------------------------------------------------------------------

int run_window(const RunConfig& cfg) {
    // --- Init: the scene first (a bad file ends here, before a window
    // opens), then the window, the renderers and ImGui ---
    // Shared with the frame loop, which outlives this call in a browser
    // (platform/frame_loop.hpp).
    auto app = std::make_shared<WindowApp>(cfg, load_first_scene(cfg));
    return run_frame_loop(
        [app] {
            if (app->quit()) return false;
            // --- Events: ImGui, the camera's mouse, the key table ---
            if (!app->handle_events()) return true;  // minimized: nothing to draw
            // --- Update: time, camera, animation, shader files, the sizes ---
            const FrameLayout frame = app->update();
            // --- UI: finished loads and panel edits applied, the probe taken ---
            app->build_ui(frame);
            // --- Draw: the views, their overlays, the UI ---
            app->draw(frame);
            // --- Present: screenshots, then the frame on screen ---
            app->present(frame);
            return true;
        },
        [app] { return app->finish(); });
}

}  // namespace lightlab
