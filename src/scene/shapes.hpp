// Parametric shapes with analytic normals and UVs (the sheet: normals
// computed from parametric surfaces), and the Utah teapot from its Bezier
// patches. All are counter-clockwise from outside, normals unit length, y up.
// Bad arguments (counts below the minimum, sizes not positive and finite, more
// than 2^24 vertices) throw std::invalid_argument naming the parameter.
// See also tests/cpu/test_shapes.cpp, which checks every count below.
#pragma once

#include "scene/mesh.hpp"

namespace lightlab {

// Square in the plane y = 0, centred at the origin, normal +y, side `size`,
// `subdivisions` quads per side (>= 1). (subdivisions+1)^2 vertices,
// 6*subdivisions^2 indices. UV spans [0, 1] over the whole plane, u along +x
// and v along -z (unmirrored seen from above); materials repeat it if they ask.
Mesh make_plane(float size, int subdivisions);

// UV sphere centred at the origin: `slices` around the y axis (>= 3), `stacks`
// pole to pole (>= 2). (slices+1)*(stacks+1) vertices (seam and poles
// duplicated for the UVs); 6*slices*(stacks-1) indices, since the two pole
// rows have one triangle per slice, not a zero-area pair (36x12: 481 vertices,
// 2376 indices, as sokol's). u = slice/slices (u = 0 at -z, 0.5 facing +z),
// v = stack/stacks from 0 at the south pole (y = -radius) to 1 at the north.
Mesh make_sphere(float radius, int slices, int stacks);

// Torus around the y axis, centred at the origin: ring radius `major_radius`,
// tube `minor_radius` (0 < minor < major). `slices` around the ring (>= 3),
// `stacks` around the tube (>= 3). (slices+1)*(stacks+1) vertices,
// 6*slices*stacks indices. u = slice/slices as the sphere's; v =
// stack/stacks around the tube from the outer equator, rising towards +y.
Mesh make_torus(float major_radius, float minor_radius, int slices, int stacks);

// Axis-aligned cube of side `size` centred at the origin: 24 vertices (4 per
// face, flat normals), 36 indices. Each face's UV spans [0, 1], upright on the
// side faces.
Mesh make_cube(float size);

// The Utah teapot from Newell's 32 bicubic Bezier patches, `tessellation`
// quads per patch side (>= 1), positions and normals from the patch and its
// derivatives. 32*(tessellation+1)^2 vertices; 64*t^2 - 8*t triangles (t =
// tessellation): the 8 patches meeting at the knob top and the bottom centre
// have one triangle per quad on their pole row. Exactly `size` tall, standing
// on y = 0, its bounding box centred on the y axis; spout towards +x, handle
// towards -x. Each patch's UV is its (u, v) parameter over [0, 1]^2.
// Tessellation 1 and 2 are valid but crude: at 1 the spout tip's patches have
// collinear corners (4 zero-area triangles) and the tube patches go flat; at 2
// two triangles at the spout's lip wind against their normals. From 3 up every
// triangle has area and faces the way its normals do.
Mesh make_teapot(float size, int tessellation);

}  // namespace lightlab
