// The reference scenes (tests/data/reference-scenes/): LightLab's render
// must agree with an exact trace of each scene over the pixels that count
// (away from silhouettes, not grazing) to a mean absolute difference
// (largest of R, G, B) below 1 level and a 99th percentile of at most 4
// levels. Why that much: the spheres are tessellated (192 x 96), so the
// normals interpolated across a facet differ from the true ones by a
// fraction of a degree; the highlight's steep falloff turns that into a
// level or two at a few pixels, never more (docs/testing.md).
//
// Two independent references:
// - our own analytic tracer (analytic_trace.hpp), always: it is in the
//   repository, so a plain clone checks itself;
// - the independent ray tracer's images in ../shared/reference (CI has the
//   folder beside the checkout; LIGHTLAB_REFERENCE_DIR overrides), the
//   same tolerance over their own masks. Without that folder those cases
//   are not run, and one skipped test says so.
#include "analytic_trace.hpp"
#include "gl_test_support.hpp"

#include "scene/scene_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace lightlab;
using namespace lightlab::test;

namespace {

constexpr int kWidth = 320, kHeight = 240;  // the shared images' size

std::string repo_scene(const std::string& name) {
    return std::string(LIGHTLAB_TEST_DATA) + "/reference-scenes/" + name + ".json";
}

std::string shared_dir() {
    if (const char* env = std::getenv("LIGHTLAB_REFERENCE_DIR"); env && *env) return env;
    return LIGHTLAB_REFERENCE_DIR;
}

bool have_shared() { return std::filesystem::is_directory(shared_dir()); }

// The shared folder's scenes (every NAME.json with its NAME.png), sorted.
std::vector<std::string> shared_scenes() {
    std::vector<std::string> names;
    std::error_code ec;
    if (!have_shared()) return names;
    for (const auto& e : std::filesystem::directory_iterator(shared_dir(), ec))
        if (e.path().extension() == ".json" && std::filesystem::exists(e.path().parent_path() / (e.path().stem().string() + ".png")))
            names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct CaseName {
    std::string operator()(const ::testing::TestParamInfo<std::string>& i) const {
        std::string n = i.param;
        for (char& c : n)
            if (c == '-') c = '_';
        return n;
    }
};

class ReferenceScene : public GlTest, public ::testing::WithParamInterface<std::string> {
protected:
    Image render(const Scene& scene) {
        sync_scene(scene);
        return render_view(renderer(), scene, ViewSettings::from_scene(scene), kWidth, kHeight, 0);
    }
};

class RayTracedImage : public ReferenceScene {};

}  // namespace

TEST_P(ReferenceScene, MatchesTheAnalyticTrace) {
    Scene scene = load_scene_file(repo_scene(GetParam())).scene;
    Image actual = render(scene);
    AnalyticTrace expected = analytic_trace(scene, kWidth, kHeight);
    DiffStats d = diff_images(actual, expected.image, expected.mask);
    std::printf("%s vs analytic trace: %d pixels, mean %.3f, p99 %d, max %d\n", GetParam().c_str(), d.compared,
                d.mean, d.p99, d.max);
    EXPECT_GT(d.compared, 5000);
    EXPECT_LT(d.mean, 1.0);
    EXPECT_LE(d.p99, 4);
    if (HasFailure()) write_failure_images("analytic-" + GetParam(), actual, expected.image, expected.mask);
}

INSTANTIATE_TEST_SUITE_P(InRepository, ReferenceScene,
                         ::testing::Values(std::string("phong-sphere-point"), std::string("phong-plane-two-lights"),
                                           std::string("blinn-ellipsoid-directional")),
                         CaseName());

// Once, whether the independent images were checked at all; and where they
// are, that the repository's copies of their scenes are the same files.
TEST(RayTracedReference, FolderIsPresent) {
    if (!have_shared())
        GTEST_SKIP() << "the independent ray tracer's images were not checked: " << shared_dir()
                     << " does not exist (a plain clone has no ../shared; CI has it, or set LIGHTLAB_REFERENCE_DIR). "
                     << "The scenes were checked against the in-repository analytic trace.";
    std::vector<std::string> names = shared_scenes();
    EXPECT_GE(names.size(), 3u);
    for (const std::string& n : names) {
        if (!std::filesystem::exists(repo_scene(n))) continue;  // a scene added there: the shared cases check it
        EXPECT_EQ(read_text(repo_scene(n)), read_text(shared_dir() + "/" + n + ".json"))
            << "tests/data/reference-scenes/" << n << ".json differs from the shared scene: copy it again";
    }
}

TEST_P(RayTracedImage, MatchesTheRayTracer) {
    std::string base = shared_dir() + "/" + GetParam();
    Scene scene = load_scene_file(base + ".json").scene;
    Image expected = load_image(base + ".png");
    Image mask_image = load_image(base + ".mask.png");
    ASSERT_EQ(expected.width, kWidth);
    ASSERT_EQ(expected.height, kHeight);
    ASSERT_EQ(mask_image.width, kWidth);
    ASSERT_EQ(mask_image.height, kHeight);
    std::vector<std::uint8_t> mask(std::size_t(kWidth) * kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) mask[std::size_t(y) * kWidth + x] = mask_image.at(x, y)[0] > 127;

    Image actual = render(scene);
    DiffStats d = diff_images(actual, expected, mask);
    RecordProperty("mean", std::to_string(d.mean));
    RecordProperty("p99", d.p99);
    std::printf("%s vs ray tracer: %d pixels, mean %.3f, p99 %d, max %d\n", GetParam().c_str(), d.compared, d.mean,
                d.p99, d.max);
    EXPECT_GT(d.compared, 5000);
    EXPECT_LT(d.mean, 1.0);
    EXPECT_LE(d.p99, 4);
    if (HasFailure()) write_failure_images("reference-" + GetParam(), actual, expected, mask);
}

// Empty on a plain clone (RayTracedReference.FolderIsPresent says so).
INSTANTIATE_TEST_SUITE_P(Shared, RayTracedImage, ::testing::ValuesIn(shared_scenes()), CaseName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RayTracedImage);
