// Turns a scene object into triangle meshes with materials: the built-in
// shapes directly, model files through assimp (scene/model_loader.hpp).
// Both renderers (GPU and CPU reference) draw what this returns.
#pragma once

#include "scene/mesh.hpp"
#include "scene/scene.hpp"

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab {

struct GeometryError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One mesh with one material. `texture` is a resolved path (empty: white).
struct Part {
    Mesh mesh;
    Material material;
    std::string texture;
    MaterialMaps maps;  // resolved paths
};

struct ObjectGeometry {
    std::vector<Part> parts;
    std::vector<std::string> warnings;  // one line each, naming the file (model clean-up)
};

// Progress of a model file's loading (scene/model_loader.hpp): fraction 0..1.
using GeometryProgress = std::function<void(const std::string& path, float fraction)>;

// Build an object's meshes. A material given in the scene overrides a
// model file's. Throws GeometryError naming the file and the problem (and
// nothing else). `progress`, when set, hears about model files as they load;
// `cancel`, when set to true from another thread, stops a model file's load
// (LoadCancelled, scene/model_loader.hpp).
ObjectGeometry build_geometry(const Scene& scene, const Object& object, const GeometryProgress& progress = {},
                              const std::atomic<bool>* cancel = nullptr);

// The scene's material on an object's parts, as build_geometry puts it
// there (a built-in shape's always, a model's when the scene gives one);
// for geometry kept while the material is edited.
void apply_scene_material(const Scene& scene, const Object& object, ObjectGeometry& geometry);

// A key that changes whenever build_geometry's result would: the shape and
// its parameters, the model path and its fit option. Renderers cache meshes by it.
std::string geometry_key(const Scene& scene, const Object& object);

}  // namespace lightlab
