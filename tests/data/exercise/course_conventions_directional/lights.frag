// Correct, in the course's own conventions for a directional light: no
// #version line, uniform vec3 light_dir, the way the light travels (the
// exercise file's "light_dir": "from_light"), defaults, 0.0f literals.

in vec3 vs_out_pos;
in vec3 vs_out_normal;
in vec2 vs_out_tex0;

out vec4 fs_out_col;

uniform vec3 light_dir = vec3( -1, -1, -1 );
uniform vec3 eye_pos = vec3(0, 15, 15);

uniform vec4 La = vec4(0.1f, 0.1f, 0.1f, 1);
uniform vec4 Ld = vec4(0.6f, 0.6f, 0.6f, 1);
uniform vec4 Ls = vec4(1, 1, 1, 1);

uniform vec4 Ka = vec4(1, 1, 1, 0);
uniform vec4 Kd = vec4(0.75f, 0.25f, 0.125f, 1);
uniform vec4 Ks = vec4(0, 1, 0, 0);
uniform float specular_power = 32;
uniform sampler2D texImage;

void main()
{
	vec4 ambient = La * Ka;

	vec3 normal = normalize( vs_out_normal );
	vec3 toLight = normalize( -light_dir );
	float di = clamp( dot( toLight, normal), 0.0f, 1.0f );
	vec4 diffuse = Ld * Kd * di;

	vec4 specular = vec4(0);
	if ( di > 0.0f )
	{
		vec3 e = normalize( eye_pos - vs_out_pos );
		vec3 r = reflect( -toLight, normal );
		float si = pow( clamp( dot( e, r ), 0.0f, 1.0f ), specular_power );
		specular = Ls * Ks * si;
	}

	fs_out_col = (ambient + diffuse + specular) * texture(texImage, vs_out_tex0.st);
}
