#version 330 core
// The sheet in its order, up to the ambient term: no diffuse, specular or texture yet.
in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;

out vec4 fs_out_col;

uniform vec3 eye_pos;
uniform vec4 light_pos;
uniform vec4 La;
uniform vec4 Ld;
uniform vec4 Ls;
uniform vec4 Ka;
uniform vec4 Kd;
uniform vec4 Ks;
uniform float specular_power;
uniform sampler2D texImage;

void main()
{
	vec4 ambient = La * Ka;
	fs_out_col = ambient;
}
