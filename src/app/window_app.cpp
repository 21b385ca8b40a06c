// The interactive window's frame loop (see window_app.hpp): run_window()
// reads as Init, then per frame Events / Update / UI / Draw / Present; the
// steps are WindowApp's methods below (app/window_app_state.hpp), the
// concepts they use live in their own files (app/window_loads: loads and
// files; app/window_pitfalls: the pitfall split; app/window_probe: the
// probe; app/window_session: the window, ImGui, screenshots, timing;
// app/load_queue, app/view_layout, app/key_bindings, platform/frame_events,
// app/shader_watcher, app/screenshot_name, ui/probe_window,
// ui/shadow_map_window, ui/load_progress_bar, gpu/frame_target).
#include "app/window_app.hpp"

#include "app/window_app_state.hpp"
#include "app/screenshot_name.hpp"
#include "gpu/frame_target.hpp"
#include "platform/frame_loop.hpp"
#include "platform/page_services.hpp"
#include "scene/animation.hpp"
#include "scene/geometry_job.hpp"
#include "ui/load_progress_bar.hpp"
#include "ui/probe_window.hpp"
#include "ui/shadow_map_window.hpp"
#include "ui/strings.hpp"

#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

constexpr double kShaderPollSeconds = 0.5;   // how often shader files' mtimes are checked
constexpr float kGridGapPoints = 4.0f;
constexpr float kGapGrey = 32.0f / 255.0f;   // the grid PNG's margin colour
// While a model loads in the background, frames come at most this often, so
// the loader gets the CPU the drawing (llvmpipe's threads) would take.
constexpr double kLoadingFrameSeconds = 0.1;

}  // namespace

// ---------------------------------------------------------------------------
// Init
// ---------------------------------------------------------------------------

WindowApp::WindowApp(const RunConfig& cfg, FirstScene first)
    : cfg_(cfg),
      scene_(std::move(first.scene)),
      session_("LightLab: " + fs::path(first.path).filename().string(), cfg.window.width, cfg.window.height,
               cfg.window.timing, cfg.window.frames),
      camera_(scene_.camera),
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
    for (const std::string& e : cfg.window.start_errors) {
        message_error(e);
        page_notice(e);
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
    st_.gl_renderer = session_.gl_renderer();
    pixel_scale_ = float(window_.drawable_size().width) / float(std::max(1, window_.window_size().width));
    set_language(cfg.window.language);

    std::string font_error;
    session_.open_imgui(&font_error);  // ImGui with DejaVu Sans (ő and ű) at the display's pixel density
    if (!font_error.empty()) st_.error(font_error, 0.0);

    watcher_.changed(watched_shaders());  // first look: remember the times
}

