// The order surfaces are drawn in (scene/draw_order.hpp): opaque parts in
// scene order then translucent ones far to near for both renderers, and the
// GPU's front-to-back refinement of the opaque ones.
#include "scene/draw_order.hpp"

#include <gtest/gtest.h>

using namespace lightlab;

namespace {

// A ground plane (12 x 12) and two unit boxes, seen from (0, 4, 9) as the
// default scene: one box near the eye, one farther back.
Scene ground_and_boxes(std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>>& bounds,
                       std::vector<std::vector<glm::vec3>>& centres, std::vector<std::vector<float>>& opacity) {
    Scene s;
    s.camera.eye = {0.0f, 4.0f, 9.0f};
    s.objects.resize(3);
    s.objects[1].transform.translate = {0.0f, 0.5f, -3.0f};  // far box
    s.objects[2].transform.translate = {0.0f, 0.5f, 3.0f};   // near box
    bounds = {{{{-6.0f, 0.0f, -6.0f}, {6.0f, 0.0f, 6.0f}}},
              {{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}},
              {{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}}};
    centres = {{glm::vec3(0.0f)}, {glm::vec3(0.0f)}, {glm::vec3(0.0f)}};
    opacity = {{1.0f}, {1.0f}, {1.0f}};
    return s;
}

}  // namespace

TEST(DrawOrder, OpaquePartsNearestFirstTheGroundLast) {
    std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>> bounds;
    std::vector<std::vector<glm::vec3>> centres;
    std::vector<std::vector<float>> opacity;
    Scene s = ground_and_boxes(bounds, centres, opacity);
    std::vector<DrawItem> items;
    draw_order(s, centres, opacity, items);
    ASSERT_EQ(items.size(), 3u);
    EXPECT_EQ(items[0].object, 0u) << "the CPU reference's order: scene order";
    sort_opaque_front_to_back(s, bounds, items);
    EXPECT_EQ(items[0].object, 2u) << "the near box first";
    EXPECT_EQ(items[1].object, 1u);
    EXPECT_EQ(items[2].object, 0u) << "the ground, whose far corners are farthest, last";
}

TEST(DrawOrder, TranslucentPartsStayLastFarToNearAndTiesKeepSceneOrder) {
    std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>> bounds;
    std::vector<std::vector<glm::vec3>> centres;
    std::vector<std::vector<float>> opacity;
    Scene s = ground_and_boxes(bounds, centres, opacity);
    s.objects.push_back(s.objects[2]);  // a twin of the near box: a tie
    bounds.push_back(bounds[2]);
    centres.push_back(centres[2]);
    opacity.push_back({1.0f});
    opacity[1] = {0.5f};  // the far box translucent
    std::vector<DrawItem> items;
    draw_order(s, centres, opacity, items);
    sort_opaque_front_to_back(s, bounds, items);
    ASSERT_EQ(items.size(), 4u);
    EXPECT_EQ(items[0].object, 2u);
    EXPECT_EQ(items[1].object, 3u) << "equal distances: scene order";
    EXPECT_EQ(items[2].object, 0u);
    EXPECT_EQ(items[3].object, 1u);
    EXPECT_TRUE(items[3].translucent) << "translucent parts are not moved";
}
