// Lights animated on a circle (scene.hpp's LightAnimation): the motion of
// animate_lights, and the scene file's `animation` key (parse, defaults,
// errors, round trip). No GL needed.
#include "scene/scene.hpp"
#include "scene/scene_file.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

constexpr float kEps = 1e-4f;

TEST(LightAnimation, PointLightCirclesCounterClockwiseFromAbove) {
    Scene s;
    Light l;
    l.position = {4.0f, 9.0f, 1.0f};  // off the circle: snapped onto it at its angle
    s.lights.push_back(l);
    LightAnimation a;
    a.enabled = true;
    a.centre = {1.0f, 2.0f, 1.0f};
    a.radius = 2.0f;
    a.degrees_per_second = 90.0f;
    s.light_animations.push_back(a);

    animate_lights(s, 0.0f);
    EXPECT_NEAR(s.lights[0].position.x, 3.0f, kEps);  // +x of the centre, at the centre's height
    EXPECT_NEAR(s.lights[0].position.y, 2.0f, kEps);
    EXPECT_NEAR(s.lights[0].position.z, 1.0f, kEps);
    animate_lights(s, 1.0f);  // a quarter turn: from +x to -z
    EXPECT_NEAR(s.lights[0].position.x, 1.0f, kEps);
    EXPECT_NEAR(s.lights[0].position.z, -1.0f, kEps);
    for (int i = 0; i < 30; ++i) animate_lights(s, 0.1f);  // three more quarters: back at +x
    EXPECT_NEAR(s.lights[0].position.x, 3.0f, 1e-3f);
    EXPECT_NEAR(s.lights[0].position.z, 1.0f, 1e-3f);
}

TEST(LightAnimation, DirectionalLightTurnsAroundYKeepingElevation) {
    Scene s;
    Light l;
    l.type = LightType::Directional;
    l.direction = {1.0f, -1.0f, 0.0f};
    s.lights.push_back(l);
    LightAnimation a;
    a.enabled = true;
    a.degrees_per_second = 90.0f;
    s.light_animations.push_back(a);
    animate_lights(s, 1.0f);
    EXPECT_NEAR(s.lights[0].direction.x, 0.0f, kEps);
    EXPECT_NEAR(s.lights[0].direction.y, -1.0f, kEps);
    EXPECT_NEAR(s.lights[0].direction.z, -1.0f, kEps);
}

TEST(LightAnimation, DisabledOrMissingAnimationLeavesLightsAlone) {
    Scene s;
    s.lights.resize(2);
    s.lights[0].position = s.lights[1].position = {7.0f, 1.0f, 7.0f};
    s.light_animations.resize(1);  // light 1 has none; light 0's is off
    animate_lights(s, 5.0f);
    EXPECT_EQ(s.lights[0].position, glm::vec3(7.0f, 1.0f, 7.0f));
    EXPECT_EQ(s.lights[1].position, glm::vec3(7.0f, 1.0f, 7.0f));
}

TEST(LightAnimationFile, ParsesWithDefaultsAndOneAnimationPerLight) {
    SceneLoadResult r = parse_scene(R"({"lights": [{}, {"animation": {"radius": 5, "degrees_per_second": -30}}]})",
                                    "s.json", "");
    ASSERT_EQ(r.scene.light_animations.size(), 2u);
    EXPECT_FALSE(r.scene.light_animations[0].enabled);
    const LightAnimation& a = r.scene.light_animations[1];
    EXPECT_TRUE(a.enabled);  // present means animated
    EXPECT_EQ(a.centre, LightAnimation{}.centre);
    EXPECT_FLOAT_EQ(a.radius, 5.0f);
    EXPECT_FLOAT_EQ(a.degrees_per_second, -30.0f);
    EXPECT_TRUE(r.warnings.empty());
}

TEST(LightAnimationFile, BadValuesNameTheKey) {
    auto error_of = [](const std::string& text) {
        try {
            parse_scene(text, "s.json", "");
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error_of(R"({"lights": [{"animation": {"radius": 0}}]})"),
              "s.json: lights[0].animation.radius: expected a number > 0, got 0");
    EXPECT_EQ(error_of(R"({"lights": [{"animation": 3}]})"),
              "s.json: lights[0].animation: expected an object, got 3");
    EXPECT_NE(error_of(R"({"lights": [{"animation": {"enabled": "yes"}}]})").find("lights[0].animation.enabled"),
              std::string::npos);
    SceneLoadResult r = parse_scene(R"({"lights": [{"animation": {"speed": 3}}]})", "s.json", "");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("lights[0].animation"), std::string::npos);
}

TEST(LightAnimationFile, RoundTripsIncludingADisabledOneWithSettings) {
    Scene s;
    s.lights.resize(3);
    s.light_animations.resize(3);
    s.light_animations[1] = {true, {1.0f, 2.5f, -3.0f}, 0.75f, 12.5f};
    s.light_animations[2] = {false, {0.0f, 1.0f, 0.0f}, 4.0f, 45.0f};  // off, but its settings kept
    Scene back = parse_scene(scene_to_json(s), "s.json", "").scene;
    ASSERT_EQ(back.light_animations.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(back.light_animations[i] == s.light_animations[i]) << "light " << i;
    EXPECT_EQ(scene_to_json(back), scene_to_json(s));
    // A scene without animations writes no animation key at all.
    Scene plain;
    plain.lights.resize(1);
    EXPECT_EQ(scene_to_json(plain).find("animation"), std::string::npos);
}

}  // namespace
}  // namespace lightlab
