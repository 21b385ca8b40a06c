// What the window's F key frames: the selected object, or the whole scene
// (app/window_app.cpp; the camera's framing maths: scene/orbit_camera.hpp).
#pragma once

#include "scene/geometry.hpp"
#include "scene/orbit_camera.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace lightlab {

// What F frames: the selected object (`selected` < 0: the whole scene, the
// sphere around the objects' spheres). `built`: the objects' meshes when
// they are in step with the scene, or empty to build them here.
BoundingSphere selection_bounds(const Scene& scene, const std::vector<ObjectGeometry>& built, int selected);

}  // namespace lightlab
