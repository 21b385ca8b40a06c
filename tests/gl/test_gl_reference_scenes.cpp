// The independent ray tracer's images (../shared/reference): LightLab must
// agree over each mask to a mean absolute difference (largest of R, G, B)
// below 1 level and a 99th percentile of at most 4 levels (the README there).
//
// Each scene is also traced by our own analytic tracer (analytic_trace.hpp),
// which our render must meet to the same tolerance. One shared image,
// blinn-ellipsoid-directional.png, does not show the right ellipsoid: its
// normals have the inverse transpose of the scale applied twice (n ~ p/S^2
// instead of p/S; docs/testing.md has the numbers). For it we check that
// diagnosis instead, so the test fails the day the image is fixed.
#include "analytic_trace.hpp"
#include "gl_test_support.hpp"

#include "scene/scene_file.hpp"

#include <cstdlib>
#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

std::string reference_dir() {
    if (const char* env = std::getenv("LIGHTLAB_REFERENCE_DIR"); env && *env) return env;
    return LIGHTLAB_REFERENCE_DIR;
}

bool has_known_defect(const std::string& name) { return name == "blinn-ellipsoid-directional"; }

struct Check {
    double mean;
    int p99;
};

Check check(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    DiffStats d = diff_images(a, b, mask);
    return {d.mean, d.p99};
}

class ReferenceScene : public GlTest, public ::testing::WithParamInterface<const char*> {};

}  // namespace

TEST_P(ReferenceScene, MatchesTheRayTracer) {
    std::string base = reference_dir() + "/" + GetParam();
    ASSERT_TRUE(std::filesystem::exists(base + ".json"))
        << base << ".json not found: the reference folder lies beside the checkout (../shared/reference), "
        << "or set LIGHTLAB_REFERENCE_DIR";
    Scene scene = load_scene_file(base + ".json").scene;
    Image expected = load_image(base + ".png");
    Image mask_image = load_image(base + ".mask.png");
    ASSERT_EQ(expected.width, 320);
    ASSERT_EQ(expected.height, 240);
    std::vector<std::uint8_t> mask(std::size_t(320) * 240);
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) mask[std::size_t(y) * 320 + x] = mask_image.at(x, y)[0] > 127;

    sync_scene(scene);
    Image actual = render_view(renderer(), scene, ViewSettings::from_scene(scene), 320, 240, 0);
    DiffStats d = diff_images(actual, expected, mask);
    RecordProperty("mean", std::to_string(d.mean));
    RecordProperty("p99", d.p99);
    std::printf("%s: %d pixels, mean %.3f, p99 %d, max %d\n", GetParam(), d.compared, d.mean, d.p99, d.max);
    EXPECT_GT(d.compared, 5000);

    Image analytic = analytic_trace(scene, 320, 240);
    Check ours_vs_analytic = check(actual, analytic, mask);
    EXPECT_LT(ours_vs_analytic.mean, 1.0) << "against our analytic trace";
    EXPECT_LE(ours_vs_analytic.p99, 4) << "against our analytic trace";

    if (!has_known_defect(GetParam())) {
        EXPECT_LT(d.mean, 1.0);
        EXPECT_LE(d.p99, 4);
    } else {
        Check reference_vs_right = check(expected, analytic, mask);
        Check reference_vs_doubled = check(expected, analytic_trace(scene, 320, 240, /*normal_passes=*/2), mask);
        std::printf("%s: reference vs right normals: mean %.3f; vs doubled inverse transpose: mean %.3f, p99 %d\n",
                    GetParam(), reference_vs_right.mean, reference_vs_doubled.mean, reference_vs_doubled.p99);
        EXPECT_GT(reference_vs_right.mean, 3.0) << "the reference now agrees with the right ellipsoid: "
                                                   "drop it from has_known_defect()";
        EXPECT_LT(reference_vs_doubled.mean, 1.0) << "the reference's defect is no longer the one diagnosed";
        EXPECT_LE(reference_vs_doubled.p99, 4);
    }
    if (HasFailure()) {
        write_failure_images(std::string("reference-") + GetParam(), actual, expected, mask);
        write_failure_images(std::string("analytic-") + GetParam(), actual, analytic, mask);
    }
}

INSTANTIATE_TEST_SUITE_P(RayTraced, ReferenceScene,
                         ::testing::Values("phong-sphere-point", "phong-plane-two-lights",
                                           "blinn-ellipsoid-directional"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                             std::string n = i.param;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });
