#version 330 core
// One triangle that covers the viewport, from gl_VertexID alone (no vertex
// buffer). Drawn with layer_composite.frag (the scissor box limits it to a
// cached layer's rectangles: src/gpu/layer_cache.hpp) and with
// shadow_map_view.frag (src/gpu/shadow_pass.cpp).
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0) (2,0) (0,2)
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
