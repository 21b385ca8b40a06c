// The lab sheet's lighting equations, shared by every shading mode.
// Keep in sync with src/lighting/lighting.cpp: same names, same order, same gates.
// Included (by the loader, src/gpu/shader_program.cpp) after the #version line.

#define LIGHT_POINT 0
#define LIGHT_DIRECTIONAL 1
#define MAX_LIGHTS 1024  // = Renderer::kMaxLights

#define TERMS_A 0
#define TERMS_AD 1
#define TERMS_ADS 2

#define SPECULAR_PHONG 0
#define SPECULAR_BLINN 1

// Packed by src/gpu/renderer.cpp: five vec4 per light, in a uniform block
// (up to 128 lights: 64 KiB) or a texture buffer (up to MAX_LIGHTS).
struct Light {
    vec4 position_type;      // xyz position (point), w type
    vec4 direction_enabled;  // xyz direction the light travels (directional), w 1 = on
    vec4 diffuse;            // Ld
    vec4 specular;           // Ls
    vec4 attenuation;        // c, l, q; w the range (0 = unlimited)
};

// Specialised variants (the renderer compiles them on first use, keyed by
// term set, specular model, light storage and, for a few lights, their
// count) fix these switches as constants: llvmpipe runs both sides of every
// branch, so a uniform switch costs as much as both of its cases, and a loop
// of uniform length costs more than the same loop unrolled.
#ifdef FIXED_LIGHT_COUNT
#define light_count FIXED_LIGHT_COUNT
#else
uniform int light_count;
#endif
#ifdef LIGHTS_IN_UNIFORM_BLOCK
layout(std140) uniform Lights {
    Light lights[128];  // = Renderer::kMaxUniformLights
};
Light light_at(int i) { return lights[i]; }
#else
uniform samplerBuffer light_data;
Light light_at(int i) {
    int t = 5 * i;
    return Light(texelFetch(light_data, t), texelFetch(light_data, t + 1), texelFetch(light_data, t + 2),
                 texelFetch(light_data, t + 3), texelFetch(light_data, t + 4));
}
#endif

uniform vec3 ambient_light;  // La, the scene's
#ifdef FIXED_TERMS
#define terms FIXED_TERMS
#define specular_model FIXED_SPECULAR_MODEL
#else
uniform int terms;
uniform int specular_model;
#endif
uniform bool pitfall_specular_without_gate;

uniform vec3 material_ambient;   // Ka
uniform vec3 material_diffuse;   // Kd
uniform vec3 material_specular;  // Ks
uniform float material_shininess;

vec3 ambient_term() {
    return ambient_light * material_ambient;  // component-wise, La * Ka
}

// A finite range as a smooth cut-off: exactly 0 at d >= range, 1 without
// a range. Keep in sync with range_window() in src/lighting/lighting.cpp.
float range_window(float distance, float range) {
    if (!(range > 0.0)) return 1.0;  // unlimited
    float x = distance / range;
    float x2 = x * x;
    float w = clamp(1.0 - x2 * x2, 0.0, 1.0);
    return w * w;
}

// One light's diffuse + specular at a surface point; n and to_eye unit.
vec3 light_contribution(Light light, vec3 position_world, vec3 n, vec3 to_eye) {
    vec3 to_light;
    float attenuation;
    if (int(light.position_type.w) == LIGHT_DIRECTIONAL) {
        to_light = -normalize(light.direction_enabled.xyz);  // direction is where the light travels
        attenuation = 1.0;  // the Sun is not attenuated
    } else {
        vec3 d = light.position_type.xyz - position_world;
        float distance = length(d);
        to_light = d / distance;
        vec3 k = light.attenuation.xyz;
        attenuation = range_window(distance, light.attenuation.w) / (k.x + k.y * distance + k.z * distance * distance);
    }
    if (terms == TERMS_A) return vec3(0.0);

    float di = clamp(dot(to_light, n), 0.0, 1.0);
    vec3 diffuse = light.diffuse.rgb * material_diffuse * di * attenuation;
    if (terms == TERMS_AD) return diffuse;

    // The sheet's gate: where the light is behind the surface (di not
    // positive) an even exponent would still light it, so no specular there.
    if (di <= 0.0 && !pitfall_specular_without_gate) return diffuse;
    float cos_mirror;
    if (specular_model == SPECULAR_BLINN) {
        vec3 h = normalize(to_light + to_eye);  // the half vector
        cos_mirror = dot(n, h);
    } else {
        vec3 r = reflect(-to_light, n);  // the ideal mirror direction
        cos_mirror = dot(to_eye, r);
    }
    // pow(0, 0) is undefined in GLSL; shininess 0 means "no falloff": si = 1.
    float si = material_shininess > 0.0 ? pow(clamp(cos_mirror, 0.0, 1.0), material_shininess) : 1.0;
    vec3 specular = light.specular.rgb * material_specular * si * attenuation;
    return diffuse + specular;
}

// ambient + sum over the enabled lights, before the texture.
vec3 shade(vec3 position_world, vec3 n, vec3 eye_world) {
    vec3 to_eye = normalize(eye_world - position_world);  // e: surface -> camera
    vec3 color = ambient_term();
    if (terms == TERMS_A) return color;
    for (int i = 0; i < light_count; ++i) {
        Light light = light_at(i);
        // An `if`, not `continue`: llvmpipe cannot unroll a loop with a continue.
        if (light.direction_enabled.w >= 0.5) color += light_contribution(light, position_world, n, to_eye);
    }
    return color;
}
