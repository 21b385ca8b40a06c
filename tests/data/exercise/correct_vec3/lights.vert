#version 330 core
// Correct, a third way: vec3 arithmetic throughout, the normal's w written 0.0.
layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;

out vec3 vs_out_pos;
out vec3 vs_out_norm;
out vec2 vs_out_tex;

uniform mat4 MVP;
uniform mat4 world;
uniform mat4 worldIT;

void main()
{
	vec4 n = worldIT * vec4(vs_in_norm, 0.0);
	vs_out_norm = vec3(n.x, n.y, n.z);
	vs_out_pos = vec3(world * vec4(vs_in_pos, 1.0));
	vs_out_tex = vs_in_tex;
	gl_Position = MVP * vec4(vs_in_pos, 1.0);
}
