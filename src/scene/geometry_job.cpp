// Background model loading (see geometry_job.hpp).
#include "scene/geometry_job.hpp"

#include "scene/model_loader.hpp"

#include <algorithm>

namespace lightlab {

GeometryJob::GeometryJob(const Scene& scene, const std::vector<Object>& objects) {
    Scene base = scene;  // what resolve() and geometry_key() need: the folder, not the objects
    base.objects.clear();
    progress_.total = int(objects.size());
#ifdef __EMSCRIPTEN__
    // The browser build has one thread (no SharedArrayBuffer without the
    // page's cross-origin isolation, docs/web.md): the load runs here, and
    // the frame it starts in waits for it.
    run(std::move(base), objects);
#else
    thread_ = std::thread(&GeometryJob::run, this, std::move(base), objects);
#endif
}

GeometryJob::~GeometryJob() {
    cancel();
    if (thread_.joinable()) thread_.join();
}

void GeometryJob::cancel() { cancel_ = true; }

bool GeometryJob::done() const { return done_.load(); }

GeometryJob::Progress GeometryJob::progress() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return progress_;
}

std::map<std::string, ObjectGeometry> GeometryJob::take() {
    if (thread_.joinable()) thread_.join();  // done() was true: returns at once
    if (error_) std::rethrow_exception(error_);
    return std::move(built_);
}

void GeometryJob::run(Scene scene, std::vector<Object> objects) {
    try {
        for (std::size_t i = 0; i < objects.size(); ++i) {
            if (cancel_) throw LoadCancelled(scene.resolve(objects[i].params.mesh) + ": loading cancelled");
            const std::string key = geometry_key(scene, objects[i]);
            if (!built_.count(key)) {
                auto progress = [&](const std::string& path, float fraction) {
                    std::lock_guard<std::mutex> lock(mutex_);
                    progress_.path = path;
                    progress_.fraction = (float(i) + std::clamp(fraction, 0.0f, 1.0f)) / float(objects.size());
                };
                progress(scene.resolve(objects[i].params.mesh), 0.0f);
                built_.emplace(key, build_geometry(scene, objects[i], progress, &cancel_));
            }
            std::lock_guard<std::mutex> lock(mutex_);
            progress_.done = int(i) + 1;
            progress_.fraction = float(i + 1) / float(objects.size());
        }
    } catch (...) {  // GeometryError (LoadCancelled), bad_alloc: take() rethrows it on the caller's thread
        error_ = std::current_exception();
        built_.clear();
    }
    done_ = true;
}

std::vector<Object> objects_to_load(const Scene& scene, const std::vector<std::string>& ready_keys) {
    std::vector<Object> out;
    std::vector<std::string> seen = ready_keys;
    for (const Object& o : scene.objects) {
        if (o.shape != ShapeKind::Mesh) continue;
        std::string key = geometry_key(scene, o);
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
        seen.push_back(key);
        out.push_back(o);
    }
    return out;
}

}  // namespace lightlab
