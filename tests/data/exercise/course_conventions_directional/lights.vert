#version 130
// Correct, in the course's own conventions (as the course's public student
// repositories write it): no layout, the inputs bound by name by the
// course's C++, vs_in_normal and vs_in_tex0, vs_out_normal and vs_out_tex0.

in vec3 vs_in_pos;
in vec3 vs_in_normal;
in vec2 vs_in_tex0;

out vec3 vs_out_pos;
out vec3 vs_out_normal;
out vec2 vs_out_tex0;

uniform mat4 MVP;
uniform mat4 world;
uniform mat4 worldIT;

void main()
{
	gl_Position = MVP * vec4( vs_in_pos, 1 );

	vs_out_pos = (world * vec4(vs_in_pos, 1)).xyz;
	vs_out_normal = (worldIT * vec4(vs_in_normal, 0)).xyz;
	vs_out_tex0 = vs_in_tex0;
}
