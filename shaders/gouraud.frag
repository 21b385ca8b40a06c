// Gouraud shading, fragment stage: interpolated colour times the texture,
// which is still sampled per fragment.
#version 330 core
#include "output.glsl"

in vec3 vs_out_color;
in vec2 vs_out_tex;

uniform sampler2D texImage;

out vec4 fs_out_col;

void main() {
    fs_out_col = output_color(vs_out_color * texture(texImage, vs_out_tex).rgb);
}
