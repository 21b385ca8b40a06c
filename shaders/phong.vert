// Phong shading, vertex stage: the sheet's four outputs.
#version 330 core
#include "transform.glsl"

layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;
layout(location = 3) in vec4 vs_in_tangent;  // normal mapping only

out vec3 vs_out_pos;   // world position
out vec3 vs_out_norm;  // world normal, not yet unit
out vec2 vs_out_tex;
out vec4 vs_out_tangent;  // world, w the handedness

void main() {
    gl_Position = MVP * vec4(vs_in_pos, 1.0);
    vs_out_pos = (world * vec4(vs_in_pos, 1.0)).xyz;
    vs_out_norm = normal_to_world(vs_in_norm);
    vs_out_tex = vs_in_tex;
    vs_out_tangent = vec4(mat3(world) * vs_in_tangent.xyz, vs_in_tangent.w);  // tangents follow the surface
}
