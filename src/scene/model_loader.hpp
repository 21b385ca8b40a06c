// Model files (OBJ/MTL, glTF, PLY, STL, ... whatever assimp reads) into Parts.
// Limits and the clean-up steps are documented in docs/files.md.
#pragma once

#include "scene/geometry.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace lightlab {

// What one model file may make us allocate; beyond these it is refused
// with a message (docs/files.md).
constexpr std::uintmax_t kMaxModelFileBytes = 256u << 20;  // 256 MiB on disk
constexpr std::size_t kMaxModelVertices = 8'000'000;       // after import, all meshes
constexpr std::size_t kMaxModelTriangles = 8'000'000;
constexpr std::size_t kMaxModelMeshes = 65'536;
// The importer process is killed after this long without a sign of life
// (ModelOptions::importer_timeout_seconds).
constexpr int kImporterSilenceSeconds = 60;

// A load stopped through ModelOptions::cancel ("<path>: loading cancelled").
struct LoadCancelled : GeometryError {
    using GeometryError::GeometryError;
};

// Progress of one load: `fraction` grows from 0 to 1 (1 is sent once, at
// the end). Called on the loading thread.
using LoadProgress = std::function<void(const std::string& path, float fraction)>;

struct ModelOptions {
    bool fit_unit_box = false;           // the scene file's "fit": true
    float crease_angle_degrees = 60.0f;  // generated normals: sharper edges stay hard
    LoadProgress progress;               // may be empty
    // Run assimp in a forked child process, so a file that crashes or hangs
    // assimp is refused with a message instead of taking us down.
    bool isolate_importer = true;
    int importer_timeout_seconds = kImporterSilenceSeconds;  // silence before it is killed
    // Set from another thread to stop the load: the importer process is
    // killed (within about 0.1 s) and load_model throws LoadCancelled; the
    // clean-up checks it between its steps. May be null.
    const std::atomic<bool>* cancel = nullptr;
    // Tests only: the importer process kills itself with SIGSEGV, to prove
    // the caller survives an importer crash.
    bool crash_importer_for_test = false;
};

// What the clean-up did, for messages and tests.
struct ModelStats {
    std::size_t meshes = 0;              // parts kept
    std::size_t triangles = 0;           // drawn, after clean-up
    std::size_t non_finite_dropped = 0;  // triangles with a NaN or infinite coordinate
    std::size_t degenerate_dropped = 0;
    std::size_t out_of_range_dropped = 0;
    std::size_t winding_repaired = 0;    // triangles reversed to agree with their neighbours
    std::size_t normals_generated = 0;   // parts whose normals we made
    std::size_t points_or_lines = 0;     // primitives that are not triangles (not drawn)
};

// Load every mesh of the file with node transforms applied and the file's
// materials (Ka, Kd, Ks, Ns, diffuse texture and the lighting maps; textures
// inside the file become files in embedded_texture_dir(), see
// scene/embedded_texture.hpp). Bad triangles are dropped, winding repaired,
// missing normals generated. Warnings (dropped triangles, repaired winding,
// an embedded texture that cannot be used) go to the result's `warnings`.
// Throws GeometryError "<path>: <problem>" and nothing else.
ObjectGeometry load_model(const std::string& path, const ModelOptions& options = {}, ModelStats* stats = nullptr);

}  // namespace lightlab
