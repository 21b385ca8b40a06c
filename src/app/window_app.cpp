// The interactive window's frame loop (see window_app.hpp).
#include "app/window_app.hpp"

#include "app/camera_input.hpp"
#include "app/data_dir.hpp"
#include "app/load_progress.hpp"
#include "app/render_job.hpp"
#include "app/ui_layer.hpp"
#include "gpu/overlay_renderer.hpp"
#include "gpu/pixel_readback.hpp"
#include "gpu/screen_capture.hpp"
#include "gpu/texture.hpp"
#include "platform/sdl_window.hpp"
#include "scene/animation.hpp"
#include "scene/geometry.hpp"
#include "scene/geometry_job.hpp"
#include "scene/model_loader.hpp"
#include "scene/orbit_camera.hpp"
#include "scene/percentile.hpp"
#include "scene/scene_file.hpp"
#include "ui/overlay.hpp"
#include "ui/overlay_panel.hpp"
#include "ui/probe.hpp"
#include "ui/probe_panel.hpp"
#include "ui/strings.hpp"
#include "ui/ui_font.hpp"

#include <SDL.h>
#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <system_error>
#include <vector>

namespace lightlab {

namespace {

// --timing: frames before this are not timed (first-use compiles, the
// delayed fixed-count program, ImGui's font atlas).
constexpr int kTimingWarmupFrames = 30;

void print_timing(std::vector<double> ms, bool panel, WindowSize drawable, const UiLayer::Stats& ui) {
    if (ms.empty()) {
        std::printf("{\"frames\":0}\n");
        return;
    }
    const double median = percentile(ms, 50), p95 = percentile(ms, 95);
    // ui_*: frames whose UI was drawn straight in, drawn into the cached
    // layer, copied from it, or kept on screen while only the views were
    // presented (app/ui_layer.hpp); warm-up frames included.
    std::printf("{\"frames\":%zu,\"median_ms\":%.3f,\"p95_ms\":%.3f,\"fps\":%.2f,\"panel\":%s,\"size\":\"%dx%d\","
                "\"ui_direct\":%ld,\"ui_redrawn\":%ld,\"ui_reused\":%ld,\"ui_kept\":%ld}\n",
                ms.size(), median, p95, 1000.0 / median, panel ? "true" : "false", drawable.width, drawable.height,
                ui.direct, ui.redrawn, ui.reused, ui.kept);
    std::fflush(stdout);
}

namespace fs = std::filesystem;

constexpr float kPanelWidth = 400.0f;        // points
constexpr double kShaderPollSeconds = 0.5;   // how often shader files' mtimes are checked
constexpr float kGridGapPoints = 4.0f;
constexpr float kGapGrey = 32.0f / 255.0f;   // the grid PNG's margin colour
// While a model loads in the background, frames come at most this often, so
// the loader gets the CPU the drawing (llvmpipe's threads) would take.
constexpr double kLoadingFrameSeconds = 0.1;

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ---------------------------------------------------------------------------
// Views: the scene area split into cells, each one Renderer::draw
// ---------------------------------------------------------------------------

struct ViewCell {
    Viewport viewport;
    ViewSettings view;
    std::string label;  // empty: none
};

std::string pitfall_list(const Pitfalls& p) {
    std::string s;
    auto add = [&](bool on, const char* name) {
        if (on) s += (s.empty() ? "" : ", ") + std::string(name);
    };
    add(p.normal_with_world, "normals by world");
    add(p.normal_w1, "normal w = 1");
    add(p.no_renormalize, "not re-normalized");
    add(p.specular_without_gate, "specular without gate");
    return s.empty() ? "none switched on" : s;
}

// `area` in GL pixels (y from the bottom); `gap` pixels between cells.
std::vector<ViewCell> layout_cells(ViewLayout layout, const Viewport& area, const Scene& scene,
                                   const Pitfalls& pitfalls, DebugView debug_view, int gap) {
    ViewSettings base = ViewSettings::from_scene(scene);
    base.debug_view = debug_view;  // the false-colour views apply to every cell
    std::vector<ViewCell> cells;
    // Cell (column c of `cols`, row r of `rows` counted from the top).
    auto cell = [&](int c, int r, int cols, int rows) {
        int w = std::max(1, (area.width - (cols - 1) * gap) / cols);
        int h = std::max(1, (area.height - (rows - 1) * gap) / rows);
        return Viewport{area.x + c * (w + gap), area.y + area.height - (r + 1) * h - r * gap, w, h};
    };
    switch (layout) {
        case ViewLayout::Single: {
            ViewSettings v = base;
            v.pitfalls = pitfalls;
            cells.push_back({area, v, ""});
            break;
        }
        case ViewLayout::Grid:
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) {
                    ViewSettings v = base;
                    v.shading = kGridRows[r];
                    v.terms = kGridColumns[c];
                    v.pitfalls = pitfalls;
                    cells.push_back({cell(c, r, 3, 3), v,
                                     std::string(grid_row_label(kGridRows[r])) + " / " + to_string(kGridColumns[c])});
                }
            break;
        case ViewLayout::Row:
            for (int c = 0; c < 3; ++c) {
                ViewSettings v = base;
                v.shading = kGridRows[c];
                v.pitfalls = pitfalls;
                cells.push_back({cell(c, 0, 3, 1), v,
                                 std::string(grid_row_label(kGridRows[c])) + " (" + to_string(base.terms) + ")"});
            }
            break;
        case ViewLayout::PitfallSplit: {
            ViewSettings right = base, wrong = base;
            wrong.pitfalls = pitfalls;
            cells.push_back({cell(0, 0, 2, 1), right, tr(StringId::ViewCorrect)});
            cells.push_back({cell(1, 0, 2, 1), wrong, std::string(tr(StringId::ViewWithPitfalls)) + " " + pitfall_list(pitfalls)});
            break;
        }
    }
    return cells;
}

// ---------------------------------------------------------------------------
// Shader files watched by modification time
// ---------------------------------------------------------------------------

class ShaderWatcher {
public:
    // True when any file's mtime differs from the last look (a file that
    // vanished counts as changed; editors replace files by rename).
    bool changed(const std::vector<std::string>& files) {
        bool any = false;
        for (const std::string& f : files) {
            std::error_code ec;
            auto t = fs::last_write_time(f, ec);
            auto stamp = ec ? fs::file_time_type::min() : t;
            auto it = seen_.find(f);
            if (it == seen_.end()) seen_[f] = stamp;
            else if (it->second != stamp) {
                it->second = stamp;
                any = true;
            }
        }
        return any;
    }

private:
    std::map<std::string, fs::file_time_type> seen_;
};

std::string screenshot_name() {
    std::time_t t = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    std::string base = std::string("lightlab-") + stamp;
    std::string name = base + ".png";
    for (int i = 2; fs::exists(name); ++i) name = base + "-" + std::to_string(i) + ".png";
    return fs::absolute(name).string();
}

ViewLayout parse_layout(const std::string& s) {
    return from_name<ViewLayout>(s).value_or(ViewLayout::Single);
}

// The whole scene's bounds (F with nothing selected): the sphere around the
// objects' spheres, centred on the box that holds them.
// `geometry`: the objects' meshes as built (the window's GeometryCache), or
// empty to build them here.
BoundingSphere scene_bounds(const Scene& scene, const std::vector<ObjectGeometry>& geometry) {
    std::vector<BoundingSphere> spheres;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        spheres.push_back(i < geometry.size() ? object_bounds(scene.objects[i], geometry[i])
                                              : object_bounds(scene, scene.objects[i]));
    if (spheres.empty()) return {};
    glm::vec3 lo = spheres[0].centre - spheres[0].radius, hi = spheres[0].centre + spheres[0].radius;
    for (const BoundingSphere& b : spheres) {
        lo = glm::min(lo, b.centre - b.radius);
        hi = glm::max(hi, b.centre + b.radius);
    }
    BoundingSphere all{(lo + hi) * 0.5f, 0.0f};
    for (const BoundingSphere& b : spheres) all.radius = std::max(all.radius, glm::length(b.centre - all.centre) + b.radius);
    return all;
}

void apply_overrides(Scene& s, const RunConfig& cfg) {
    if (cfg.shading) s.shading = *cfg.shading;
    if (cfg.terms) s.terms = *cfg.terms;
    if (cfg.specular_model) s.specular_model = *cfg.specular_model;
}

// The CPU meshes of the scene's objects, which the probe and the overlays
// need: rebuilt only where an object's geometry key changed (as the
// Renderer's GPU copies), materials refreshed every time (they are edited live).
class GeometryCache {
public:
    // Throws GeometryError (a model that does not load) and leaves the cache as it was.
    const std::vector<ObjectGeometry>& update(const Scene& scene) {
        std::vector<std::string> keys(scene.objects.size());
        std::vector<ObjectGeometry> fresh(scene.objects.size());
        std::vector<bool> rebuilt(scene.objects.size(), false);
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            keys[i] = geometry_key(scene, scene.objects[i]);
            if (i >= keys_.size() || keys_[i] != keys[i]) {
                auto given = provided_.find(keys[i]);
                fresh[i] = given != provided_.end() ? given->second : build_geometry(scene, scene.objects[i]);
                rebuilt[i] = true;
            }
        }
        provided_.clear();
        geometry_.resize(scene.objects.size());
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const Object& o = scene.objects[i];
            if (rebuilt[i]) geometry_[i] = std::move(fresh[i]);
            else if (o.shape != ShapeKind::Mesh || o.has_material)
                for (Part& part : geometry_[i].parts) {  // as build_geometry does for a scene material
                    part.material = o.material.lighting;
                    part.texture = scene.resolve(o.material.texture);
                }
        }
        keys_ = std::move(keys);
        return geometry_;
    }
    const std::vector<ObjectGeometry>& geometry() const { return geometry_; }
    // The geometry keys of the objects last updated: what needs no loading.
    const std::vector<std::string>& keys() const { return keys_; }
    // Built elsewhere (a background load): the next update() takes it for `key`.
    void provide(const std::string& key, ObjectGeometry g) { provided_[key] = std::move(g); }

