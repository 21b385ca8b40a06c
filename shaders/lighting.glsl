// The lab sheet's lighting equations, shared by every shading mode.
// Keep in sync with src/lighting/lighting.cpp: same names, same order, same gates.
// Included (by the loader, src/gpu/shader_program.cpp) after the #version line.

#define LIGHT_POINT 0
#define LIGHT_DIRECTIONAL 1
#define LIGHT_SPOT 2
#define MAX_LIGHTS 128

#define TERMS_A 0
#define TERMS_AD 1
#define TERMS_ADS 2

#define SPECULAR_PHONG 0
#define SPECULAR_BLINN 1
#define SPECULAR_BLINN_NORMALIZED 2

#define PI 3.14159265358979

// std140: six vec4 per light (the renderer packs them, src/gpu/renderer.cpp).
struct Light {
    vec4 position_type;      // xyz position (point, spot), w type
    vec4 direction_enabled;  // xyz direction the light travels (directional, spot), w 1 = on
    vec4 diffuse;            // Ld
    vec4 specular;           // Ls
    vec4 attenuation;        // c, l, q
    vec4 cone;               // spot: cos(inner angle), cos(outer angle)
};

layout(std140) uniform Lights {
    Light lights[MAX_LIGHTS];
};
uniform int light_count;

uniform vec3 ambient_light;  // La, the scene's
uniform int terms;
uniform int specular_model;
uniform bool pitfall_specular_without_gate;

uniform vec3 material_ambient;   // Ka
uniform vec3 material_diffuse;   // Kd
uniform vec3 material_specular;  // Ks
uniform float material_shininess;
uniform vec3 material_emission;  // added unlit
uniform bool material_unlit;     // only the emission

// 1 inside the inner cone, 0 outside the outer, Hermite-smooth in between.
float spot_cone(vec3 to_light, vec3 direction, float cos_inner, float cos_outer) {
    float cos_angle = dot(-to_light, direction);  // how far off the spot's axis
    float t = clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);  // smoothstep, written out as the CPU twin has it
}

vec3 ambient_term() {
    return ambient_light * material_ambient;  // component-wise, La * Ka
}

// One light's diffuse + specular at a surface point; n and to_eye unit.
vec3 light_contribution(Light light, vec3 position_world, vec3 n, vec3 to_eye) {
    vec3 to_light;
    float attenuation;
    if (int(light.position_type.w) == LIGHT_DIRECTIONAL) {
        to_light = -normalize(light.direction_enabled.xyz);  // direction is where the light travels
        attenuation = 1.0;  // the Sun is not attenuated
    } else {  // point and spot
        vec3 d = light.position_type.xyz - position_world;
        float distance = length(d);
        to_light = d / distance;
        vec3 k = light.attenuation.xyz;
        attenuation = 1.0 / (k.x + k.y * distance + k.z * distance * distance);
        if (int(light.position_type.w) == LIGHT_SPOT)
            attenuation *= spot_cone(to_light, normalize(light.direction_enabled.xyz), light.cone.x, light.cone.y);
    }
    if (terms == TERMS_A) return vec3(0.0);

    float di = clamp(dot(to_light, n), 0.0, 1.0);
    vec3 diffuse = light.diffuse.rgb * material_diffuse * di * attenuation;
    if (terms == TERMS_AD) return diffuse;

    // The sheet's gate: where the light is behind the surface (di not
    // positive) an even exponent would still light it, so no specular there.
    if (di <= 0.0 && !pitfall_specular_without_gate) return diffuse;
    float cos_mirror;
    if (specular_model != SPECULAR_PHONG) {
        vec3 h = normalize(to_light + to_eye);  // the half vector
        cos_mirror = dot(n, h);
    } else {
        vec3 r = reflect(-to_light, n);  // the ideal mirror direction
        cos_mirror = dot(to_eye, r);
    }
    // pow(0, 0) is undefined in GLSL; shininess 0 means "no falloff": si = 1.
    float si = material_shininess > 0.0 ? pow(clamp(cos_mirror, 0.0, 1.0), material_shininess) : 1.0;
    if (specular_model == SPECULAR_BLINN_NORMALIZED)  // energy-conserving Blinn-Phong
        si *= (material_shininess + 8.0) / (8.0 * PI) * di;
    vec3 specular = light.specular.rgb * material_specular * si * attenuation;
    return diffuse + specular;
}

// ambient + sum over the enabled lights, before the texture.
vec3 shade(vec3 position_world, vec3 n, vec3 eye_world) {
    if (material_unlit) return material_emission;
    vec3 to_eye = normalize(eye_world - position_world);  // e: surface -> camera
    vec3 color = ambient_term() + material_emission;
    if (terms == TERMS_A) return color;
    for (int i = 0; i < light_count; ++i) {
        if (lights[i].direction_enabled.w < 0.5) continue;
        color += light_contribution(lights[i], position_world, n, to_eye);
    }
    return color;
}
