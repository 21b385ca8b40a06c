// Flat shading, geometry stage: one colour per triangle, from the face
// normal (cross product of two world-space edges, counter-clockwise front
// faces) at the centroid, used over the whole triangle.
#version 330 core
#include "lighting.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vs_out_pos[];
in vec2 vs_out_tex[];

uniform vec3 eye_world;

flat out vec3 gs_out_color;
out vec2 gs_out_tex;

void main() {
    vec3 p0 = vs_out_pos[0], p1 = vs_out_pos[1], p2 = vs_out_pos[2];
    vec3 face_normal = normalize(cross(p1 - p0, p2 - p0));
    vec3 face_centre = (p0 + p1 + p2) / 3.0;
    vec3 color = shade_view(face_centre, face_normal, eye_world);  // or its false colour
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        gs_out_color = color;
        gs_out_tex = vs_out_tex[i];
        EmitVertex();
    }
    EndPrimitive();
}
