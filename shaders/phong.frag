// Phong shading, fragment stage: the interpolated normal, re-normalized,
// lit per fragment.
#version 330 core
#include "lighting.glsl"

in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;

uniform vec3 eye_world;
uniform sampler2D texImage;
uniform bool pitfall_no_renormalize;  // interpolated normals are shorter than 1

out vec4 fs_out_col;

void main() {
    vec3 n = pitfall_no_renormalize ? vs_out_norm : normalize(vs_out_norm);
    vec3 color = shade(vs_out_pos, n, eye_world);
    fs_out_col = vec4(color, 1.0) * texture(texImage, vs_out_tex);
    fs_out_col.a = 1.0;
}
