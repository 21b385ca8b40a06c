// The background load queue (see load_queue.hpp).
#include "app/load_queue.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace lightlab {

namespace fs = std::filesystem;

std::vector<std::string> LoadQueue::load_scene(SceneLoadResult loaded, const std::string& path) {
    std::vector<std::string> cancelled_lines;
    for (Pending& p : loads_)
        if (p.job) {
            cancelled_lines.push_back((p.request.scene_load ? p.request.path : p.job->progress().path) +
                                      ": loading cancelled");
            p.job->cancel();
            cancelled_.push_back(std::move(p.job));  // joined once it has stopped, not now
        }
    loads_.clear();
    Pending p;
    p.request.scene_load = true;
    p.request.loaded = std::move(loaded);
    p.request.path = path;
    loads_.push_back(std::move(p));
    return cancelled_lines;
}

void LoadQueue::push(LoadRequest request) { loads_.push_back({std::move(request), nullptr}); }

std::optional<ReadyLoad> LoadQueue::take_finished() {
    cancelled_.erase(std::remove_if(cancelled_.begin(), cancelled_.end(), [](const auto& j) { return j->done(); }),
                     cancelled_.end());
    if (loads_.empty() || !loads_.front().job || !loads_.front().job->done()) return std::nullopt;
    Pending front = std::move(loads_.front());
    loads_.pop_front();
    ReadyLoad ready;
    ready.request = std::move(front.request);
    try {
        ready.geometry = front.job->take();
    } catch (const std::exception& e) {  // GeometryError (LoadCancelled): the request is dropped
        ready.error = e.what();
    }
    return ready;
}

std::optional<ReadyLoad> LoadQueue::start_next(const Scene& current, const std::vector<std::string>& built_keys) {
    if (loads_.empty() || loads_.front().job) return std::nullopt;
    Pending& front = loads_.front();
    const LoadRequest& r = front.request;
    std::vector<Object> needed;
    if (r.scene_load) {
        needed = objects_to_load(r.loaded.scene, built_keys);
    } else {
        Scene with = current;  // the objects resolved against the current scene's folder
        with.objects = r.added;
        for (const auto& [i, o] : r.replaced) with.objects.push_back(o);
        needed = objects_to_load(with, built_keys);
    }
    if (!needed.empty()) {
        front.job = std::make_unique<GeometryJob>(r.scene_load ? r.loaded.scene : current, needed);
        return std::nullopt;
    }
    ReadyLoad ready;
    ready.request = std::move(front.request);
    loads_.pop_front();
    return ready;
}

void merge_objects(Scene& scene, LoadRequest& request) {
    for (auto& [i, o] : request.replaced)
        if (i < scene.objects.size()) scene.objects[i] = o;  // gone meanwhile: dropped
    for (Object& o : request.added) {
        std::error_code ec;
        std::string relative = fs::proximate(o.params.mesh, scene.base_dir, ec).string();
        if (!scene.base_dir.empty() && !ec && scene.resolve(relative) == o.params.mesh) o.params.mesh = relative;
        scene.objects.push_back(o);
    }
}

}  // namespace lightlab
