// Overlays (normals, wireframe, lights, probe arrows), vertex stage: world
// positions through the scene's camera, pulled a little towards the viewer
// so lines lying on a surface win the depth test against it (GL_LEQUAL).
// See src/gpu/overlay_renderer.cpp.
#version 330 core

layout(location = 0) in vec3 vs_in_pos;  // world space
layout(location = 1) in vec3 vs_in_col;

uniform mat4 view_proj;
uniform float depth_bias;  // in normalized device z

out vec3 vs_out_col;

void main() {
    gl_Position = view_proj * vec4(vs_in_pos, 1.0);
    gl_Position.z -= depth_bias * gl_Position.w;  // = depth_bias off in NDC after the divide
    vs_out_col = vs_in_col;
}
