// The main window's files (see window_app_state.hpp): the first scene read
// before the window opens; scenes and models through the load queue
// (app/load_queue.hpp) and applied when they are ready; model edits queued;
// shaders reloaded; the scene saved; the window's messages.
#include "app/window_app_state.hpp"

#include "app/load_progress.hpp"
#include "app/selection_bounds.hpp"
#include "platform/page_services.hpp"
#include "scene/geometry_job.hpp"
#include "scene/model_import.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

void apply_overrides(Scene& s, const RunConfig& cfg) {
    if (cfg.shading) s.shading = *cfg.shading;
    if (cfg.terms) s.terms = *cfg.terms;
    if (cfg.specular_model) s.specular_model = *cfg.specular_model;
}

}  // namespace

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

// ---------------------------------------------------------------------------
// Models: added, dropped, edited (loaded in the background)
// ---------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------
// Scenes and models through the load queue, shaders, saving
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
        if (pitfalls_.demo_return && path != pitfalls_.demo_path) pitfalls_.demo_return.reset();  // another scene: the demonstration is over
        scene_ = std::move(r.scene);
        probe_.reset();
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
    pitfalls_.key.clear();  // the pitfall split measures with the new shaders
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

}  // namespace lightlab
