// Spinning objects and lights that follow them, posed at a time.
#include "scene/animation.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

using namespace lightlab;

namespace {

using lightlab::test::expect_near;

Scene saber() {
    Scene s;
    Object blade;
    blade.name = "blade";
    blade.transform.translate = {1, 0, 0};
    blade.transform.scale = {0.1f, 2.0f, 0.1f};
    blade.spin = {{0, 0, 1}, 90.0f};
    s.objects.push_back(blade);
    Light l;
    l.follow = "blade";
    l.position = {0, 0.5f, 0};  // half way up the blade, in its space
    s.lights.push_back(l);
    return s;
}

}  // namespace

TEST(Animation, StillSceneIsUnchanged) {
    Scene s = saber();
    s.objects[0].spin.degrees_per_second = 0;
    Scene p = posed(s, 10.0);
    EXPECT_FALSE(is_animated(s));
    expect_near(p.lights[0].position, {1, 1, 0});  // follows: local (0, 0.5, 0) scaled by 2, moved by 1
    EXPECT_TRUE(p.lights[0].follow.empty());
}

TEST(Animation, SpinTurnsTheObjectAndItsLight) {
    Scene s = saber();
    EXPECT_TRUE(is_animated(s));
    Scene p = posed(s, 1.0);  // 90 degrees about z
    glm::vec3 tip = glm::vec3(p.objects[0].transform.world() * glm::vec4(0, 1, 0, 1));
    expect_near(tip, {1 - 2, 0, 0});  // (0, 2) turned to (-2, 0), around (1, 0, 0)
    expect_near(p.lights[0].position, {0, 0, 0});
    EXPECT_EQ(p.objects[0].spin.degrees_per_second, 0.0f);  // folded into the rotation
    // world_at agrees with the folded transform.
    glm::mat4 a = world_at(s.objects[0], 1.0), b = p.objects[0].transform.world();
    for (int c = 0; c < 4; ++c) expect_near(glm::vec3(a[c]), glm::vec3(b[c]));
}

TEST(Animation, SpinComposesWithTheStaticRotation) {
    Scene s = saber();
    s.objects[0].transform.rotate_axis = {0, 1, 0};
    s.objects[0].transform.rotate_degrees = 90;
    glm::mat4 a = world_at(s.objects[0], 0.5), b = posed(s, 0.5).objects[0].transform.world();
    for (int c = 0; c < 4; ++c) expect_near(glm::vec3(a[c]), glm::vec3(b[c]));
}
