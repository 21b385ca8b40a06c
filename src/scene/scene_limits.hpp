// The scene's limits, named once: what a scene file may ask for, what the
// panel lets a user set, and what a model file may make us allocate. The
// shapes' parameter table (scene/shape_params.cpp, which the scene file and
// the panel read), the scene file reader (scene/scene_file.cpp), the panel
// (ui/scene_panel.cpp) and both model loaders (scene/model_import.hpp) read
// them from here;
// docs/scene-format.md and docs/files.md list them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lightlab {

// --- Built-in shapes: tessellation counts ---
constexpr int kMaxSlicesStacks = 2048;  // sphere and torus
constexpr int kMaxSubdivisions = 2048;  // plane
constexpr int kMaxTessellation = 256;   // teapot patches

// --- Materials ---
constexpr float kMaxShininess = 10000.0f;  // the specular exponent

// --- Model files: beyond these a file is refused with a message ---
constexpr std::uintmax_t kMaxModelFileBytes = 256u << 20;  // 256 MiB on disk
constexpr std::size_t kMaxModelVertices = 8'000'000;       // after import, all meshes
constexpr std::size_t kMaxModelTriangles = 8'000'000;
constexpr std::size_t kMaxModelMeshes = 65'536;

}  // namespace lightlab
