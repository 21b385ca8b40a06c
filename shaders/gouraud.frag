// Gouraud shading, fragment stage: interpolated colour times the texture,
// which is still sampled per fragment.
#version 330 core
#include "output.glsl"

in vec3 vs_out_color;
in vec2 vs_out_tex;

uniform sampler2D texImage;
uniform int debug_view;  // 0: shaded; else a false colour, shown untextured (lighting.glsl)

out vec4 fs_out_col;

void main() {
    vec4 texel = texture(texImage, vs_out_tex);
    if (debug_view != 0) texel = vec4(1.0);  // the false colour alone
    fs_out_col = output_color(vs_out_color * texel.rgb);
}
