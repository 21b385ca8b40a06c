// The lab sheet's lighting equations, shared by every shading mode.
// Keep in sync with src/lighting/lighting.cpp: same names, same order, same gates.
// Included (by the loader, src/gpu/shader_program.cpp) after the #version line.
//
// The numbers shared with C++ are #defines the program builder puts after
// #version (shader_constant_defines() in src/gpu/program_variants.cpp):
// MAX_LIGHTS, MAX_UNIFORM_LIGHTS, CLUSTER_TILES_X/_Y, CLUSTER_SLICES, and the
// values of the C++ enums: LIGHT_POINT, LIGHT_DIRECTIONAL, LIGHT_SPOT
// (LightType), TERMS_A, TERMS_AD, TERMS_ADS (TermSet), SPECULAR_PHONG,
// SPECULAR_BLINN, SPECULAR_BLINN_NORMALIZED (SpecularModel), DEBUG_SHADED,
// DEBUG_DI, DEBUG_SI, DEBUG_NORMAL (DebugView, the false-colour views).
#ifndef MAX_LIGHTS
#error "MAX_LIGHTS and the other shared constants come from the program builder (src/gpu/program_variants.cpp)"
#endif

#define PI 3.14159265358979

// Packed by src/gpu/light_buffer.cpp: six vec4 per light, in a uniform block
// (up to MAX_UNIFORM_LIGHTS) or a texture buffer (up to MAX_LIGHTS).
struct Light {
    vec4 position_type;      // xyz position (point, spot), w type
    vec4 direction_enabled;  // xyz direction the light travels (directional, spot), w 1 = on
    vec4 diffuse;            // Ld
    vec4 specular;           // Ls
    vec4 attenuation;        // c, l, q; w the range (0 = unlimited)
    vec4 cone;               // spot: cos(inner angle), cos(outer angle)
};

#include "switches.glsl"

// The renderer packs the enabled lights in this order
// (for_each_in_shading_order() in src/lighting/lighting.hpp): the
// shadow-casting light, if any, in slot 0, then the point, spot and
// directional lights, each in scene order.
// light_ends.x, .y, .z, .w are where the shadow slot, the points, the spots
// and the directionals end. Each kind has its own loop, so a light runs only
// its own kind's code. The ends are a uniform: lights come and go without
// recompiling. For a few lights the renderer also compiles a program with
// the ends fixed, once the lights have stayed as they are for a moment:
// llvmpipe runs a loop of constant length unrolled, about twice as fast as
// the same loop to a uniform end (docs/performance.md). For more lights,
// which kinds are present is fixed instead: llvmpipe runs a loop's body at
// least once, so an empty loop costs as much as one light. With the ends
// fixed, each kind's loop is written out (FIXED_POINT_SLOTS(F) is F(1)
// F(2)...): SwiftShader, the browser's CPU WebGL, runs a loop to constant
// ends as a loop and reads the uniform block at a variable index, 1.5x
// the default scene's frame (docs/performance.md); the sums are the
// same, in the same order.
#ifdef FIXED_LIGHT_ENDS
#define light_ends ivec4(FIXED_LIGHT_ENDS)
#else
uniform ivec4 light_ends;
#endif
#ifdef FIXED_LIGHT_KINDS
#define has_point_lights FIXED_HAS_POINT_LIGHTS
#define has_spot_lights FIXED_HAS_SPOT_LIGHTS
#define has_directional_lights FIXED_HAS_DIRECTIONAL_LIGHTS
#define has_light_ranges FIXED_HAS_LIGHT_RANGES  // no light has a finite range: range_window() is 1
#else
#define has_point_lights true
#define has_spot_lights true
#define has_directional_lights true
#define has_light_ranges true
#endif
#ifdef LIGHTS_IN_UNIFORM_BLOCK
layout(std140) uniform Lights {
    Light lights[MAX_UNIFORM_LIGHTS];
};
Light light_at(int i) { return lights[i]; }
#else
// LIGHT_TEXELS RGBA32F texels a light: a texture buffer, or under ES a 2D
// texture of one light a row (gpu/texture_buffer.hpp).
#ifdef TEXTURE_BUFFERS
uniform samplerBuffer light_data;
vec4 light_texel(int i, int k) { return texelFetch(light_data, LIGHT_TEXELS * i + k); }
#else
uniform sampler2D light_data;
vec4 light_texel(int i, int k) { return texelFetch(light_data, ivec2(k, i), 0); }
#endif
Light light_at(int i) {
    return Light(light_texel(i, 0), light_texel(i, 1), light_texel(i, 2),
                 light_texel(i, 3), light_texel(i, 4), light_texel(i, 5));
}
#endif

