#version 330 core
// The shadow map as the window shows it (ShadowPass::image() in
// src/gpu/shadow_pass.cpp): every step-th depth texel of it, one per
// fragment, near white and far black. Read by drawing it into a colour
// target, since OpenGL ES (WebGL2) cannot glReadPixels a depth buffer.
uniform sampler2D depth_map;  // the depth texture, its compare mode off meanwhile
uniform int step_texels;      // map size / image size
out vec4 colour;

void main() {
    float d = texelFetch(depth_map, ivec2(gl_FragCoord.xy) * step_texels, 0).r;
    colour = vec4(vec3(1.0 - d), 1.0);
}
