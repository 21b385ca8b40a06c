// Model files (OBJ/MTL, glTF, PLY, STL, ... whatever assimp reads) into Parts.
// Limits and the clean-up steps are documented in docs/files.md.
#pragma once

#include "scene/geometry.hpp"
#include "scene/scene_limits.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace lightlab {

// What one model file may make us allocate (kMaxModelFileBytes,
// kMaxModelVertices, kMaxModelTriangles, kMaxModelMeshes) is in
// scene/scene_limits.hpp; beyond it a file is refused with a message.
// The importer process is killed when it has worked this many CPU seconds
// without a sign of life (ModelOptions::importer_timeout_seconds). assimp
// reports progress between its steps; the longest stretch of work between
// two reports while a real 1M-triangle OBJ loads is about 3 CPU s (assimp
// joining identical vertices; docs/files.md), so the limit leaves a wide
// margin, and a file that loops assimp is refused in about 8 s. The
// sanitizer builds (LIGHTLAB_LEAK_CHECKED) run our repair and normals 3 to
// 5 times slower and every allocation of assimp's through ASan's
// allocator: there a 1.2M-triangle file's normals alone take over 8 CPU s.
#ifdef LIGHTLAB_LEAK_CHECKED
constexpr int kImporterSilenceSeconds = 40;
#else
constexpr int kImporterSilenceSeconds = 8;
#endif
// A child that is silent without working (blocked) is killed after this
// many times the limit by the clock.
constexpr int kImporterWallSilenceFactor = 8;
// Address space the importer process may add to what it holds when it
// starts (RLIMIT_AS): the 256 MiB file read whole, assimp's copy of 8M vertices
// with normals and two UV sets (~480 MiB) and its vertex-joining tables,
// our own copy (8M x 48 bytes) and the pipe's buffer, with room for the
// allocator's slack. A header that makes assimp reserve more fails at once.
constexpr unsigned long long kImporterMemoryBytes = 4ull << 30;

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
    // Run assimp in a process of its own (scene/importer_process.hpp), so a
    // file that crashes or hangs assimp is refused with a message instead of
    // taking us down.
    bool isolate_importer = true;
    int importer_timeout_seconds = kImporterSilenceSeconds;  // CPU seconds without progress before it is killed
    // The importer process's executable; empty: default_importer_executable()
    // (LightLab itself, or $LIGHTLAB_IMPORTER).
    std::string importer_executable;
    // Set from another thread to stop the load: the importer process is
    // killed (within about 0.1 s) and load_model throws LoadCancelled; the
    // clean-up checks it between its steps. May be null.
    const std::atomic<bool>* cancel = nullptr;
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

// The same checks, import and clean-up from the file's bytes, in this
// process (no importer process: no crash isolation, no watchdog, no memory
// ceiling): for the fuzzer, which must run thousands of inputs a second,
// and for the browser. `name` names the file in messages; its
// extension tells the format. Files the model refers to (an OBJ's MTL,
// textures) are looked up beside `name`.
ObjectGeometry load_model_from_memory(const std::string& name, std::span<const std::uint8_t> bytes,
                                      const ModelOptions& options = {}, ModelStats* stats = nullptr);

}  // namespace lightlab
