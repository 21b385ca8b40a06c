// The lab's equations on known values: every term, both light types, both
// specular models, attenuation and the di > 0 gate.
#include "lighting/lighting.hpp"

#include <glm/gtc/constants.hpp>
#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace lightlab;
using glm::vec3;

namespace {

constexpr float kEps = 1e-5f;

void expect_vec3(const vec3& a, const vec3& b, float eps = kEps) { lightlab::test::expect_near(a, b, eps); }

Material test_material() {
    Material m;
    m.ambient = {0.4f, 0.3f, 0.2f};
    m.diffuse = {0.7f, 0.45f, 0.25f};
    m.specular = {0.3f, 0.8f, 0.3f};
    m.shininess = 10.0f;
    return m;
}

Light point_at(vec3 p) {
    Light l;
    l.type = LightType::Point;
    l.position = p;
    return l;
}

}  // namespace

TEST(Lighting, AmbientIsLaTimesKa) {
    expect_vec3(ambient_term({0.2f, 0.5f, 1.0f}, test_material()), {0.08f, 0.15f, 0.2f});
}

TEST(Lighting, DiffuseIsLdKdCosine) {
    Material m = test_material();
    Light l = point_at({0, 2, 0});  // straight above: di = 1
    auto c = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, TermSet::AD, SpecularModel::Phong);
    EXPECT_NEAR(c.di, 1.0f, kEps);
    expect_vec3(c.diffuse, m.diffuse);
    expect_vec3(c.specular, vec3(0));  // AD: no specular

    l.position = {2, 2, 0};  // 45 degrees: di = cos 45
    c = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, TermSet::AD, SpecularModel::Phong);
    EXPECT_NEAR(c.di, std::sqrt(0.5f), kEps);
    expect_vec3(c.to_light, glm::normalize(vec3(1, 1, 0)));
}

TEST(Lighting, DiffuseClampsNegativeCosineToZero) {
    Light l = point_at({0, -2, 0});  // below the surface
    auto c = light_contribution(l, test_material(), {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, TermSet::ADS,
                                SpecularModel::Phong);
    EXPECT_EQ(c.di, 0.0f);
    expect_vec3(c.diffuse, vec3(0));
}

TEST(Lighting, PhongSpecularAtMirrorDirectionIsFull) {
    Material m = test_material();
    Light l = point_at({-1, 1, 0});
    vec3 to_eye = glm::normalize(vec3(1, 1, 0));  // exactly the mirror of to_light
    auto c = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::Phong);
    EXPECT_NEAR(c.si, 1.0f, kEps);
    expect_vec3(c.mirror, to_eye);  // r = reflect(-to_light, n)
    expect_vec3(c.specular, l.specular * m.specular);
}

TEST(Lighting, PhongSpecularFallsOffAsCosinePower) {
    Material m = test_material();
    Light l = point_at({0, 1, 0});  // r = n = +y
    vec3 to_eye = glm::normalize(vec3(1, 2, 0));
    auto c = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::Phong);
    EXPECT_NEAR(c.si, std::pow(2.0f / std::sqrt(5.0f), 10.0f), 1e-5f);
}

TEST(Lighting, BlinnUsesHalfVector) {
    Material m = test_material();
    Light l = point_at({0, 1, 0});
    vec3 to_eye = glm::normalize(vec3(1, 1, 0));
    auto c = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::Blinn);
    vec3 h = glm::normalize(vec3(0, 1, 0) + to_eye);
    expect_vec3(c.mirror, h);
    EXPECT_NEAR(c.si, std::pow(h.y, 10.0f), 1e-5f);
}

TEST(Lighting, NoSpecularWhereLightIsBehindSurface) {
    // Light and eye both below a surface facing up: r = reflect(-to_light, n)
    // points straight at the eye, so without the sheet's gate si would be 1.
    Material m = test_material();
    Light below = point_at({0, -1, 0});
    vec3 to_eye{0, -1, 0};
    auto gated = light_contribution(below, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::Phong);
    EXPECT_EQ(gated.di, 0.0f);
    EXPECT_EQ(gated.si, 0.0f);
    expect_vec3(gated.specular, vec3(0));
    Pitfalls p;
    p.specular_without_gate = true;
    auto ungated = light_contribution(below, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::Phong, p);
    EXPECT_NEAR(ungated.si, 1.0f, kEps);
}

TEST(Lighting, DirectionalLightUsesNegatedDirectionAndNoAttenuation) {
    Light l;
    l.type = LightType::Directional;
    l.direction = {0, -3, 0};  // travels down
    l.attenuation = {5, 5, 5};  // ignored for directional lights
    auto c = light_contribution(l, test_material(), {100, 0, 100}, {0, 1, 0}, {0, 1, 0}, TermSet::AD,
                                SpecularModel::Phong);
    expect_vec3(c.to_light, {0, 1, 0});
    EXPECT_EQ(c.attenuation, 1.0f);
    EXPECT_NEAR(c.di, 1.0f, kEps);
}

