// The window's CPU geometry (see geometry_cache.hpp).
#include "app/geometry_cache.hpp"

#include <algorithm>

namespace lightlab {

const std::vector<ObjectGeometry>& GeometryCache::update(const Scene& scene) {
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

namespace {

// The whole scene's bounds: the sphere around the objects' spheres,
// centred on the box that holds them.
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

}  // namespace

BoundingSphere selection_bounds(const Scene& scene, const std::vector<ObjectGeometry>& built, int selected) {
    if (selected < 0 || selected >= int(scene.objects.size())) return scene_bounds(scene, built);
    const std::size_t i = std::size_t(selected);
    return i < built.size() ? object_bounds(scene.objects[i], built[i]) : object_bounds(scene, scene.objects[i]);
}

}  // namespace lightlab
