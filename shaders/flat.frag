// Flat shading, fragment stage: the triangle's one colour times the texture.
#version 330 core

flat in vec3 gs_out_color;
in vec2 gs_out_tex;

uniform sampler2D texImage;

out vec4 fs_out_col;

void main() {
    fs_out_col = vec4(gs_out_color, 1.0) * texture(texImage, gs_out_tex);
    fs_out_col.a = 1.0;
}
