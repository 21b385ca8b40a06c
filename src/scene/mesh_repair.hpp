// Clean-up of triangle meshes read from files, before they are lit: bad
// triangles dropped, winding made consistent, missing normals generated with
// a crease angle, and the fit-to-unit-box option. Pure CPU code (no assimp,
// no GL) so each step is tested on hand-made meshes (tests/cpu/test_mesh_repair.cpp).
// See also scene/model_loader.cpp, which runs these steps in this order.
#pragma once

#include "scene/mesh.hpp"

#include <cstddef>
#include <vector>

namespace lightlab {

struct DropCounts {
    std::size_t non_finite = 0;      // a NaN or infinite coordinate
    std::size_t degenerate = 0;      // repeated corner, zero area or (near-)collinear
    std::size_t out_of_range = 0;    // an index past the vertex array
};

// Remove triangles that cannot be lit: out-of-range indices, non-finite
// positions, zero or near-zero area (sine of the largest angle's complement
// below 1e-6). Unused vertices stay (harmless).
DropCounts drop_bad_triangles(Mesh& mesh);

// Make neighbouring triangles agree on their winding (a shared edge is
// walked in opposite directions), so face normals from cross products all
// point to the same side. Vertices are welded by position to find
// neighbours. Per connected piece: a closed piece is turned so it encloses a
// positive volume (counter-clockwise seen from outside, as OpenGL's front
// faces); an open piece keeps the orientation of the majority of its
// triangles. With `trust_vertex_normals`, each triangle is instead turned to
// face the same way as the sum of its vertex normals (the file's normals say
// which side is the front). Returns the number of triangles reversed.
std::size_t orient_consistently(Mesh& mesh, bool trust_vertex_normals);

// Replace the normals with smooth ones: at each corner the angle-weighted
// average of the face normals around that position whose angle to this
// face's normal is at most `crease_angle_degrees`; sharper edges stay hard
// (the vertex is split). Vertices are re-indexed.
void generate_smooth_normals(Mesh& mesh, float crease_angle_degrees);

// Scale uniformly and translate so the union of the meshes' bounding boxes
// is centred on the origin with its longest side 1. No-op on empty input
// or a box of zero size.
void fit_unit_box(std::vector<Mesh*> meshes);

}  // namespace lightlab
