// Flat shading, fragment stage: the triangle's one colour times the texture.
#version 330 core
#include "output.glsl"

flat in vec3 gs_out_color;
in vec2 gs_out_tex;

uniform sampler2D texImage;

out vec4 fs_out_col;

void main() {
    // debug_view (switches.glsl) 0: shaded; else a false colour, shown untextured.
    vec3 texel = has_texture && debug_view == DEBUG_SHADED ? texture(texImage, gs_out_tex).rgb : vec3(1.0);
    fs_out_col = output_color(gs_out_color * texel);
}