private:
    std::map<std::string, ObjectGeometry> provided_;
    std::vector<std::string> keys_;
    std::vector<ObjectGeometry> geometry_;
};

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
};

// A request that needs model files loaded first (scene/geometry_job.hpp).
// The window keeps drawing the current scene while the front of the queue
// loads; a scene load replaces everything queued before it (they would be
// lost with the scene anyway), models added are loaded one after another.
struct PendingLoad {
    bool scene_load = false;
    SceneLoadResult loaded;  // scene_load: the new scene and its file's warnings
    std::string path;        // scene_load: its file
    std::vector<Object> added;  // otherwise: objects to append once their models are in
    std::vector<std::pair<std::size_t, Object>> replaced;  // and edited objects (by index) to put in place
    std::unique_ptr<GeometryJob> job;  // running while this is the queue's front
};

// The progress bar over the scene area while a model loads: the file's
// name and how far the whole load is.
void draw_load_progress(const GeometryJob::Progress& p, std::size_t queued, float left, float top, float width) {
    ImGui::SetNextWindowPos(ImVec2(left + 8, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(120.0f, std::min(width - 16, 420.0f)), 0), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("##loading", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoInputs);
    const std::string name = p.path.empty() ? std::string("...") : fs::path(p.path).filename().string();
    ImGui::Text("%s %s", tr(StringId::LoadingModel), name.c_str());
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "%d%%", int(p.fraction * 100.0f));
    ImGui::ProgressBar(p.fraction, ImVec2(-1.0f, 0.0f), overlay);
    if (p.total > 1) ImGui::Text(tr(StringId::LoadingFiles), p.done, p.total);
    if (queued > 0) ImGui::Text(tr(StringId::LoadingQueued), int(queued));
    ImGui::End();
}

}  // namespace

