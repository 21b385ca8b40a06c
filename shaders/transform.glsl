// The sheet's vertex stage, shared by every shading mode: the product of the
// three transformations, the world matrix and its inverse transpose.
// The pitfall switches reproduce the classic mistakes for the lab's
// comparison (keep in sync with src/reference/rasterizer.cpp).

uniform mat4 MVP;      // proj * view * world
uniform mat4 world;
uniform mat4 worldIT;  // inverse transpose of world, computed with GLM on the CPU
uniform vec3 eye_world;
// pitfall_normal_with_world: world instead of its inverse transpose;
// pitfall_normal_w1: the homogeneous coordinate of the normal left at 1.
#include "switches.glsl"

vec3 normal_to_world(vec3 n) {
    mat4 m = pitfall_normal_with_world ? world : worldIT;
    return (m * vec4(n, pitfall_normal_w1 ? 1.0 : 0.0)).xyz;  // w = 0: a direction, not moved by translation
}
