#version 330 core
// Correct, a third way: vec3 arithmetic, a function per term, an early
// return for the gate.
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

vec3 to_light(vec3 p)
{
	return light_pos.w > 0.5 ? normalize(light_pos.xyz - p) : normalize(light_pos.xyz);
}

vec3 specular_term(vec3 n, vec3 l, vec3 p)
{
	if (dot(n, l) <= 0.0) return vec3(0.0);
	vec3 e = normalize(eye_pos - p);
	vec3 r = reflect(-l, n);
	return Ls.rgb * Ks.rgb * pow(clamp(dot(r, e), 0.0, 1.0), specular_power);
}

void main()
{
	vec3 n = normalize(vs_out_norm);
	vec3 l = to_light(vs_out_pos);
	vec3 ambient = La.rgb * Ka.rgb;
	vec3 diffuse = Ld.rgb * Kd.rgb * clamp(dot(l, n), 0.0, 1.0);
	vec3 lit = ambient + diffuse + specular_term(n, l, vs_out_pos);
	fs_out_col = vec4(lit * texture(texImage, vs_out_tex).rgb, 1.0);
}
