// The last step of every fragment shader: the sheet's linear output, or
// sRGB encoding for the correct pipeline (textures then arrive decoded to
// linear by GL's sRGB texture formats). Keep in sync with linear_to_srgb()
// in src/lighting/lighting.cpp and the end of the CPU rasterizer.

#include "switches.glsl"

uniform float material_opacity;  // alpha for blending translucent surfaces

vec3 linear_to_srgb(vec3 c) {
    vec3 low = c * 12.92;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}

vec4 output_color(vec3 color) {
    color = clamp(color, 0.0, 1.0);  // what the 8-bit framebuffer would do anyway
    return vec4(srgb_output ? linear_to_srgb(color) : color, material_opacity);
}
