// Phong shading, fragment stage: the interpolated normal, re-normalized,
// lit per fragment.
#version 330 core
#include "lighting.glsl"
#include "phong_surface.glsl"
#include "output.glsl"

out vec4 fs_out_col;

void main() {
    vec3 n = phong_surface();
    vec3 color = shade_view(vs_out_pos, n, eye_world);
    // The false colours are shown alone, untextured.
    vec3 texel = has_texture && debug_view == DEBUG_SHADED ? texture(texImage, vs_out_tex).rgb : vec3(1.0);
    fs_out_col = output_color(color * texel);
}
