// Flat shading without a geometry stage (OpenGL ES 3.0 / WebGL2, see
// src/gpu/gl_features.hpp): every corner of a triangle carries all three of
// its corners, so each lights the whole triangle exactly as flat.geom does:
// the face normal (cross product of two world-space edges, counter-clockwise
// front faces) at the centroid, one colour for the triangle. The three
// corners compute the same value; `flat` keeps the last one's.
#version 330 core
#include "transform.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 vs_in_pos;
layout(location = 2) in vec2 vs_in_tex;
layout(location = 4) in vec3 vs_in_corner0;  // the triangle's corners, in its own order
layout(location = 5) in vec3 vs_in_corner1;
layout(location = 6) in vec3 vs_in_corner2;

flat out vec3 gs_out_color;  // the names flat.frag reads, as from flat.geom
out vec2 gs_out_tex;

void main() {
    surface_from_material();
    gl_Position = MVP * vec4(vs_in_pos, 1.0);
    vec3 p0 = (world * vec4(vs_in_corner0, 1.0)).xyz;
    vec3 p1 = (world * vec4(vs_in_corner1, 1.0)).xyz;
    vec3 p2 = (world * vec4(vs_in_corner2, 1.0)).xyz;
    vec3 face_normal = normalize(cross(p1 - p0, p2 - p0));
    vec3 face_centre = (p0 + p1 + p2) / 3.0;
    gs_out_color = shade_view(face_centre, face_normal, eye_world);  // or its false colour
    gs_out_tex = vs_in_tex;
}
