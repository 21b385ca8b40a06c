// Gouraud shading, fragment stage: interpolated colour times the texture,
// which is still sampled per fragment.
#version 330 core

in vec3 vs_out_color;
in vec2 vs_out_tex;

uniform sampler2D texImage;

out vec4 fs_out_col;

void main() {
    fs_out_col = vec4(vs_out_color, 1.0) * texture(texImage, vs_out_tex);
    fs_out_col.a = 1.0;
}
