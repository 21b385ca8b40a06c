#version 330 core
// Correct, written another way: mat3 of worldIT (w = 0 in effect), the normal
// normalized here as well as in the fragment shader.
layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;
out vec3 vs_out_pos;
out vec3 vs_out_norm;
out vec2 vs_out_tex;
uniform mat4 MVP, world, worldIT;
void main() {
    vec4 p = world * vec4(vs_in_pos, 1.0);
    vs_out_pos = p.xyz / p.w;
    vs_out_norm = normalize(mat3(worldIT) * vs_in_norm);
    vs_out_tex = vs_in_tex;
    gl_Position = MVP * vec4(vs_in_pos, 1.0);
}
