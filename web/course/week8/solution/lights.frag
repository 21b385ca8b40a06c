#version 330 core
// Correct, as the sheet writes it.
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

	vec3 normal = normalize(vs_out_norm);
	vec3 toLight;
	if (light_pos.w == 0.0)
		toLight = normalize(light_pos.xyz);
	else
		toLight = normalize(light_pos.xyz - vs_out_pos);
	float di = clamp(dot(toLight, normal), 0.0, 1.0);
	vec4 diffuse = Ld * Kd * di;

	vec4 specular = vec4(0);
	if (di > 0.0)
	{
		vec3 e = normalize(eye_pos - vs_out_pos);
		vec3 r = reflect(-toLight, normal);
		float si = pow(clamp(dot(e, r), 0.0, 1.0), specular_power);
		specular = Ls * Ks * si;
	}

	fs_out_col = (ambient + diffuse + specular) * texture(texImage, vs_out_tex);
}
