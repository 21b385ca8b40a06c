// The lab sheet's lighting equations on the CPU.
// Keep in sync with shaders/lighting.glsl: same names, same order, same gates.
#include "lighting/lighting.hpp"

#include <cmath>

namespace lightlab {

using glm::clamp;
using glm::dot;
using glm::normalize;
using glm::reflect;
using glm::vec3;

vec3 ambient_term(const vec3& ambient_light, const Material& material) {
    return ambient_light * material.ambient;  // component-wise, La * Ka
}

float range_window(float distance, float range) {
    if (!(range > 0.0f)) return 1.0f;  // unlimited
    float x = distance / range;
    float x2 = x * x;
    float w = clamp(1.0f - x2 * x2, 0.0f, 1.0f);
    return w * w;  // 0 at d >= range, with a zero slope there
}

LightContribution light_contribution(const Light& light, const Material& material,
                                     const vec3& position_world, const vec3& normal,
                                     const vec3& to_eye, TermSet terms,
                                     SpecularModel specular_model, Pitfalls pitfalls) {
    LightContribution c;
    if (light.type == LightType::Directional) {
        c.to_light = -normalize(light.direction);  // direction is where the light travels
        c.distance = 0.0f;
        c.attenuation = 1.0f;  // the Sun is not attenuated
    } else {
        vec3 d = light.position - position_world;
        c.distance = glm::length(d);
        c.to_light = d / c.distance;
        const vec3& k = light.attenuation;
        c.window = range_window(c.distance, light.range);
        c.attenuation = c.window / (k.x + k.y * c.distance + k.z * c.distance * c.distance);
    }
    if (terms == TermSet::A) return c;

    c.di = clamp(dot(c.to_light, normal), 0.0f, 1.0f);
    c.diffuse = light.diffuse * material.diffuse * c.di * c.attenuation;
    if (terms == TermSet::AD) return c;

    // The sheet's gate: where the light is behind the surface (di not
    // positive) an even exponent would still light it, so no specular there.
    if (c.di <= 0.0f && !pitfalls.specular_without_gate) return c;
    float cos_mirror;
    if (specular_model == SpecularModel::Blinn) {
        c.mirror = normalize(c.to_light + to_eye);  // h, the half vector
        cos_mirror = dot(normal, c.mirror);
    } else {
        c.mirror = reflect(-c.to_light, normal);  // r, the ideal mirror direction
        cos_mirror = dot(to_eye, c.mirror);
    }
    // pow(0, 0) is undefined in GLSL; shininess 0 means "no falloff": si = 1.
    c.si = material.shininess > 0.0f ? std::pow(clamp(cos_mirror, 0.0f, 1.0f), material.shininess)
                                     : 1.0f;
    c.specular = light.specular * material.specular * c.si * c.attenuation;
    return c;
}

vec3 shade(const LightingInputs& in, const Material& material, const vec3& position_world,
           const vec3& normal, const vec3& eye_world) {
    vec3 to_eye = normalize(eye_world - position_world);  // e: surface -> camera
    vec3 color = ambient_term(in.ambient_light, material);
    if (in.terms == TermSet::A) return color;
    for (const Light& light : in.lights) {
        if (!light.enabled) continue;
        LightContribution c = light_contribution(light, material, position_world, normal, to_eye,
                                                 in.terms, in.specular_model, in.pitfalls);
        color += c.diffuse + c.specular;
    }
    return color;
}

}  // namespace lightlab
