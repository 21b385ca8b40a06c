// Shadow map pass, vertex stage: positions into the light's clip space.
#version 330 core

layout(location = 0) in vec3 vs_in_pos;

uniform mat4 light_MVP;  // the light's projection * view * world

void main() {
    gl_Position = light_MVP * vec4(vs_in_pos, 1.0);
}
