// Newell's Utah teapot as data: 32 bicubic Bezier patches indexing 306
// control points (public domain; provenance in teapot_data.cpp). z is up in
// this data; make_teapot (scene/shapes.cpp) turns it y-up and tessellates it.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace lightlab {

constexpr int kTeapotPatchCount = 32;
constexpr int kTeapotControlPointCount = 306;

// 4x4 control points, row-major: entry 4*r + c, zero-based into the points.
using TeapotPatch = std::array<std::uint16_t, 16>;

extern const std::array<TeapotPatch, kTeapotPatchCount> kTeapotPatches;
extern const std::array<glm::vec3, kTeapotControlPointCount> kTeapotControlPoints;

}  // namespace lightlab
