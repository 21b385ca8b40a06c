// The lab sheet's lighting equations on the CPU: the reference every image
// test compares the GPU against, and the numbers the pixel probe shows.
// Mirrors shaders/lighting.glsl line by line: keep the two in sync.
#pragma once

#include <glm/glm.hpp>

#include <span>
#include <string>

namespace lightlab {

enum class LightType { Point, Directional, Spot };
enum class ShadingMode { Flat, Gouraud, Phong };
enum class TermSet { A, AD, ADS };  // the sheet's table columns
// Which of the three terms the sum keeps, each on its own: TermSet's
// columns add them in the sheet's order, this can also leave out one in the
// middle. The exercise checker's "terms" (a student who has not written a
// term yet, docs/exercise.md); the shaders have no twin: all three kept.
struct TermMask {
    bool ambient = true, diffuse = true, specular = true;
    bool operator==(const TermMask&) const = default;
};
// BlinnNormalized: Blinn-Phong scaled to conserve energy, (s + 8) / (8 pi)
// times the cosine at the light (docs/lab-maths.md has the mapping to
// three.js's convention).
enum class SpecularModel { Phong, Blinn, BlinnNormalized };
// What a view shows: the lit picture, or a false-colour view of one factor
// of the equation (the shaders' `debug_view` uniform has these values).
enum class DebugView { Shaded = 0, Di = 1, Si = 2, Normal = 3 };

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f, 5.0f, 0.0f};    // point and spot lights
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // directional and spot: the way the light travels
    glm::vec3 diffuse{1.0f};                 // Ld
    glm::vec3 specular{1.0f};                // Ls
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; // 1 / (c + l*d + q*d*d); point and spot lights
    float range = 0.0f;  // point and spot lights: no light at or beyond this distance; 0 = unlimited (range_window)
    float inner_cone_degrees = 15.0f;        // spot: full strength inside this half-angle
    float outer_cone_degrees = 25.0f;        // spot: nothing outside; smooth in between
    bool enabled = true;
    // Name of a scene object this light moves with (the lightsaber's blade):
    // `position` and `direction` are then in that object's space. Empty: world.
    std::string follow;
    bool cast_shadows = false;  // directional and spot lights: shadow mapping (one light per view)
};

struct Material {
    glm::vec3 ambient{1.0f};   // Ka
    glm::vec3 diffuse{1.0f};   // Kd
    glm::vec3 specular{1.0f};  // Ks
    float shininess = 20.0f;   // the specular power
    glm::vec3 emission{0.0f};  // light the surface gives off itself, added unlit
    bool unlit = false;        // only the emission: a glowing lightsaber blade, a light's gizmo
    float opacity = 1.0f;      // 1 opaque; below 1 blended over what is behind
};

// Opaque surfaces cast shadows, translucent ones none: the GPU's shadow map
// (gpu/shadow_pass.cpp) and the CPU's shadow rays (reference/shadow_rays.cpp).
inline bool casts_shadow(const Material& m) { return m.opacity >= 1.0f; }

// Deliberate mistakes the lab can switch on to show why the right way is right.
// Each has its twin in the shaders (transform.glsl, lighting.glsl,
// phong.frag, gouraud.vert) and in the CPU rasterizer.
struct Pitfalls {
    bool specular_without_gate = false;  // specular even where di <= 0
    bool normal_with_world = false;      // normals by `world`, not its inverse transpose
    bool normal_w1 = false;              // the normal's homogeneous coordinate left at 1
    bool no_renormalize = false;         // interpolated normals used without normalize()
    // The exercise checker's further mistakes (src/exercise/, docs/exercise.md):
    // the CPU reference only, no twin in the shaders.
    bool reflect_sign = false;           // r = reflect(l, n) instead of reflect(-l, n)
    bool to_light_reversed = false;      // l used from the light to the surface
    bool eye_reversed = false;           // e used from the eye to the surface
    bool diffuse_without_clamp = false;  // di = dot(l, n), not clamped to [0, 1]
    bool no_texture = false;             // the sum not multiplied by the texture (rasterizer)
    bool texture_added = false;          // the texture added to the sum instead of multiplying it (rasterizer)
    bool position_w0 = false;            // the world position with w = 0: world's translation lost (rasterizer)
    bool normal_in_model_space = false;  // the normal passed on as the mesh has it, not transformed (rasterizer)
    bool light_w_ignored = false;        // a directional light's light_pos.xyz (towards it) used as a position
    bool light_always_directional = false;  // a point light's light_pos.xyz used as the direction towards it
    // si = pow(dot(e, r), p) without the clamp: where dot(e, r) < 0 the
    // pixel is black (light_contribution() says why).
    bool specular_without_clamp = false;
};

