// The window's CPU copy of its objects' meshes, which the probe, the
// overlays and F (frame the selection) need: rebuilt only where an
// object's geometry key changed (as the Renderer's GPU copies), materials
// refreshed every time (they are edited live).
#pragma once

#include "scene/geometry.hpp"
#include "scene/orbit_camera.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>
#include <vector>

namespace lightlab {

class GeometryCache {
public:
    // Throws GeometryError (a model that does not load) and leaves the cache as it was.
    const std::vector<ObjectGeometry>& update(const Scene& scene);
    const std::vector<ObjectGeometry>& geometry() const { return geometry_; }
    // The geometry keys of the objects last updated: what needs no loading.
    const std::vector<std::string>& keys() const { return keys_; }
    // Built elsewhere (a background load): the next update() takes it for `key`.
    void provide(const std::string& key, ObjectGeometry g) { provided_[key] = std::move(g); }

private:
    std::map<std::string, ObjectGeometry> provided_;
    std::vector<std::string> keys_;
    std::vector<ObjectGeometry> geometry_;
};

// What F frames: the selected object (`selected` < 0: the whole scene, the
// sphere around the objects' spheres). `built`: the objects' meshes when
// they are in step with the scene, or empty to build them here.
BoundingSphere selection_bounds(const Scene& scene, const std::vector<ObjectGeometry>& built, int selected);

}  // namespace lightlab