int WindowApp::finish() {
    if (session_.timing().enabled()) session_.timing().print(panel_visible_, window_.drawable_size(), ui_layer_.stats());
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
        session_.imgui().process_event(e);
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
            probe_.request(float(e.button.x), float(e.button.y));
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
            probe_.request(float(mx), float(my));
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
    session_.timing().add(frame_, real_ms);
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

namespace {

// The views of the scene as it is now (the panel's layout and pitfalls).
std::vector<ViewCell> views_of(const Scene& scene, const PanelState& st, DebugView debug_view, const Viewport& area,
                               int gap) {
    ViewSettings base = ViewSettings::from_scene(scene);
    base.pitfalls = st.pitfalls;
    base.debug_view = debug_view;  // the false-colour views apply to every cell
    return layout_views(st.layout, area, base, gap);
}

}  // namespace

void WindowApp::build_ui(const FrameLayout& f) {
    cells_ = views_of(scene_, st_, debug_view_, area_, f.gap);  // the labels: as the frame began
    session_.imgui().new_frame();
    pump_loads(true);  // a finished background load is applied before this frame's edits
    Scene before = scene_;  // restored if an edit cannot be built (a model that does not load)
    if (panel_visible_) carry_out(draw_windows(f));
    queue_model_edits(before);
    draw_labels(f);
    sync_scene(std::move(before));
    cells_ = views_of(scene_, st_, debug_view_, area_, f.gap);  // after the panel's edits
    drawn_ = posed(scene_, animation_seconds_);  // spins and lights that follow objects
    check_pitfalls(f);
    if (probe_.take(drawn_, assets_, cells_, f.pixel_scale, f.drawable.height)) probe_opens_window_ = true;
    ImGui::Render();
}

// The panel, the probe window and the shadow map window; the panel's requests.
PanelRequests WindowApp::draw_windows(const FrameLayout& f) {
    st_.fly_mode = camera_.mode() == CameraMode::Fly;
    st_.triangles = renderer_.triangle_count();
    PanelRequests rq = draw_scene_panel(scene_, st_, float(f.panel_px) / f.pixel_scale, float(f.win.height));
    draw_probe_window({overlay_settings_, debug_view_, probe_.result(), probe_.gpu_pixel(), probe_.background()},
                      probe_opens_window_, float(f.win.width), float(f.win.height));
    probe_opens_window_ = false;
    if (st_.show_shadow_map) {
        refresh_shadow_view();
        draw_shadow_map_window(st_.show_shadow_map, has_shadow_view_ ? shadow_view_.id() : 0u);
    }
    return rq;
}

// The shadow map window's image, read back at most twice a second: the
// 2048x2048 map drawn into a 512x512 image, then that image read (gpu/shadow_pass.hpp).
void WindowApp::refresh_shadow_view() {
    const WindowClock::time_point now = WindowClock::now();
    if (now - shadow_view_time_ <= std::chrono::milliseconds(500)) return;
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
        probe_.read_gpu_pixel(i, c.viewport);  // the GPU's pixel, before any overlay covers it
        overlays_.draw(build_overlay(drawn_, assets_.geometry(), c.view, overlay_settings_, probe_.result()), drawn_.camera,
                       c.viewport);
    }
    probe_.report();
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
    std::string error;
    if (screenshot_now_) {
        screenshot_now_ = false;
        const std::string path = screenshot_name();
        if (session_.write_screenshot(path, f.drawable, &error)) {
            st_.last_screenshot = path;
            message_info("screenshot " + path);
            page_offer_download(path);  // in a browser: saved to the user's downloads
        } else {
            message_error(error);
        }
    }
    if (page_capture_requested()) {  // a browser test's (platform/page_services.hpp)
        if (session_.write_screenshot(kPageCapturePath, f.drawable, &error)) page_capture_written();
        else message_error(error);
    }
    if (quit_ && !cfg_.window.screenshot_path.empty() &&
        !session_.write_screenshot(cfg_.window.screenshot_path, f.drawable, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        exit_code_ = 2;
    }
    if (views_only_)
        session_.present_region(f.panel_px, 0, f.drawable.width - f.panel_px, f.drawable.height);
    else
        session_.present();  // then the page's status (platform/page_services.hpp)
    panel_on_screen_ = f.panel_px > 0;
    if (loads_.busy()) {  // a load runs: leave it the CPU
        const double spare = kLoadingFrameSeconds - (seconds_since(start_) - now_);
        if (spare > 0.0) SDL_Delay(Uint32(spare * 1000.0));
    }
}

// ---------------------------------------------------------------------------
// The frame loop
// ---------------------------------------------------------------------------

int run_window(const RunConfig& cfg) {
    // --- Init: the scene first (a bad file ends here, before a window
    // opens), then the window, the renderers and ImGui ---
    // Shared with the frame loop, which outlives this call in a browser
    // (platform/frame_loop.hpp).
    RunConfig run = cfg;
    FirstScene first;
    try {
        first = load_first_scene(run);
    } catch (const std::exception& e) {  // SceneError, GeometryError, ImageError: the scene or one of its files
        if (!run.window.default_scene_if_unreadable || run.scene_path.empty()) throw;
        run.window.start_errors.push_back(page_public_text(e.what()));
        run.scene_path.clear();
        first = load_first_scene(run);
    }
    auto app = std::make_shared<WindowApp>(run, std::move(first));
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
