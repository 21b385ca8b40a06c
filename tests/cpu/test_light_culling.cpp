// The maths of many lights without GL: a light's finite range
// (range_window, lighting/lighting.hpp), the "range" key of scene files, and
// the clustered culling (lighting/light_culling.hpp): every light that can reach
// a point is in that point's cluster list, lists ascend, unlimited lights
// are everywhere and disabled ones nowhere.
#include "lighting/light_culling.hpp"
#include "lighting/lighting.hpp"
#include "scene/scene.hpp"
#include "scene/scene_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace lightlab;

namespace {

bool in_list(const LightClusters& c, int cluster, std::uint32_t light) {
    std::uint32_t offset = c.lists()[2 * cluster], count = c.lists()[2 * cluster + 1];
    auto begin = c.indices().begin() + offset;
    return std::binary_search(begin, begin + count, light);
}

struct TestView {
    Camera camera;
    ClusterView view;
};

TestView make_view(int width, int height) {
    TestView t;
    t.camera.eye = {1.0f, 6.0f, 7.0f};
    t.camera.target = {0.0f, 0.0f, 0.0f};
    t.camera.near_plane = 0.1f;
    t.camera.far_plane = 60.0f;
    t.view.view = t.camera.view();
    t.view.projection = t.camera.projection(float(width) / float(height));
    t.view.near_plane = t.camera.near_plane;
    t.view.far_plane = t.camera.far_plane;
    t.view.width = width;
    t.view.height = height;
    return t;
}

}  // namespace

TEST(RangeWindow, IsOneAtTheLightAndExactlyZeroAtTheRange) {
    EXPECT_EQ(range_window(0.0f, 4.0f), 1.0f);
    EXPECT_EQ(range_window(4.0f, 4.0f), 0.0f);
    EXPECT_EQ(range_window(4.0001f, 4.0f), 0.0f);
    EXPECT_EQ(range_window(1000.0f, 4.0f), 0.0f);
    EXPECT_NEAR(range_window(2.0f, 4.0f), (1 - 0.0625f) * (1 - 0.0625f), 1e-6f);
    EXPECT_NEAR(range_window(3.2f, 4.0f), 0.5904f * 0.5904f, 1e-5f);  // 0.8 R: (1 - 0.8^4)^2
}

TEST(RangeWindow, FallsSmoothlyAndMonotonically) {
    float previous = 1.0f;
    for (int i = 1; i <= 1000; ++i) {
        float w = range_window(i * 0.003f, 3.0f);
        EXPECT_LE(w, previous);
        EXPECT_LT(previous - w, 0.01f) << "no jump at d = " << i * 0.003f;
        previous = w;
    }
    EXPECT_EQ(previous, 0.0f);
    // Zero slope at the range: the last step before it is tiny.
    EXPECT_LT(range_window(2.97f, 3.0f), 0.002f);
}

TEST(RangeWindow, UnlimitedWithoutARange) {
    EXPECT_EQ(range_window(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(range_window(1e6f, 0.0f), 1.0f);
}

TEST(RangeWindow, ScalesTheAttenuationAndEndsTheLight) {
    Light l;
    l.position = {0.0f, 2.0f, 0.0f};
    l.attenuation = {1.0f, 0.1f, 0.02f};
    Material m;
    const glm::vec3 n(0, 1, 0), e(0, 1, 0);
    LightContribution unlimited = light_contribution(l, m, {0, 0, 0}, n, e, TermSet::ADS, SpecularModel::Phong);
    l.range = 4.0f;
    LightContribution ranged = light_contribution(l, m, {0, 0, 0}, n, e, TermSet::ADS, SpecularModel::Phong);
    EXPECT_FLOAT_EQ(ranged.window, range_window(2.0f, 4.0f));
    EXPECT_NEAR(ranged.attenuation, unlimited.attenuation * ranged.window, 1e-6f);
    l.range = 2.0f;  // the point is exactly at the range
    LightContribution out = light_contribution(l, m, {0, 0, 0}, n, e, TermSet::ADS, SpecularModel::Phong);
    EXPECT_EQ(out.diffuse, glm::vec3(0.0f));
    EXPECT_EQ(out.specular, glm::vec3(0.0f));
}

TEST(RangeKey, ParsesRoundTripsAndRejectsBadValues) {
    Scene s = parse_scene(R"({"lights": [{"type": "point", "range": 3.5}, {"type": "point"}]})", "s.json", "").scene;
    EXPECT_EQ(s.lights[0].range, 3.5f);
    EXPECT_EQ(s.lights[1].range, 0.0f) << "absent: unlimited";
    Scene again = parse_scene(scene_to_json(s), "s.json", "").scene;
    EXPECT_EQ(again.lights[0].range, 3.5f);
    EXPECT_EQ(again.lights[1].range, 0.0f);
    for (const char* bad : {"0", "-1", "\"far\""}) {
        try {
            parse_scene(std::string(R"({"lights": [{"range": )") + bad + "}]}", "s.json", "");
            ADD_FAILURE() << bad << " accepted";
        } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("s.json: lights[0].range: expected a number > 0", 0), 0u)
                << e.what();
        }
    }
}

TEST(LightClusters, EveryLightThatReachesAPointIsInItsCluster) {
    const int W = 640, H = 360;
    TestView t = make_view(W, H);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Light> lights(300);
    for (Light& l : lights) {
        l.position = {8 * u(rng), 1.5f + 1.5f * u(rng), 8 * u(rng)};
        l.range = 1.5f + u(rng);
    }
    lights[5].position = t.camera.eye + glm::vec3(0.5f, 0, 0);  // the eye inside its sphere
    lights[5].range = 2.0f;
    LightClusters c(1024, 1 << 22);
    ASSERT_TRUE(c.build(lights, t.view));

    const glm::mat4 inv = glm::inverse(t.view.projection * t.view.view);
    int checked = 0, total_in_range = 0;
    std::uniform_real_distribution<float> px(0.0f, 1.0f);
    for (int k = 0; k < 20000; ++k) {
        // A random pixel centre and a random depth along its ray.
        glm::vec2 pixel(std::floor(px(rng) * W) + 0.5f, std::floor(px(rng) * H) + 0.5f);
        glm::vec2 ndc = pixel / glm::vec2(W, H) * 2.0f - 1.0f;
        glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
        glm::vec3 p0 = glm::vec3(a) / a.w, p1 = glm::vec3(b) / b.w;
        glm::vec3 p = glm::mix(p0, p1, std::pow(px(rng), 3.0f) * 0.3f);  // mostly near, where lights are
        float depth = -(t.view.view * glm::vec4(p, 1.0f)).z;
        int cluster = LightClusters::cluster_index(c.cluster_of(pixel, depth));
        for (std::uint32_t i = 0; i < lights.size(); ++i)
            if (glm::length(lights[i].position - p) < lights[i].range) {
                ++total_in_range;
                EXPECT_TRUE(in_list(c, cluster, i)) << "light " << i << " missing at pixel " << pixel.x << ","
                                                    << pixel.y << " depth " << depth;
            }
        ++checked;
    }
    EXPECT_GT(total_in_range, 1000) << "the sample must actually meet lights";
    // Culling culls: far fewer entries than lights x clusters.
    EXPECT_LT(c.index_count(), std::size_t(lights.size()) * LightClusters::kClusters / 20);
}

// build() runs the sphere-against-cluster test separated by axis (terms
// per slice and column or row); it must pick exactly the clusters the
// per-cluster test picks, every cluster of every light's box, and none
// outside the box. Lights near, far, at the screen's edges and around the
// eye, in two views.
TEST(LightClusters, SeparatedBuildPicksExactlyTheClustersThePerClusterTestPicks) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (auto [w, h] : {std::pair{640, 360}, std::pair{333, 517}}) {
        TestView t = make_view(w, h);
        std::vector<Light> lights(120);
        for (Light& l : lights) {
            l.position = {12 * u(rng), 2.0f + 2.0f * u(rng), 12 * u(rng)};
            l.range = 1.25f + u(rng);
        }
        lights[3].position = t.camera.eye;  // around the eye
        lights[4].type = LightType::Directional;
        lights[5].range = 0.0f;  // unlimited point light
        LightClusters c(1024, 1 << 23);
        ASSERT_TRUE(c.build(lights, t.view));
        std::size_t entries = 0, in_box = 0;
        for (std::uint32_t i = 0; i < lights.size(); ++i) {
            const LightClusters::Box& b = c.box(i);
            for (int z = 0; z < LightClusters::kSlices; ++z)
                for (int y = 0; y < LightClusters::kTilesY; ++y)
                    for (int x = 0; x < LightClusters::kTilesX; ++x) {
                        const int k = LightClusters::cluster_index({x, y, z});
                        const bool inside = x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1 && z >= b.z0 && z <= b.z1;
                        const bool expected = inside && c.touches(i, x, y, z);
                        in_box += inside;
                        entries += expected;
                        ASSERT_EQ(in_list(c, k, i), expected)
                            << "light " << i << " cluster " << x << "," << y << "," << z << " (" << w << "x" << h << ")";
                    }
        }
        EXPECT_EQ(entries, c.index_count());
        EXPECT_LT(entries, in_box) << "the sphere test must cull within the boxes";
    }
}

TEST(LightClusters, ListsAscendUnlimitedEverywhereDisabledNowhere) {
    TestView t = make_view(320, 180);
    std::vector<Light> lights(6);
    lights[0].position = {0, 1, 0};
    lights[0].range = 1.0f;
    lights[1].type = LightType::Directional;           // unlimited
    lights[2].position = {2, 1, 0};                    // no range: unlimited
    lights[3].position = {0, 1, 0};
    lights[3].range = 1.0f;
    lights[3].enabled = false;                         // in no list
    lights[4].position = {0, 1, 500};                  // behind the camera
    lights[4].range = 2.0f;
    lights[5].position = {1, 1, 0};
    lights[5].range = 1.0f;
    LightClusters c(1024, 1 << 22);
    ASSERT_TRUE(c.build(lights, t.view));
    for (int k = 0; k < LightClusters::kClusters; ++k) {
        EXPECT_TRUE(in_list(c, k, 1));
        EXPECT_TRUE(in_list(c, k, 2));
        EXPECT_FALSE(in_list(c, k, 3));
        EXPECT_FALSE(in_list(c, k, 4));
        std::uint32_t offset = c.lists()[2 * k], count = c.lists()[2 * k + 1];
        EXPECT_TRUE(std::is_sorted(c.indices().begin() + offset, c.indices().begin() + offset + count));
    }
    int with_light_0 = 0;
    for (int k = 0; k < LightClusters::kClusters; ++k) with_light_0 += in_list(c, k, 0);
    EXPECT_GT(with_light_0, 0);
    EXPECT_LT(with_light_0, LightClusters::kClusters / 10);
}

TEST(LightClusters, ClusterOfMirrorsTheShadersSlices) {
    TestView t = make_view(320, 180);
    LightClusters c(4, 1000);
    ASSERT_TRUE(c.build({}, t.view));
    EXPECT_EQ(c.cluster_of({0.5f, 0.5f}, 0.05f).slice, 0) << "before near: the first slice";
    EXPECT_EQ(c.cluster_of({0.5f, 0.5f}, 1000.0f).slice, LightClusters::kSlices - 1);
    EXPECT_EQ(c.cluster_of({319.5f, 179.5f}, 1.0f).tile_x, LightClusters::kTilesX - 1);
    EXPECT_EQ(c.cluster_of({319.5f, 179.5f}, 1.0f).tile_y, LightClusters::kTilesY - 1);
    // Exponential slices: the depth at the start of slice s is near * (far/near)^(s/S).
    float d = 0.1f * std::pow(600.0f, 10.5f / LightClusters::kSlices);
    EXPECT_EQ(c.cluster_of({0.5f, 0.5f}, d).slice, 10);
}

TEST(LightClusters, TooManyEntriesFailsSoTheRendererLoopsOverAll) {
    TestView t = make_view(320, 180);
    std::vector<Light> lights(3);
    for (Light& l : lights) l.type = LightType::Directional;  // each in every cluster
    LightClusters small(8, 2 * LightClusters::kClusters);
    EXPECT_FALSE(small.build(lights, t.view));
    LightClusters enough(8, 3 * LightClusters::kClusters);
    EXPECT_TRUE(enough.build(lights, t.view));
    EXPECT_EQ(enough.index_count(), std::size_t(3 * LightClusters::kClusters));
}
