// What F frames (see selection_bounds.hpp).
#include "app/selection_bounds.hpp"

#include <algorithm>

namespace lightlab {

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
