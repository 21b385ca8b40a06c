#version 330 core
// Never finishes: the loops' conditions depend on a uniform and never fail.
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
	// llvmpipe ends any loop after 65535 iterations in all (its gallivm
	// loop limiter), which a fast machine ran through within the check's
	// 5 s; a fixed inner loop (unrolled, not limited) makes each of them
	// 32 times dearer, so no machine finishes it in time.
	for (float k = 0.0; k < specular_power + 1.0; k *= 1.0)
		for (int j = 0; j < 32; ++j)
			ambient += vec4(0.000001) * sin(k + float(j) + vs_out_pos.x);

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
