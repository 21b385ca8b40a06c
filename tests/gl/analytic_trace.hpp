// A small analytic ray tracer for the tests: exact spheres (under any world
// transform, so exact ellipsoids) and planes, one ray through each pixel
// centre, lit with the CPU reference equations. The in-repository reference
// for tests/data/reference-scenes/ (independent of our meshes and
// rasterizer), and a check of the shared ray-traced images themselves.
#pragma once

#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace lightlab::test {

struct AnalyticTrace {
    Image image;  // RGB, round(clamp(c, 0, 1) * 255), linear
    // 1 where a pixel counts, by the rule of docs/testing.md (the reference scenes):
    // the ray hits an object, no pixel within 2 of it hits another object
    // or none (away from silhouettes), and the surface is not grazed
    // (cosine between normal and view direction above 0.2).
    std::vector<std::uint8_t> mask;
};

AnalyticTrace analytic_trace(const Scene& scene, int width, int height);

}  // namespace lightlab::test