TEST(Lighting, PointAttenuationIsInverseQuadratic) {
    Light l = point_at({0, 4, 0});
    l.attenuation = {1.0f, 0.5f, 0.25f};
    auto c = light_contribution(l, test_material(), {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, TermSet::ADS,
                                SpecularModel::Phong);
    EXPECT_NEAR(c.distance, 4.0f, kEps);
    EXPECT_NEAR(c.attenuation, 1.0f / (1.0f + 0.5f * 4 + 0.25f * 16), kEps);
    expect_vec3(c.diffuse, l.diffuse * test_material().diffuse * c.attenuation);
    expect_vec3(c.specular, l.specular * test_material().specular * c.si * c.attenuation);
}

TEST(Lighting, ShadeSumsAmbientAndEveryEnabledLight) {
    Material m = test_material();
    Light a = point_at({0, 2, 0});
    Light b;
    b.type = LightType::Directional;
    b.direction = {0, -1, 0};
    b.diffuse = vec3(0.5f);
    Light off = point_at({0, 1, 0});
    off.enabled = false;
    Light lights[] = {a, b, off};
    LightingInputs in;
    in.ambient_light = vec3(0.2f);
    in.lights = lights;
    in.terms = TermSet::AD;
    vec3 color = shade(in, m, {0, 0, 0}, {0, 1, 0}, {0, 5, 0});
    expect_vec3(color, vec3(0.2f) * m.ambient + m.diffuse * 1.0f + vec3(0.5f) * m.diffuse);
}

TEST(Lighting, TermSetAIsAmbientOnly) {
    Light lights[] = {point_at({0, 2, 0})};
    LightingInputs in;
    in.ambient_light = vec3(0.3f);
    in.lights = lights;
    in.terms = TermSet::A;
    expect_vec3(shade(in, test_material(), {0, 0, 0}, {0, 1, 0}, {0, 5, 0}), vec3(0.3f) * test_material().ambient);
}

TEST(Lighting, ShininessZeroMeansNoFalloff) {
    Material m = test_material();
    m.shininess = 0.0f;
    auto c = light_contribution(point_at({0, 1, 0}), m, {0, 0, 0}, {0, 1, 0}, glm::normalize(vec3(1, 0.1f, 0)),
                                TermSet::ADS, SpecularModel::Phong);
    EXPECT_EQ(c.si, 1.0f);
}

TEST(Lighting, SpotConeIsFullInsideZeroOutsideSmoothBetween) {
    vec3 down{0, -1, 0};
    auto at = [&](float degrees) {
        float a = glm::radians(degrees);
        vec3 to_light = -vec3(std::sin(a), -std::cos(a), 0);  // surface -> light, `degrees` off the axis
        return spot_cone(to_light, down, 15.0f, 30.0f);
    };
    EXPECT_NEAR(at(0), 1.0f, kEps);
    EXPECT_NEAR(at(14.9f), 1.0f, kEps);
    EXPECT_NEAR(at(30.1f), 0.0f, kEps);
    EXPECT_NEAR(at(60), 0.0f, kEps);
    float mid = at(22.5f);
    EXPECT_GT(mid, 0.3f);
    EXPECT_LT(mid, 0.7f);
    for (float d = 15; d < 30; d += 0.5f) EXPECT_GE(at(d), at(d + 0.5f));
}

TEST(Lighting, SpotLightAttenuatesLikeAPointLightTimesTheCone) {
    Light l = point_at({0, 2, 0});
    l.type = LightType::Spot;
    l.direction = {0, -1, 0};
    l.attenuation = {1, 0.5f, 0};
    auto c = light_contribution(l, test_material(), {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, TermSet::AD, SpecularModel::Phong);
    EXPECT_NEAR(c.cone, 1.0f, kEps);
    EXPECT_NEAR(c.attenuation, 1.0f / (1 + 0.5f * 2), kEps);
    auto off = light_contribution(l, test_material(), {3, 0, 0}, {0, 1, 0}, {0, 1, 0}, TermSet::AD, SpecularModel::Phong);
    EXPECT_EQ(off.cone, 0.0f);  // 56 degrees off the axis, outside 25
    expect_vec3(off.diffuse, vec3(0));
}

TEST(Lighting, NormalizedBlinnScalesByEnergyFactorAndCosine) {
    Material m = test_material();
    m.shininess = 32.0f;
    Light l = point_at({1, 1, 0});
    vec3 to_eye = glm::normalize(vec3(0, 1, 0.3f));
    auto plain = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::Blinn);
    auto norm = light_contribution(l, m, {0, 0, 0}, {0, 1, 0}, to_eye, TermSet::ADS, SpecularModel::BlinnNormalized);
    EXPECT_NEAR(norm.si, plain.si * (32.0f + 8.0f) / (8.0f * glm::pi<float>()) * plain.di, 1e-6f);
}

// The order both sides sum in (the renderer packs lights so): the shadow
// light, then points, spots and directionals, each in scene order; lights
// that are off are not visited.
TEST(Lighting, ShadingOrderIsShadowLightThenPointsSpotsDirectionals) {
    std::vector<Light> lights(7);
    const LightType types[] = {LightType::Directional, LightType::Point, LightType::Spot, LightType::Point,
                               LightType::Directional, LightType::Spot, LightType::Point};
    for (std::size_t i = 0; i < lights.size(); ++i) lights[i].type = types[i];
    lights[3].enabled = false;
    std::vector<std::size_t> order;
    for_each_in_shading_order(lights, 5, [&](std::size_t i) { order.push_back(i); });
    EXPECT_EQ(order, (std::vector<std::size_t>{5, 1, 6, 2, 0, 4}));
    order.clear();
    for_each_in_shading_order(lights, -1, [&](std::size_t i) { order.push_back(i); });
    EXPECT_EQ(order, (std::vector<std::size_t>{1, 6, 2, 5, 0, 4}));
    order.clear();
    lights[5].enabled = false;  // a shadow light that is off is no shadow light
    for_each_in_shading_order(lights, 5, [&](std::size_t i) { order.push_back(i); });
    EXPECT_EQ(order, (std::vector<std::size_t>{1, 6, 2, 0, 4}));
}
