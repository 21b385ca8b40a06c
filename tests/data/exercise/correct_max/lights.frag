#version 330 core
// Correct, written another way: max() instead of clamp(), r by hand, the
// point/directional choice folded into one expression, a ternary gate.
in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;
out vec4 fs_out_col;
uniform vec3 eye_pos;
uniform vec4 light_pos;
uniform vec4 La, Ld, Ls, Ka, Kd, Ks;
uniform float specular_power;
uniform sampler2D texImage;
void main() {
    vec3 n = normalize(vs_out_norm);
    vec3 l = normalize(light_pos.xyz - vs_out_pos * light_pos.w);
    float di = max(dot(l, n), 0.0);
    vec3 r = 2.0 * dot(n, l) * n - l;
    vec3 e = normalize(eye_pos - vs_out_pos);
    float si = di > 0.0 ? pow(max(dot(e, r), 0.0), specular_power) : 0.0;
    vec4 light = La * Ka + Ld * Kd * di + Ls * Ks * si;
    fs_out_col = light * texture(texImage, vs_out_tex);
}