uniform vec3 ambient_light;  // La, the scene's

uniform vec3 material_ambient;   // Ka
uniform vec3 material_diffuse;   // Kd
uniform vec3 material_specular;  // Ks
uniform float material_shininess;
uniform vec3 material_emission;  // added unlit

// The material at the point being shaded: the uniforms, varied by the
// lighting maps in Phong shading (phong_surface.glsl sets these; the other modes
// call surface_from_material()). Keep in sync with the lighting-maps step
// of rasterize() in src/reference/rasterizer.cpp.
vec3 surface_diffuse;   // Kd
vec3 surface_specular;  // Ks
vec3 surface_emission;

void surface_from_material() {
    surface_diffuse = material_diffuse;
    surface_specular = material_specular;
    surface_emission = material_emission;
}

// 1 inside the inner cone, 0 outside the outer, Hermite-smooth in between.
float spot_cone(vec3 to_light, vec3 direction, float cos_inner, float cos_outer) {
    float cos_angle = dot(-to_light, direction);  // how far off the spot's axis
    float t = clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);  // smoothstep, written out as the CPU twin has it
}

// A finite range as a smooth cut-off: exactly 0 at d >= range, 1 without
// a range. Keep in sync with range_window() in src/lighting/lighting.cpp.
float range_window(float distance, float range) {
    if (!has_light_ranges || !(range > 0.0)) return 1.0;  // unlimited
    float x = distance / range;
    float x2 = x * x;
    float w = clamp(1.0 - x2 * x2, 0.0, 1.0);
    return w * w;
}

vec3 ambient_term() {
    return ambient_light * material_ambient;  // component-wise, La * Ka
}

// One light's factors at a surface point, whatever the term set: the
// attenuation, di and si (the false-colour views show di and si alone).
struct LightFactors {
    float attenuation;
    float di;
    float si;
};

// `type` is LIGHT_*: a constant in shade()'s loops, so each loop keeps its
// own kind's code only.
LightFactors light_factors(Light light, int type, vec3 position_world, vec3 n, vec3 to_eye) {
    LightFactors f;
    vec3 to_light;
    if (type == LIGHT_DIRECTIONAL) {
        to_light = -normalize(light.direction_enabled.xyz);  // direction is where the light travels
        f.attenuation = 1.0;  // the Sun is not attenuated
    } else {  // point and spot
        vec3 d = light.position_type.xyz - position_world;
        float distance = length(d);
        to_light = d / distance;
        vec3 k = light.attenuation.xyz;
        f.attenuation = range_window(distance, light.attenuation.w) / (k.x + k.y * distance + k.z * distance * distance);
        if (type == LIGHT_SPOT)
            f.attenuation *= spot_cone(to_light, normalize(light.direction_enabled.xyz), light.cone.x, light.cone.y);
    }
    f.di = clamp(dot(to_light, n), 0.0, 1.0);
    f.si = 0.0;
    // The sheet's gate: where the light is behind the surface (di not
    // positive) an even exponent would still light it, so no specular there.
    if (f.di <= 0.0 && !pitfall_specular_without_gate) return f;
    float cos_mirror;
    if (specular_model != SPECULAR_PHONG) {
        vec3 h = normalize(to_light + to_eye);  // the half vector
        cos_mirror = dot(n, h);
    } else {
        vec3 r = reflect(-to_light, n);  // the ideal mirror direction
        cos_mirror = dot(to_eye, r);
    }
    // pow(0, 0) is undefined in GLSL; shininess 0 means "no falloff": si = 1.
    f.si = material_shininess > 0.0 ? pow(clamp(cos_mirror, 0.0, 1.0), material_shininess) : 1.0;
    if (specular_model == SPECULAR_BLINN_NORMALIZED)  // energy-conserving Blinn-Phong
        f.si *= (material_shininess + 8.0) / (8.0 * PI) * f.di;
    return f;
}

// One light's diffuse + specular at a surface point; n and to_eye unit.
vec3 light_contribution(Light light, int type, vec3 position_world, vec3 n, vec3 to_eye) {
    if (terms == TERMS_A) return vec3(0.0);
    LightFactors f = light_factors(light, type, position_world, n, to_eye);
    vec3 diffuse = light.diffuse.rgb * surface_diffuse * f.di * f.attenuation;
    if (terms == TERMS_AD) return diffuse;
    vec3 specular = light.specular.rgb * surface_specular * f.si * f.attenuation;
    return diffuse + specular;
}

// Shadows (src/scene/shadows.hpp): one light per view casts them through a
// depth map rendered from it; 3x3 percentage-closer filtering.
uniform mat4 shadow_matrix;           // world -> shadow map [0,1]^3
uniform sampler2DShadow shadow_map;
uniform float shadow_texel;           // 1 / shadow map size

