// Flat shading, fragment stage: the triangle's one colour times the texture.
#version 330 core
#include "output.glsl"

flat in vec3 gs_out_color;
in vec2 gs_out_tex;

uniform sampler2D texImage;
uniform int debug_view;  // 0: shaded; else a false colour, shown untextured (lighting.glsl)

out vec4 fs_out_col;

void main() {
    vec4 texel = texture(texImage, gs_out_tex);
    if (debug_view != 0) texel = vec4(1.0);  // the false colour alone
    fs_out_col = output_color(gs_out_color * texel.rgb);
}