int run_window(const RunConfig& cfg) {
    // --- The scene first: a bad file ends here, before a window opens ---
    const std::string first_path = cfg.scene_path.empty() ? default_scene_path() : cfg.scene_path;
    SceneLoadResult loaded = load_scene_file(first_path);
    Scene scene = std::move(loaded.scene);
    apply_overrides(scene, cfg);
    scene.light_animations.resize(scene.lights.size());

    const auto start = std::chrono::steady_clock::now();
    PanelState st;
    st.scene_path = first_path;
    st.load_path = first_path;
    st.layout = parse_layout(cfg.window.view);
    st.vsync = cfg.window.vsync;
    st.pitfalls = cfg.window.pitfalls;
    for (const std::string& w : loaded.warnings) {
        std::fprintf(stderr, "warning: %s\n", w.c_str());
        st.error(w, 0.0);
    }
    // The first scene's model files, before the window opens (so no window
    // stands frozen meanwhile; progress on stderr as in the command line).
    // A model that does not load is a bad scene: GeometryError, exit 2.
    std::map<std::string, ObjectGeometry> first_models;
    {
        StderrLoadProgress progress;
        for (const Object& o : objects_to_load(scene, {}))
            first_models.emplace(geometry_key(scene, o), build_geometry(scene, o, std::ref(progress)));
    }

    SdlWindow window("LightLab: " + fs::path(first_path).filename().string(), cfg.window.width, cfg.window.height);
    if (!window.set_vsync(st.vsync) && st.vsync) st.vsync = window.vsync();
    install_gl_debug_output(false);
    Renderer renderer(shader_dir());
    // Adding, removing or retyping a light never waits for a compile: the
    // faster fixed-count program is built once the lights are left alone.
    renderer.set_specialisation_delay(std::chrono::milliseconds(500));
    OverlayRenderer overlays(shader_dir());
    // The scene's files read and decoded (scene/asset_cache.hpp), then
    // uploaded; throws GeometryError before changing anything.
    AssetCache assets;
    auto sync_scene = [&](const Scene& s) {
        std::vector<std::string> warnings = assets.update(s);
        for (std::string& w : renderer.sync(s, assets)) warnings.push_back(std::move(w));
        return warnings;
    };
    GeometryCache geometry;
    OverlaySettings overlay_settings;
    DebugView debug_view = DebugView::Shaded;
    ProbeRequest probe_request;
    ProbeState probe;
    TextureCache probe_textures;  // decoded once across probes (keyed by path)
    for (auto& [key, g] : first_models) {
        assets.provide(key, g);
        geometry.provide(key, std::move(g));
    }
    first_models.clear();
    for (const std::string& w : sync_scene(scene)) {  // a GeometryError here is a bad scene: exit 2
        std::fprintf(stderr, "warning: %s\n", w.c_str());
        st.error(w, 0.0);
    }
    geometry.update(scene);
    st.gl_renderer = window.renderer();

    float pixel_scale = float(window.drawable_size().width) / float(std::max(1, window.window_size().width));
    set_language(cfg.window.hungarian ? Language::Hungarian : Language::English);

    // --- ImGui, with DejaVu Sans (ő and ű) at the display's pixel density ---
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsDark();
    {
        const float font_scale = std::max(1.0f, pixel_scale);
        std::string font_error;
        if (load_ui_font(15.0f * font_scale, &font_error)) io.FontGlobalScale = 1.0f / font_scale;  // sharp on high DPI
        else st.error(font_error, 0.0);
    }
    ImGui_ImplSDL2_InitForOpenGL(window.handle(), window.gl_context());
    ImGui_ImplOpenGL3_Init("#version 330 core");
    UiLayer ui_layer(shader_dir());  // the panel, redrawn only when it changes

    CameraController camera(scene.camera);
    ShaderWatcher watcher;
    auto shader_paths = [&renderer, &overlays] {  // shader_files() names them relative to the shader folder
        std::vector<std::string> paths;
        for (const std::string& f : renderer.shader_files()) paths.push_back((fs::path(renderer.shader_dir()) / f).string());
        for (const std::string& f : overlays.shader_files()) paths.push_back((fs::path(renderer.shader_dir()) / f).string());
        return paths;
    };
    watcher.changed(shader_paths());  // first look: remember the times
    double last_poll = 0.0, last_frame = 0.0, shown_ms_at = 0.0;
    bool panel_visible = cfg.window.panel, quit = false, screenshot_now = false;
    bool panel_on_screen = false;  // the window shows the panel of the last frame presented
    int frame = 0;
    std::vector<double> frame_times;  // --timing: ms between frames after the warm-up
    if (cfg.window.timing) frame_times.reserve(std::size_t(cfg.window.frames > 0 ? cfg.window.frames : 100000));
    Viewport area{0, 0, 1, 1};
    std::vector<SDL_Event> deferred_key_ups;  // see "Events" below
    bool click_down = false;                   // a left press that may become a probe click
    int click_x = 0, click_y = 0;
    bool probe_opens_window = false;           // a probe unfolds the probe window
    Texture shadow_view;                       // the shadow map window's image, refreshed twice a second
    bool has_shadow_view = false;
    auto shadow_view_time = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    double animation_seconds = 0.0;            // the scene's clock for spins (scene/animation.hpp)
    float panel_points = kPanelWidth;  // the panel strip's width last frame, in window coordinates
    int exit_code = 0;

    auto message_error = [&](const std::string& text) {
        std::fprintf(stderr, "%s\n", text.c_str());
        st.error(text, seconds_since(start));
    };
    auto message_info = [&](const std::string& text) {
        std::fprintf(stderr, "%s\n", text.c_str());
        st.info(text, seconds_since(start));
    };
    auto reload_shaders = [&] {
        std::string log, overlay_log;
        const bool scene_ok = renderer.reload_shaders(&log);
        const bool overlay_ok = overlays.reload_shaders(&overlay_log);
        if (!overlay_ok) log += (log.empty() ? "" : "\n") + overlay_log;
        if (scene_ok && overlay_ok) {
            st.shader_error.clear();
            message_info("lightlab: shaders reloaded");
        } else {
            st.shader_error = log;
            std::fprintf(stderr, "lightlab: shader error, keeping the last good shaders:\n%s\n", log.c_str());
        }
        watcher.changed(shader_paths());
    };
    auto save = [&] {
        try {
            save_scene_file(scene, st.scene_path);
            message_info("saved " + st.scene_path);
        } catch (const SceneError& e) {
            message_error(e.what());
        }
    };
    // --- Loads: model files on a background thread, applied here when done ---
    std::deque<PendingLoad> loads;  // the front one's job runs; destroyed (cancelled, joined) before the window
    std::vector<std::unique_ptr<GeometryJob>> cancelled;  // told to stop; dropped once they have
    auto give_geometry = [&](std::map<std::string, ObjectGeometry>& built) {
        for (auto& [key, g] : built) {
            assets.provide(key, g);
            geometry.provide(key, std::move(g));
        }
    };
    auto apply_scene = [&](SceneLoadResult r, const std::string& path) {
        try {
            std::vector<std::string> warnings = sync_scene(r.scene);  // throws before changing anything
            geometry.update(r.scene);
            scene = std::move(r.scene);
            probe = ProbeState{};
            probe_textures.clear();
            st.scene_path = path;
            st.selected_object = st.selected_light = -1;
            st.hidden_textures.clear();
            camera.restart(scene.camera);
            window.set_title("LightLab: " + fs::path(path).filename().string());
            for (const std::string& w : r.warnings) message_error(w);
            for (const std::string& w : warnings) message_error(w);
            message_info("loaded " + path);
        } catch (const std::exception& e) {  // SceneError, GeometryError: the current scene stays
            message_error(e.what());
        }
    };
    // The front request, its models provided (or none needed): applied and dropped.
    auto apply_front = [&] {
        PendingLoad done = std::move(loads.front());
        loads.pop_front();
        if (done.scene_load) apply_scene(std::move(done.loaded), done.path);
        else {
            Scene before = scene;
            for (auto& [i, o] : done.replaced)
                if (i < scene.objects.size()) scene.objects[i] = std::move(o);  // gone meanwhile: dropped
            for (Object& o : done.added) {
                // Held relative to the scene's folder when it can be, as scene files write it.
                std::error_code ec;
                std::string relative = fs::proximate(o.params.mesh, scene.base_dir, ec).string();
                if (!scene.base_dir.empty() && !ec && scene.resolve(relative) == o.params.mesh)
                    o.params.mesh = relative;
                scene.objects.push_back(o);
            }
            try {
                for (const std::string& w : sync_scene(scene)) message_error(w);
                geometry.update(scene);
                if (!done.added.empty()) st.selected_object = int(scene.objects.size()) - 1;
                for (const Object& o : done.added) message_info("loaded " + scene.resolve(o.params.mesh));
                for (const auto& [i, o] : done.replaced) message_info("loaded " + scene.resolve(o.params.mesh));
            } catch (const std::exception& ex) {  // GeometryError: keep the scene as it was
                message_error(ex.what());
                scene = std::move(before);
            }
        }
    };
    // Start the front request's job, or apply it at once when its models are
    // already in (loaded by a request before it, or none needed).
    auto start_front = [&] {
        while (!loads.empty() && !loads.front().job) {
            PendingLoad& front = loads.front();
            std::vector<Object> needed;
            if (front.scene_load) needed = objects_to_load(front.loaded.scene, geometry.keys());
            else {
                Scene with = scene;
                with.objects = front.added;
                for (const auto& [i, o] : front.replaced) with.objects.push_back(o);
                needed = objects_to_load(with, geometry.keys());
            }
            if (!needed.empty()) {
                front.job = std::make_unique<GeometryJob>(front.scene_load ? front.loaded.scene : scene, needed);
                return;
            }
            apply_front();
        }
    };
    // Each frame: when the front job is done, hand its geometry over and apply its request.
    auto poll_loads = [&] {
        cancelled.erase(std::remove_if(cancelled.begin(), cancelled.end(), [](const auto& j) { return j->done(); }),
                        cancelled.end());
        if (loads.empty() || !loads.front().job || !loads.front().job->done()) return;
        PendingLoad& front = loads.front();
        try {
            std::map<std::string, ObjectGeometry> built = front.job->take();
            give_geometry(built);
            apply_front();
            start_front();  // the next one in the queue
        } catch (const std::exception& e) {  // GeometryError (LoadCancelled): this request is dropped
            message_error(e.what());
            loads.pop_front();
            start_front();
        }
    };
    auto load = [&](const std::string& path) {
        try {
            SceneLoadResult r = load_scene_file(path);
            r.scene.light_animations.resize(r.scene.lights.size());
            // A scene load replaces whatever was waiting: those belong to the scene it replaces.
            for (PendingLoad& p : loads)
                if (p.job) {
                    message_info((p.scene_load ? p.path : p.job->progress().path) + ": loading cancelled");
                    p.job->cancel();
                    cancelled.push_back(std::move(p.job));  // joined once it has stopped, not now
                }
            loads.clear();
            PendingLoad p;
            p.scene_load = true;
            p.loaded = std::move(r);
            p.path = path;
            loads.push_back(std::move(p));
            start_front();
            if (!loads.empty()) message_info("loading " + path);
        } catch (const std::exception& e) {  // SceneError: the current scene stays
            message_error(e.what());
        }
    };
    auto frame_selection = [&] {
        try {
            // From the meshes already built, when they are in step with the scene (an
            // object added or removed this frame is not yet): no model loaded again.
            static const std::vector<ObjectGeometry> none;
            const std::vector<ObjectGeometry>& built =
                geometry.geometry().size() == scene.objects.size() ? geometry.geometry() : none;
            const int sel = st.selected_object;
            BoundingSphere b = sel >= 0 && sel < int(scene.objects.size())
                                   ? (sel < int(built.size()) ? object_bounds(scene.objects[sel], built[sel])
                                                              : object_bounds(scene, scene.objects[sel]))
                                   : scene_bounds(scene, built);
            camera.frame(b, float(area.width) / float(std::max(1, area.height)));
        } catch (const std::exception& e) {
            message_error(e.what());
        }
    };

    while (!quit) {
        // --- Events ---
        // ImGui 1.86 reads key state once per frame: a key pressed and
        // released within one slow frame (llvmpipe, a script) would be lost,
        // so such a release waits for the next frame.
        std::vector<SDL_Event> batch = std::move(deferred_key_ups);
        deferred_key_ups.clear();
        std::vector<SDL_Scancode> pressed_now;
        SDL_Event e;
        for (std::size_t next = 0;; ++next) {
            if (next < batch.size()) e = batch[next];
            else if (!SDL_PollEvent(&e)) break;
            const bool replayed = next < batch.size();
            if (e.type == SDL_KEYDOWN) pressed_now.push_back(e.key.keysym.scancode);
            if (!replayed && e.type == SDL_KEYUP &&
                std::find(pressed_now.begin(), pressed_now.end(), e.key.keysym.scancode) != pressed_now.end()) {
                deferred_key_ups.push_back(e);
                continue;
            }
            ImGui_ImplSDL2_ProcessEvent(&e);
            if (e.type == SDL_QUIT) quit = true;
            if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) quit = true;
            if (e.type == SDL_WINDOWEVENT) panel_on_screen = false;  // exposed, resized, restored: send it whole
            // ImGui's flag is a frame old; the panel's strip is known now, so a
            // click or wheel over it never reaches the camera, however slow the frame.
            int mouse_x = 0;
            if (e.type == SDL_MOUSEBUTTONDOWN) mouse_x = e.button.x;
            else if (e.type == SDL_MOUSEWHEEL) SDL_GetMouseState(&mouse_x, nullptr);
            const bool over_panel = panel_visible && (e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEWHEEL) &&
                                    float(mouse_x) < panel_points;
            const bool ui_mouse = over_panel || (panel_visible && io.WantCaptureMouse);
            const bool ui_keys = panel_visible && io.WantCaptureKeyboard;
            // A left click that does not move (a drag orbits) probes the pixel under it.
            if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT && !ui_mouse) {
                click_down = true;
                click_x = e.button.x;
                click_y = e.button.y;
            }
            if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT && click_down) {
                click_down = false;
                if (std::abs(e.button.x - click_x) <= 2 && std::abs(e.button.y - click_y) <= 2)
                    probe_request = {true, false, float(e.button.x), float(e.button.y)};
            }
            if (camera.handle_event(e, ui_mouse, float(area.height) / std::max(pixel_scale, 1e-3f))) continue;
            if (e.type != SDL_KEYDOWN || ui_keys) continue;
            const bool ctrl = (e.key.keysym.mod & KMOD_CTRL) != 0;
            switch (e.key.keysym.sym) {
                case SDLK_ESCAPE: quit = true; break;
                case SDLK_1: scene.shading = ShadingMode::Flat; break;
                case SDLK_2: scene.shading = ShadingMode::Gouraud; break;
                case SDLK_3: scene.shading = ShadingMode::Phong; break;
                case SDLK_4: scene.terms = TermSet::A; break;
                case SDLK_5: scene.terms = TermSet::AD; break;
                case SDLK_6: scene.terms = TermSet::ADS; break;
                case SDLK_g: st.layout = st.layout == ViewLayout::Grid ? ViewLayout::Single : ViewLayout::Grid; break;
                case SDLK_c: camera.toggle_mode(); break;
                case SDLK_f: frame_selection(); break;
                case SDLK_HOME: camera.reset(); break;
                case SDLK_TAB: panel_visible = !panel_visible; break;
                case SDLK_F1: overlay_settings.wireframe = !overlay_settings.wireframe; break;
                case SDLK_p: {
                    int mx = 0, my = 0;
                    SDL_GetMouseState(&mx, &my);
                    probe_request = {true, false, float(mx), float(my)};
                    break;
                }
                case SDLK_F12: screenshot_now = true; break;
                case SDLK_s:
                    if (ctrl) save();
                    break;
                case SDLK_o:
                    if (ctrl) panel_visible = st.focus_load_field = true;
                    break;
                case SDLK_r:
                    if (ctrl) reload_shaders();
                    break;
                default: break;
            }
        }
        // A minimized window draws nothing: sleep until something happens.
        if (window.minimized() && !quit) {
            SDL_WaitEvent(nullptr);
            continue;
        }

        // --- Update: time, camera, animation, shader files ---
        const double now = seconds_since(start);
        const double real_ms = (now - last_frame) * 1000.0;
        if (frame > 0) st.frame_ms = st.frame_ms == 0.0 ? real_ms : st.frame_ms * 0.9 + real_ms * 0.1;  // smoothed
        // The panel's figure changes twice a second, not every frame: a
        // still panel is then drawn once and copied (app/ui_layer.hpp).
        if (now - shown_ms_at >= 0.5 || st.shown_frame_ms == 0.0) {
            st.shown_frame_ms = st.frame_ms;
            shown_ms_at = now;
        }
        if (cfg.window.timing && frame > kTimingWarmupFrames && frame_times.size() < frame_times.capacity())
            frame_times.push_back(real_ms);  // reserved: no allocation per frame
        float dt = float(std::min(now - last_frame, 0.25));  // a stall must not throw the camera away
        if (cfg.window.frame_time_ms > 0.0) dt = float(cfg.window.frame_time_ms / 1000.0);  // --frame-time: reproducible
        last_frame = now;
        camera.auto_orbit = st.auto_orbit;
        camera.auto_orbit_degrees_per_second = st.auto_orbit_degrees_per_second;
        camera.fly_speed = st.fly_speed;
        camera.update(dt, panel_visible && io.WantCaptureKeyboard);
        scene.camera = camera.camera();
        animate_lights(scene, dt);
        animation_seconds += dt;
        if (now - last_poll >= kShaderPollSeconds) {
            last_poll = now;
            if (watcher.changed(shader_paths())) reload_shaders();
        }

        // --- Layout: the scene area right of the panel ---
        const WindowSize drawable = window.drawable_size(), win = window.window_size();
        pixel_scale = float(drawable.width) / float(std::max(1, win.width));
        const int panel_px = panel_visible ? std::min(int(kPanelWidth * pixel_scale), drawable.width / 2) : 0;
        panel_points = float(panel_px) / pixel_scale;
        area = {panel_px, 0, std::max(1, drawable.width - panel_px), std::max(1, drawable.height)};
        const int gap = std::max(1, int(kGridGapPoints * pixel_scale));
        std::vector<ViewCell> cells = layout_cells(st.layout, area, scene, st.pitfalls, debug_view, gap);

        // --- UI: panel edits apply to the scene before it is drawn ---
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplSDL2_NewFrame();
        ImGui::NewFrame();
        poll_loads();  // a finished background load is applied before this frame's edits
        Scene before = scene;  // restored if an edit cannot be built (a model that does not load)
        if (panel_visible) {
            st.fly_mode = camera.mode() == CameraMode::Fly;
            st.triangles = renderer.triangle_count();
            PanelRequests rq = draw_scene_panel(scene, st, float(panel_px) / pixel_scale, float(win.height));
            // The probe and the overlays: a second window at the top right.
            const float probe_width = 380.0f;
            ImGui::SetNextWindowPos(ImVec2(float(win.width) - probe_width - 8.0f, 8.0f), ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowSize(ImVec2(probe_width, float(win.height) * 0.6f), ImGuiCond_FirstUseEver);
            // Folded until the first probe (its title bar is all that covers the scene), then opened.
            ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
            if (probe_opens_window) ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
            probe_opens_window = false;
            if (ImGui::Begin(tr(StringId::PanelProbe), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
                if (ImGui::CollapsingHeader(tr(StringId::PanelOverlays), ImGuiTreeNodeFlags_DefaultOpen))
                    draw_overlay_panel(overlay_settings, debug_view);
                if (ImGui::CollapsingHeader(tr(StringId::PanelProbe), ImGuiTreeNodeFlags_DefaultOpen))
                    draw_probe_panel(probe.result, probe.gpu_pixel, probe.background);
            }
            ImGui::End();
            if (st.show_shadow_map) {
                // Read back at most twice a second: the map is 2048x2048 floats.
                auto clock_now = std::chrono::steady_clock::now();
                if (clock_now - shadow_view_time > std::chrono::milliseconds(500)) {
                    shadow_view_time = clock_now;
                    Image map = renderer.shadow_map_image();
                    has_shadow_view = !map.empty() && scene.shadows;
                    if (has_shadow_view) shadow_view = Texture(map);
                    ui_layer.invalidate();  // new pixels behind the same kind of draw data
                }
                ImGui::SetNextWindowSize(ImVec2(276.0f, 310.0f), ImGuiCond_FirstUseEver);
                if (ImGui::Begin(tr(StringId::ShadowMapView), &st.show_shadow_map, ImGuiWindowFlags_NoSavedSettings)) {
                    if (has_shadow_view)
                        ImGui::Image(ImTextureID(std::intptr_t(shadow_view.id())), ImVec2(256.0f, 256.0f),
                                     ImVec2(0, 1), ImVec2(1, 0));  // uploaded bottom row first
                    else
                        ImGui::TextWrapped("%s", tr(StringId::ShadowMapNone));
                }
                ImGui::End();
            }
            if (rq.save) save();
            if (rq.load) load(st.load_path);
            if (rq.reload_shaders) reload_shaders();
            if (rq.screenshot) screenshot_now = true;
            if (rq.frame_selection) frame_selection();
            if (rq.reset_camera) camera.reset();
            if (rq.toggle_camera_mode) camera.toggle_mode();
            if (rq.vsync_changed && !window.set_vsync(st.vsync)) {
                message_error("vsync: the driver refused the change");
                st.vsync = window.vsync();
            }
            if (rq.add_model && !st.new_model_path.empty()) {
                // Added once its model is loaded (in the background): queued behind other loads.
                Object o;
                o.shape = ShapeKind::Mesh;
                std::error_code ec;
                fs::path p = fs::absolute(st.new_model_path, ec).lexically_normal();
                o.params.mesh = p.string();  // absolute while queued: the scene's folder may change meanwhile
                o.name = p.stem().string();
                PendingLoad add;
                add.added.push_back(o);
                loads.push_back(std::move(add));
                if (loads.size() == 1) start_front();
            }
        }
        // An edit that needs a model file processed again (a normal map asks for
        // tangents; a changed path): the object keeps its current geometry and
        // edit until the background load has the new one (then applied as queued).
        if (scene.objects.size() == before.objects.size()) {
            PendingLoad edit;
            for (std::size_t i = 0; i < scene.objects.size(); ++i) {
                const Object& o = scene.objects[i];
                if (o.shape != ShapeKind::Mesh) continue;
                const std::string key = geometry_key(scene, o);
                if (std::find(geometry.keys().begin(), geometry.keys().end(), key) != geometry.keys().end()) continue;
                edit.replaced.emplace_back(i, o);
                scene.objects[i] = before.objects[i];
            }
            if (!edit.replaced.empty()) {
                loads.push_back(std::move(edit));
                if (loads.size() == 1) start_front();
            }
        }
        // Labels and messages stay when the panel is hidden (Tab, --no-panel).
        for (const ViewCell& c : cells)
            if (!c.label.empty())
                draw_view_label(c.viewport.x / pixel_scale,
                                (drawable.height - c.viewport.y - c.viewport.height) / pixel_scale, c.label.c_str());
        draw_messages(st, now, area.x / pixel_scale, float(win.height), area.width / pixel_scale);
        if (!loads.empty() && loads.front().job)
            draw_load_progress(loads.front().job->progress(), loads.size() - 1, area.x / pixel_scale, 32.0f,
                               area.width / pixel_scale);
        try {
            for (const std::string& w : sync_scene(scene)) message_error(w);
            geometry.update(scene);
        } catch (const std::exception& ex) {  // GeometryError: keep the scene as it was
            message_error(ex.what());
            scene = std::move(before);
            st.selected_object = std::min(st.selected_object, int(scene.objects.size()) - 1);
        }
        cells = layout_cells(st.layout, area, scene, st.pitfalls, debug_view, gap);  // after the panel's edits
        const Scene drawn = posed(scene, animation_seconds);  // spins and lights that follow objects

        // --- Probe: the pixel under a click, in the view it fell in ---
        if (probe_request.pending) {
            probe_request.pending = false;
            probe_request.report = true;
            const int px = int(probe_request.x * pixel_scale), py_bottom = drawable.height - 1 - int(probe_request.y * pixel_scale);
            for (int i = 0; i < int(cells.size()); ++i) {
                const Viewport& vp = cells[i].viewport;
                if (px < vp.x || px >= vp.x + vp.width || py_bottom < vp.y || py_bottom >= vp.y + vp.height) continue;
                const int x = px - vp.x, y_top = vp.y + vp.height - 1 - py_bottom;
                probe.result = probe_pixel(drawn, geometry.geometry(), cells[i].view, vp.width, vp.height, x, y_top,
                                           &probe_textures);
                probe.background = !probe.result;
                probe.gpu_pixel.reset();
                probe.cell = i;
                probe.read_pending = probe.result.has_value();
                probe_opens_window = true;
                break;
            }
        }
        ImGui::Render();

        // --- Present: the whole frame, or only the views while the panel
        // repeats the last frame's and the window still shows it (a region
        // present, platform/sdl_window.hpp). A screenshot reads the whole
        // back buffer, so its frame is drawn whole.
        const bool ui_same = ui_layer.prepare(ImGui::GetDrawData(), drawable.width, drawable.height);
        const bool last_frame_now = quit || (cfg.window.frames > 0 && frame + 1 >= cfg.window.frames);
        const bool takes_screenshot = screenshot_now || (last_frame_now && !cfg.window.screenshot_path.empty());
        const bool views_only =
            panel_px > 0 && ui_same && panel_on_screen && window.can_present_region() && !takes_screenshot;

        // --- Draw: the views, their overlays, the UI ---
        glDisable(GL_SCISSOR_TEST);
        glViewport(0, 0, drawable.width, drawable.height);
        glClearColor(kGapGrey, kGapGrey, kGapGrey, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (panel_px > 0 && !views_only) {  // the panel's background (scene_panel.hpp)
            const glm::vec3 bg = panel_background(glm::vec3(kGapGrey));
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, 0, panel_px, drawable.height);
            glClearColor(bg.r, bg.g, bg.b, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glDisable(GL_SCISSOR_TEST);
        }
        for (int i = 0; i < int(cells.size()); ++i) {
            const ViewCell& c = cells[i];
            renderer.draw(drawn, c.view, c.viewport);
            if (probe.read_pending && probe.cell == i) {  // the GPU's pixel, before any overlay covers it
                glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
                glReadBuffer(GL_BACK);
                probe.gpu_pixel = read_pixel(c.viewport, probe.result->x, probe.result->y);
                probe.read_pending = false;
            }
            overlays.draw(build_overlay(drawn, geometry.geometry(), c.view, overlay_settings, probe.result), drawn.camera,
                          c.viewport);
        }
        if (probe_request.report && probe.result && probe.gpu_pixel) {  // on stderr too, for scripts
            const ProbeResult& r = *probe.result;
            std::fprintf(stderr, "probe: view %d pixel (%d, %d) object %zu triangle %d: CPU (%d, %d, %d) GPU (%d, %d, %d)\n",
                         probe.cell, r.x, r.y, r.object, r.triangle, r.color8[0], r.color8[1], r.color8[2],
                         (*probe.gpu_pixel)[0], (*probe.gpu_pixel)[1], (*probe.gpu_pixel)[2]);
        } else if (probe_request.report && probe.background) {
            std::fprintf(stderr, "probe: view %d: background\n", probe.cell);
        }
        probe_request.report = false;
        glViewport(0, 0, drawable.width, drawable.height);
        if (views_only)
            ui_layer.draw_outside({0, 0, panel_px, drawable.height});  // what of the UI lies over the views
        else
            ui_layer.draw();

        // --- Screenshots: F12 now, --screenshot on the last frame ---
        ++frame;
        if (cfg.window.frames > 0 && frame >= cfg.window.frames) quit = true;
        if (screenshot_now) {
            screenshot_now = false;
            std::string path = screenshot_name();
            try {
                write_png(read_back_buffer(drawable.width, drawable.height), path);
                st.last_screenshot = path;
                message_info("screenshot " + path);
            } catch (const ImageError& ex) {
                message_error(ex.what());
            }
        }
        if (quit && !cfg.window.screenshot_path.empty()) {
            try {
                write_png(read_back_buffer(drawable.width, drawable.height), cfg.window.screenshot_path);
            } catch (const ImageError& ex) {
                std::fprintf(stderr, "%s\n", ex.what());
                exit_code = 2;
            }
        }
        if (views_only)
            window.present_region(panel_px, 0, drawable.width - panel_px, drawable.height);
        else
            window.swap();
        panel_on_screen = panel_px > 0;
        if (!loads.empty() || !cancelled.empty()) {  // a load runs: leave it the CPU
            const double spare = kLoadingFrameSeconds - (seconds_since(start) - now);
            if (spare > 0.0) SDL_Delay(Uint32(spare * 1000.0));
        }
    }

    if (cfg.window.timing) print_timing(frame_times, panel_visible, window.drawable_size(), ui_layer.stats());
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    return exit_code;
}

}  // namespace lightlab
