// Phong shading, fragment stage, for many lights: phong.frag with the loop
// over this fragment's cluster's lights only (light_clusters.glsl). A program
// of its own, not a branch in phong.frag: llvmpipe runs both sides of a
// branch, so one shader with both loops would pay for both. The surface is
// phong.frag's (phong_surface.glsl). (The false-colour views use phong.frag.)
#version 330 core
#include "lighting.glsl"
#include "light_clusters.glsl"
#include "phong_surface.glsl"
#include "output.glsl"

out vec4 fs_out_col;

void main() {
    vec3 n = phong_surface();
    vec3 color = shade_clustered(vs_out_pos, n, eye_world);
    vec3 texel = has_texture ? texture(texImage, vs_out_tex).rgb : vec3(1.0);
    fs_out_col = output_color(color * texel);
}
