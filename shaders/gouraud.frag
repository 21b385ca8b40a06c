// Gouraud shading, fragment stage: interpolated colour times the texture,
// which is still sampled per fragment.
#version 330 core
#include "output.glsl"

in vec3 vs_out_color;
in vec2 vs_out_tex;

uniform sampler2D texImage;

out vec4 fs_out_col;

void main() {
    // debug_view (switches.glsl) 0: shaded; else a false colour, shown untextured.
    vec3 texel = has_texture && debug_view == DEBUG_SHADED ? texture(texImage, vs_out_tex).rgb : vec3(1.0);
    fs_out_col = output_color(vs_out_color * texel);
}
