#version 330 core
// One mistake: lit_per_vertex (tests/gl/test_gl_exercise.cpp).
in vec2 vs_out_tex;
in vec4 vs_out_col;

out vec4 fs_out_col;

uniform sampler2D texImage;

void main()
{
	fs_out_col = vs_out_col * texture(texImage, vs_out_tex);
}
