// Model files loaded on a background thread, so the window keeps drawing
// frames while a big model is imported, repaired and cached: the CPU part
// of build_geometry (scene/geometry.hpp) for a list of objects, with its
// progress readable from the frame loop and the result handed over once
// done. No GL here: the caller uploads on its own thread (the window gives
// the result to AssetCache::provide, scene/asset_cache.hpp, before
// AssetCache::update and Renderer::sync).
// See also app/load_progress.hpp, the command line's synchronous twin.
#pragma once

#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace lightlab {

class GeometryJob {
public:
    struct Progress {
        std::string path;       // the model file being read now (empty before the first)
        float fraction = 0.0f;  // of the whole job, 0..1
        int done = 0, total = 0;  // files
    };

    // Starts building `objects` (paths resolved against `scene`'s folder)
    // on a new thread. Objects with the same geometry key are built once.
    GeometryJob(const Scene& scene, const std::vector<Object>& objects);
    // Cancels and waits: an importer process is killed, the thread joined,
    // so quitting while a load runs neither hangs nor leaks.
    ~GeometryJob();
    GeometryJob(const GeometryJob&) = delete;
    GeometryJob& operator=(const GeometryJob&) = delete;

    // Asks the job to stop soon (take() then throws LoadCancelled).
    void cancel();
    bool done() const;
    Progress progress() const;
    // Once done(): the geometry by geometry_key(); or throws what stopped it
    // (GeometryError naming the file, LoadCancelled). Call once.
    std::map<std::string, ObjectGeometry> take();

private:
    void run(Scene scene, std::vector<Object> objects);

    std::atomic<bool> cancel_{false};
    std::atomic<bool> done_{false};
    mutable std::mutex mutex_;
    Progress progress_;                            // guarded by mutex_
    std::map<std::string, ObjectGeometry> built_;  // written by the thread before done_
    std::exception_ptr error_;                     // likewise
    std::thread thread_;                           // last: started once the members above exist
};

// The objects of `scene` whose geometry is not among `ready_keys` and comes
// from a model file (built-in shapes are quick enough for the frame loop).
std::vector<Object> objects_to_load(const Scene& scene, const std::vector<std::string>& ready_keys);

}  // namespace lightlab
