// A small analytic ray tracer for the tests: exact spheres (under any world
// transform, so exact ellipsoids) and planes, one ray through each pixel
// centre, lit with the CPU reference equations. Used to check the shared
// ray-traced reference images themselves, independently of our meshes.
#pragma once

#include "scene/image.hpp"
#include "scene/scene.hpp"

namespace lightlab::test {

// normal_passes: how many times the inverse transpose of world is applied
// to the object-space normal (1 is right; 2 reproduces a known defect).
Image analytic_trace(const Scene& scene, int width, int height, int normal_passes = 1);

}  // namespace lightlab::test
