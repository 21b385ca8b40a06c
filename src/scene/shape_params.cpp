// The table of the built-in shapes' parameters (see shape_params.hpp).
#include "scene/shape_params.hpp"

#include "scene/scene_limits.hpp"

namespace lightlab {

namespace {

using P = ShapeParams;

constexpr ShapeParam kSize{.key = "size", .real = &P::size, .label = "Size", .panel_id = "size",
                           .speed = 0.05f, .low = 0.01f, .high = 1000.0f, .floor = 0.01f};
constexpr ShapeParam kSubdivisions{.key = "subdivisions", .count = &P::subdivisions, .min = 1,
                                   .max = kMaxSubdivisions, .label = "Subdivisions", .panel_id = "subdiv",
                                   .low = 1, .high = 128};
constexpr ShapeParam kRadius{.key = "radius", .real = &P::radius, .label = "Radius", .panel_id = "radius",
                             .speed = 0.01f, .low = 0.01f, .high = 1000.0f, .floor = 0.01f};
constexpr ShapeParam kSlices{.key = "slices", .count = &P::slices, .min = 3, .max = kMaxSlicesStacks,
                             .label = "Slices", .panel_id = "slices", .low = 3, .high = 256};
constexpr ShapeParam kSphereStacks{.key = "stacks", .count = &P::stacks, .min = 2, .max = kMaxSlicesStacks,
                                   .label = "Stacks", .panel_id = "stacks", .low = 2, .high = 256};
// A file's torus may ask for 2 stacks as a sphere may (make_torus refuses
// it); the panel keeps the torus at 3 or more.
constexpr ShapeParam kTorusStacks{.key = "stacks", .count = &P::stacks, .min = 2, .max = kMaxSlicesStacks,
                                  .label = "Stacks", .panel_id = "stacks", .low = 3, .high = 256};
// The floors leave room for minor < major (the panel keeps the tube inside the ring).
constexpr ShapeParam kMajorRadius{.key = "major_radius", .real = &P::major_radius, .label = "MajorRadius",
                                  .panel_id = "major", .speed = 0.01f, .low = 0.02f, .high = 1000.0f,
                                  .floor = 0.002f};
constexpr ShapeParam kMinorRadius{.key = "minor_radius", .real = &P::minor_radius, .label = "MinorRadius",
                                  .panel_id = "minor", .speed = 0.01f, .low = 0.01f, .high = 1000.0f,
                                  .floor = 0.001f};
constexpr ShapeParam kTessellation{.key = "tessellation", .count = &P::tessellation, .min = 1,
                                   .max = kMaxTessellation, .label = "Tessellation", .panel_id = "tess",
                                   .low = 1, .high = 64};
constexpr ShapeParam kFit{.key = "fit", .flag = &P::fit};  // mesh: scale and centre into a unit box

constexpr ShapeParam kPlane[] = {kSize, kSubdivisions};
constexpr ShapeParam kSphere[] = {kRadius, kSlices, kSphereStacks};
constexpr ShapeParam kTorus[] = {kMajorRadius, kMinorRadius, kSlices, kTorusStacks};
constexpr ShapeParam kCube[] = {kSize};
constexpr ShapeParam kTeapot[] = {kSize, kTessellation};
constexpr ShapeParam kMesh[] = {kFit};

}  // namespace

std::span<const ShapeParam> shape_params(ShapeKind kind) {
    switch (kind) {
        case ShapeKind::Plane: return kPlane;
        case ShapeKind::Sphere: return kSphere;
        case ShapeKind::Torus: return kTorus;
        case ShapeKind::Cube: return kCube;
        case ShapeKind::Teapot: return kTeapot;
        case ShapeKind::Mesh: return kMesh;
    }
    return {};
}

}  // namespace lightlab
