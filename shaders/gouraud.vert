// Gouraud shading, vertex stage: the lighting is evaluated here, per vertex,
// and the colour is interpolated across the triangle.
#version 330 core
#include "transform.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;

out vec3 vs_out_color;
out vec2 vs_out_tex;

void main() {
    surface_from_material();
    gl_Position = MVP * vec4(vs_in_pos, 1.0);
    vec3 position_world = (world * vec4(vs_in_pos, 1.0)).xyz;
    vec3 n = normal_to_world(vs_in_norm);
    if (!pitfall_no_renormalize) n = normalize(n);
    vs_out_color = shade_view(position_world, n, eye_world);  // or its false colour
    vs_out_tex = vs_in_tex;
}
