#version 330 core
// One mistake: lit_per_vertex (tests/gl/test_gl_exercise.cpp).
layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;

out vec2 vs_out_tex;
out vec4 vs_out_col;

uniform mat4 MVP;
uniform mat4 world;
uniform mat4 worldIT;

uniform vec3 eye_pos;
uniform vec4 light_pos;
uniform vec4 La;
uniform vec4 Ld;
uniform vec4 Ls;
uniform vec4 Ka;
uniform vec4 Kd;
uniform vec4 Ks;
uniform float specular_power;

void main()
{
	gl_Position = MVP * vec4(vs_in_pos, 1);
	vec3 position = (world * vec4(vs_in_pos, 1)).xyz;
	vec3 n = (worldIT * vec4(vs_in_norm, 0)).xyz;
	vs_out_tex = vs_in_tex;

	vec4 ambient = La * Ka;

	vec3 normal = normalize(n);
	vec3 toLight;
	if (light_pos.w == 0.0)
		toLight = normalize(light_pos.xyz);
	else
		toLight = normalize(light_pos.xyz - position);
	float di = clamp(dot(toLight, normal), 0.0, 1.0);
	vec4 diffuse = Ld * Kd * di;

	vec4 specular = vec4(0);
	if (di > 0.0)
	{
		vec3 e = normalize(eye_pos - position);
		vec3 r = reflect(-toLight, normal);
		float si = pow(clamp(dot(e, r), 0.0, 1.0), specular_power);
		specular = Ls * Ks * si;
	}

	vs_out_col = ambient + diffuse + specular;
}
