// The window's background loads: requests that need model files processed
// before they can be applied (a scene, models added, objects whose edit
// needs their model again), queued and loaded one GeometryJob at a time
// (scene/geometry_job.hpp) while the window keeps drawing the current
// scene. A scene load replaces everything queued before it (those belong
// to the scene it replaces); models added are loaded one after another.
// No window and no GL: the frame loop asks for ready requests and applies
// them (app/window_app.cpp); tests/cpu/test_load_queue.cpp drives it alone.
#pragma once

#include "scene/geometry.hpp"
#include "scene/geometry_job.hpp"
#include "scene/scene.hpp"
#include "scene/scene_file.hpp"

#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lightlab {

// What a request changes once its models are in.
struct LoadRequest {
    bool scene_load = false;
    SceneLoadResult loaded;  // scene_load: the new scene and its file's warnings
    std::string path;        // scene_load: its file
    std::vector<Object> added;  // otherwise: objects to append (model paths absolute while queued)
    std::vector<std::pair<std::size_t, Object>> replaced;  // and edited objects (by index) to put in place
};

// A request taken off the queue, to apply now.
struct ReadyLoad {
    LoadRequest request;
    std::map<std::string, ObjectGeometry> geometry;  // built by its job, by geometry_key(); hand over first
    std::string error;  // not empty: its job failed (GeometryError, LoadCancelled) and the request is dropped
};

class LoadQueue {
public:
    // Queues a scene load, cancelling every job queued before it; returns
    // one line per job cancelled ("FILE: loading cancelled").
    std::vector<std::string> load_scene(SceneLoadResult loaded, const std::string& path);
    // Queues models added or objects edited, behind what is queued.
    void push(LoadRequest request);

    // When the front request's job is done: that request, taken off the
    // queue, with its geometry (or its error). Call once a frame.
    std::optional<ReadyLoad> take_finished();
    // When the front request has no job yet: starts its job (returns
    // nothing) or, when it needs no model loaded (`built_keys` holds them
    // all, or it has none), takes it off the queue to apply at once. Call
    // again after applying, until it returns nothing.
    std::optional<ReadyLoad> start_next(const Scene& current, const std::vector<std::string>& built_keys);

    bool empty() const { return loads_.empty(); }
    // Queued requests, or cancelled jobs not stopped yet: the window then
    // leaves the loader the CPU.
    bool busy() const { return !loads_.empty() || !cancelled_.empty(); }
    // The job that runs now (nullptr: none) and how many requests wait behind it.
    const GeometryJob* running() const { return loads_.empty() ? nullptr : loads_.front().job.get(); }
    std::size_t waiting() const { return loads_.empty() ? 0 : loads_.size() - 1; }

private:
    struct Pending {
        LoadRequest request;
        std::unique_ptr<GeometryJob> job;  // running while this is the queue's front
    };
    std::deque<Pending> loads_;  // destroyed (cancelled, joined) with the queue
    std::vector<std::unique_ptr<GeometryJob>> cancelled_;  // told to stop; dropped once they have
};

// Puts a request of added or edited objects into `scene`: the edited ones
// at their index (one gone meanwhile is dropped), the added ones appended,
// their model paths relative to the scene's folder where they can be, as
// scene files write them.
void merge_objects(Scene& scene, LoadRequest& request);

}  // namespace lightlab
