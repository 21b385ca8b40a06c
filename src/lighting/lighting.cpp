// The lab sheet's lighting equations on the CPU.
// Keep in sync with shaders/lighting.glsl: same names, same order, same gates.
#include "lighting/lighting.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab {

using glm::clamp;
using glm::dot;
using glm::normalize;
using glm::reflect;
using glm::vec3;

float spot_cone(const vec3& to_light, const vec3& direction, float inner_degrees, float outer_degrees) {
    float cos_inner = std::cos(glm::radians(inner_degrees));
    float cos_outer = std::cos(glm::radians(outer_degrees));
    float cos_angle = dot(-to_light, direction);  // how far off the spot's axis
    float t = clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);  // GLSL smoothstep
}

float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

vec3 linear_to_srgb(const vec3& c) { return {linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b)}; }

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
    if (light.type == LightType::Directional && pitfalls.light_w_ignored) {
        // The exercise's mistake: light_pos.xyz - vs_out_pos whatever w, so the
        // direction towards the Sun (the student's light_pos.xyz) is a point.
        c.to_light = normalize(-normalize(light.direction) - position_world);
    } else if (light.type == LightType::Point && pitfalls.light_always_directional) {
        c.to_light = normalize(light.position);  // the exercise's mistake: normalize(light_pos.xyz) whatever w
    } else if (light.type == LightType::Directional) {
        c.to_light = -normalize(light.direction);  // direction is where the light travels
        c.distance = 0.0f;
        c.attenuation = 1.0f;  // the Sun is not attenuated
    } else {  // point and spot
        vec3 d = light.position - position_world;
        c.distance = glm::length(d);
        c.to_light = d / c.distance;
        const vec3& k = light.attenuation;
        c.window = range_window(c.distance, light.range);
        c.attenuation = c.window / (k.x + k.y * c.distance + k.z * c.distance * c.distance);
        if (light.type == LightType::Spot) {
            c.cone = spot_cone(c.to_light, normalize(light.direction), light.inner_cone_degrees,
                               light.outer_cone_degrees);
            c.attenuation *= c.cone;
        }
    }
    if (pitfalls.to_light_reversed) c.to_light = -c.to_light;  // the exercise's mistake: light -> surface
    if (terms == TermSet::A) return c;

    c.di = pitfalls.diffuse_without_clamp ? dot(c.to_light, normal) : clamp(dot(c.to_light, normal), 0.0f, 1.0f);
    c.diffuse = light.diffuse * material.diffuse * c.di * c.attenuation;
    if (terms == TermSet::AD) return c;

    // The sheet's gate: where the light is behind the surface (di not
    // positive) an even exponent would still light it, so no specular there.
    if (c.di <= 0.0f && !pitfalls.specular_without_gate) return c;
    const vec3 e = pitfalls.eye_reversed ? -to_eye : to_eye;  // the exercise's mistake: eye -> surface
    float cos_mirror;
    if (specular_model != SpecularModel::Phong) {
        c.mirror = normalize(c.to_light + e);  // h, the half vector
        cos_mirror = dot(normal, c.mirror);
    } else {
        c.mirror = reflect(pitfalls.reflect_sign ? c.to_light : -c.to_light, normal);  // r, the ideal mirror direction
        cos_mirror = dot(e, c.mirror);
    }
    // pow(0, 0) is undefined in GLSL; shininess 0 means "no falloff": si = 1.
    c.si = material.shininess > 0.0f ? std::pow(clamp(cos_mirror, 0.0f, 1.0f), material.shininess)
                                     : 1.0f;
    // The exercise's mistake pow(dot(e, r), p) unclamped: GLSL leaves pow of
    // a negative base undefined. GPUs compute it as exp2(p * log2(x)), and
    // log2 of a negative number is NaN, so the specular term, and with it
    // the whole sum and fs_out_col, is NaN there; llvmpipe stores a NaN as 0
    // in the 8-bit framebuffer: the pixel is black (docs/exercise.md). The
    // reference says so with a NaN that the rasterizer writes as black, not
    // with std::pow's own answer for a negative base (a NaN too, but the
    // C library's choice, as is what lround makes of it).
    if (pitfalls.specular_without_clamp && cos_mirror < 0.0f && material.shininess > 0.0f)
        c.si = std::numeric_limits<float>::quiet_NaN();
    if (specular_model == SpecularModel::BlinnNormalized)  // energy-conserving Blinn-Phong
        c.si *= (material.shininess + 8.0f) / (8.0f * glm::pi<float>()) * c.di;
    c.specular = light.specular * material.specular * c.si * c.attenuation;
    return c;
}

vec3 shade(const LightingInputs& in, const Material& material, const vec3& position_world,
           const vec3& normal, const vec3& eye_world) {
    if (material.unlit) return material.emission;
    vec3 to_eye = normalize(eye_world - position_world);  // e: surface -> camera
    vec3 color = (in.kept.ambient ? ambient_term(in.ambient_light, material) : vec3(0.0f)) + material.emission;
    if (in.terms == TermSet::A) return color;
    for_each_in_shading_order(in.lights, in.shadow_light, [&](std::size_t i) {
        LightContribution c = light_contribution(in.lights[i], material, position_world, normal, to_eye,
                                                 in.terms, in.specular_model, in.pitfalls);
        if (!in.kept.diffuse) c.diffuse = vec3(0.0f);  // the exercise's terms not written yet
        if (!in.kept.specular) c.specular = vec3(0.0f);
        if (int(i) == in.shadow_light)
            color += (c.diffuse + c.specular) * in.shadow_visibility;
        else
            color += c.diffuse + c.specular;
    });
    return color;
}

vec3 shade_view(const LightingInputs& in, DebugView view, const Material& material, const vec3& position_world,
                const vec3& normal, const vec3& eye_world) {
    if (view == DebugView::Shaded) return shade(in, material, position_world, normal, eye_world);
    if (view == DebugView::Normal) return normal * 0.5f + 0.5f;  // [-1, 1] -> [0, 1]
    vec3 to_eye = normalize(eye_world - position_world);
    float strongest = 0.0f;  // several lights: the one that contributes the most of this factor
    for (const Light& light : in.lights) {
        if (!light.enabled) continue;
        LightContribution c = light_contribution(light, material, position_world, normal, to_eye, TermSet::ADS,
                                                 in.specular_model, in.pitfalls);
        strongest = std::max(strongest, view == DebugView::Di ? c.di : c.si);
    }
    return vec3(strongest);
}

}  // namespace lightlab