// The nine taps written out, row by row as the CPU's loop takes them (a
// loop here cost SwiftShader a third of the frame: docs/performance.md).
#define SHADOW_TAP(x, y) texture(shadow_map, vec3(q.xy + vec2(x, y) * shadow_texel, q.z))
float shadow_visibility(vec3 position_world) {
    vec4 p = shadow_matrix * vec4(position_world, 1.0);
    vec3 q = p.xyz / p.w;
    if (any(lessThan(q, vec3(0.0))) || any(greaterThan(q, vec3(1.0)))) return 1.0;  // outside the map: lit
    // One sum, left to right: the loop's order of additions.
    float lit = SHADOW_TAP(-1.0, -1.0) + SHADOW_TAP(0.0, -1.0) + SHADOW_TAP(1.0, -1.0)
              + SHADOW_TAP(-1.0, 0.0) + SHADOW_TAP(0.0, 0.0) + SHADOW_TAP(1.0, 0.0)
              + SHADOW_TAP(-1.0, 1.0) + SHADOW_TAP(0.0, 1.0) + SHADOW_TAP(1.0, 1.0);
    return lit / 9.0;
}

// The shadow light's share (slot 0), if one casts shadows in this view.
vec3 shadowed_contribution(vec3 position_world, vec3 n, vec3 to_eye) {
    if (shadow_type < 0) return vec3(0.0);  // then light_ends.x is 0
    return light_contribution(light_at(0), shadow_type, position_world, n, to_eye) * shadow_visibility(position_world);
}

// Adds the spot and the directional lights, one by one in packed order (the
// CPU's order of additions), to `color`; the clustered pass uses it too.
#define ADD_SPOT_LIGHT(i) color += light_contribution(light_at(i), LIGHT_SPOT, position_world, n, to_eye);
#define ADD_DIRECTIONAL_LIGHT(i) color += light_contribution(light_at(i), LIGHT_DIRECTIONAL, position_world, n, to_eye);
#define ADD_POINT_LIGHT(i) color += light_contribution(light_at(i), LIGHT_POINT, position_world, n, to_eye);
void add_spot_and_directional(inout vec3 color, vec3 position_world, vec3 n, vec3 to_eye) {
#ifdef FIXED_LIGHT_ENDS
    FIXED_SPOT_SLOTS(ADD_SPOT_LIGHT)
    FIXED_DIRECTIONAL_SLOTS(ADD_DIRECTIONAL_LIGHT)
#else
    if (has_spot_lights)
        for (int i = light_ends.y; i < light_ends.z; ++i) ADD_SPOT_LIGHT(i)
    if (has_directional_lights)
        for (int i = light_ends.z; i < light_ends.w; ++i) ADD_DIRECTIONAL_LIGHT(i)
#endif
}

// ambient + emission + the sum over the enabled lights, before the texture,
// in the packed order (the CPU sums in the same order).
vec3 shade(vec3 position_world, vec3 n, vec3 eye_world) {
    if (material_unlit) return surface_emission;
    vec3 to_eye = normalize(eye_world - position_world);  // e: surface -> camera
    vec3 color = ambient_term() + surface_emission;
    if (terms == TERMS_A) return color;
    color += shadowed_contribution(position_world, n, to_eye);
#ifdef FIXED_LIGHT_ENDS
    FIXED_POINT_SLOTS(ADD_POINT_LIGHT)
#else
    if (has_point_lights)
        for (int i = light_ends.x; i < light_ends.y; ++i) ADD_POINT_LIGHT(i)
#endif
    add_spot_and_directional(color, position_world, n, to_eye);
    return color;
}

// What the view shows at one evaluation: shade(), or a false colour: the
// largest di (or si) over the enabled lights, all terms on, as grey; or the
// normal as n * 0.5 + 0.5. The fragment stages skip the texture when
// debug_view != DEBUG_SHADED. Keep in sync with shade_view() in
// src/lighting/lighting.cpp.
vec3 shade_view(vec3 position_world, vec3 n, vec3 eye_world) {
    if (debug_view == DEBUG_SHADED) return shade(position_world, n, eye_world);
    if (debug_view == DEBUG_NORMAL) return n * 0.5 + 0.5;
    vec3 to_eye = normalize(eye_world - position_world);
    float strongest = 0.0;
    for (int i = 0; i < light_ends.w; ++i) {  // every packed light is enabled
        Light light = light_at(i);
        LightFactors f = light_factors(light, int(light.position_type.w), position_world, n, to_eye);
        strongest = max(strongest, debug_view == DEBUG_DI ? f.di : f.si);
    }
    return vec3(strongest);
}