// Everything a fragment (or vertex, or face) needs besides its own geometry.
struct LightingInputs {
    glm::vec3 ambient_light{0.2f};  // La, the scene's
    std::span<const Light> lights;
    TermSet terms = TermSet::ADS;
    SpecularModel specular_model = SpecularModel::Phong;
    Pitfalls pitfalls;
    TermMask kept{};  // within `terms`: shade() sums only these
    // The light whose diffuse and specular are scaled by `shadow_visibility`
    // (1 lit, 0 in shadow) at the point being shaded; -1: none. The caller
    // sets the visibility per evaluation (shadow map on the GPU, shadow rays
    // in the CPU reference).
    int shadow_light = -1;
    float shadow_visibility = 1.0f;
};

// One light's share at one surface point, with every intermediate value the
// probe displays.
struct LightContribution {
    glm::vec3 to_light{0.0f};    // unit, surface -> light
    float distance = 0.0f;       // to a point light; 0 for directional
    float attenuation = 1.0f;    // the factor applied to diffuse and specular (window and cone included)
    float window = 1.0f;         // range_window(distance, range); 1 without a range
    float cone = 1.0f;           // spot lights' cone factor, in [0, 1]; 1 for the others
    float di = 0.0f;             // clamp(dot(to_light, n), 0, 1)
    glm::vec3 mirror{0.0f};      // r (Phong) or h (Blinn)
    float si = 0.0f;             // pow(clamp(dot(e, r) or dot(n, h), 0, 1), shininess) (x norm. for
                                 // BlinnNormalized)
    glm::vec3 diffuse{0.0f};     // Ld * Kd * di * attenuation
    glm::vec3 specular{0.0f};    // Ls * Ks * si * attenuation
};

// The spot cone factor: smoothstep(cos(outer), cos(inner), dot(-to_light,
// direction)) -- 1 inside the inner cone, 0 outside the outer, Hermite-smooth
// in between. `direction` unit.
float spot_cone(const glm::vec3& to_light, const glm::vec3& direction, float inner_degrees, float outer_degrees);

// The sRGB transfer functions (IEC 61966-2-1), as GL applies them to sRGB
// textures; keep in sync with shaders/output.glsl.
float srgb_to_linear(float c);
float linear_to_srgb(float c);
glm::vec3 linear_to_srgb(const glm::vec3& c);

// A point light's finite range R as a smooth cut-off multiplied into the
// attenuation: (clamp(1 - (d/R)^4, 0, 1))^2. It is 1 at d = 0, falls off
// gently (0.88 at d = 0.5 R, 0.35 at 0.8 R) and reaches exactly 0 at d = R
// with a zero slope, so light culling (src/lighting/light_culling.hpp) can skip
// a light beyond its range without changing a single pixel. R = 0 means
// unlimited: the window is exactly 1. Keep in sync with range_window() in
// shaders/lighting.glsl.
float range_window(float distance, float range);

// The ambient term La * Ka.
glm::vec3 ambient_term(const glm::vec3& ambient_light, const Material& material);

// One light at a surface point. `normal` and `to_eye` must be unit vectors.
LightContribution light_contribution(const Light& light, const Material& material,
                                     const glm::vec3& position_world, const glm::vec3& normal,
                                     const glm::vec3& to_eye, TermSet terms,
                                     SpecularModel specular_model, Pitfalls pitfalls = {});

// The order in which lights are summed, here and on the GPU (the renderer
// packs the enabled lights so, src/gpu/light_buffer.cpp; shaders/lighting.glsl
// loops over each kind on its own): the shadow-casting light (if
// `shadow_light` >= 0 names an enabled light), then the point, the spot and
// the directional lights, each kind in scene order. Disabled lights are
// skipped. Calls f(index) for each. Summing in one order on both sides keeps
// the GPU's floats the CPU's.
template <class F>
void for_each_in_shading_order(std::span<const Light> lights, int shadow_light, F&& f) {
    const bool has_shadow =
        shadow_light >= 0 && std::size_t(shadow_light) < lights.size() && lights[std::size_t(shadow_light)].enabled;
    if (has_shadow) f(std::size_t(shadow_light));
    for (LightType type : {LightType::Point, LightType::Spot, LightType::Directional})
        for (std::size_t i = 0; i < lights.size(); ++i)
            if (lights[i].enabled && lights[i].type == type && !(has_shadow && int(i) == shadow_light)) f(i);
}

// ambient + sum over enabled lights of (diffuse + specular), unclamped and
// before the texture: the sheet's `(ambient + diffuse + specular)`, summed
// in the shading order above.
glm::vec3 shade(const LightingInputs& in, const Material& material, const glm::vec3& position_world,
                const glm::vec3& normal, const glm::vec3& eye_world);

// What one evaluation of the equation shows in `view`:
// - Shaded: shade().
// - Di, Si: grey, the largest di (or si) over the enabled lights, as
//   light_contribution() computes them with all three terms on (whatever
//   in.terms says), before attenuation and colours: the factor itself,
//   1 = white. No enabled light: black.
// - Normal: the normal as a colour, n * 0.5 + 0.5 (not clamped here).
// Mirrors shade_view() in shaders/lighting.glsl.
glm::vec3 shade_view(const LightingInputs& in, DebugView view, const Material& material,
                     const glm::vec3& position_world, const glm::vec3& normal, const glm::vec3& eye_world);

}  // namespace lightlab
