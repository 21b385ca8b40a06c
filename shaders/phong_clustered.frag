// Phong shading, fragment stage, for many lights: phong.frag with the loop
// over this fragment's cluster's lights only (light_clusters.glsl). A program
// of its own, not a branch in phong.frag: llvmpipe runs both sides of a
// branch, so one shader with both loops would pay for both.
#version 330 core
#include "lighting.glsl"
#include "light_clusters.glsl"

in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;

uniform vec3 eye_world;
uniform sampler2D texImage;
uniform bool pitfall_no_renormalize;  // interpolated normals are shorter than 1

out vec4 fs_out_col;

void main() {
    vec3 n = pitfall_no_renormalize ? vs_out_norm : normalize(vs_out_norm);
    vec3 color = shade_clustered(vs_out_pos, n, eye_world);
    fs_out_col = vec4(color, 1.0) * texture(texImage, vs_out_tex);
    fs_out_col.a = 1.0;
}
