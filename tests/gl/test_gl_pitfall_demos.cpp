// Every classic mistake is visible where it is shown (app/pitfall_visibility):
// on the default scene, normals by world and w = 1 change nothing (nothing
// in it is scaled non-uniformly) and are measured as not shown; each
// mistake's demonstration scene (scenes/demos/) shows it by a clear margin;
// w = 1 alone changes nothing even there (the true inverse transpose keeps
// the translation in its bottom row) and shows only beside world.
#include "app/pitfall_visibility.hpp"
#include "scene/scene_file.hpp"

#include "gl_test_support.hpp"

#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlPitfallDemos : public GlTest {};

Scene scene_at(const std::string& path) {
    Scene scene = load_scene_file(path).scene;
    sync_scene(scene);
    return scene;
}

ViewSettings with(const Scene& scene, const Pitfalls& pitfalls) {
    ViewSettings v = ViewSettings::from_scene(scene);
    v.pitfalls = pitfalls;
    return v;
}

PitfallShown only(const std::vector<PitfallShown>& shown) {
    EXPECT_EQ(shown.size(), 1u);
    return shown.empty() ? PitfallShown{} : shown.front();
}

}  // namespace

TEST_F(GlPitfallDemos, TheDefaultSceneDoesNotShowNormalsByWorld) {
    const Scene scene = scene_at(default_scene_path());
    Pitfalls p;
    p.normal_with_world = true;
    p.normal_w1 = true;
    const std::vector<PitfallShown> shown = measure_pitfalls(renderer(), scene, with(scene, p));
    ASSERT_EQ(shown.size(), 2u);
    for (const PitfallShown& s : shown) EXPECT_FALSE(s.visible) << s.name << ": " << s.pixels_over << " pixels, max " << s.max;
}

TEST_F(GlPitfallDemos, EachDemonstrationShowsItsMistakeByAClearMargin) {
    for (const char* name : {"normal_with_world", "no_renormalize", "specular_without_gate"}) {
        SCOPED_TRACE(name);
        const PitfallDemo demo = pitfall_demo(name);
        const Scene scene = scene_at(demo.scene_path);
        const PitfallShown s = only(measure_pitfalls(renderer(), scene, with(scene, demo.pitfalls)));
        EXPECT_EQ(s.name, name);
        // Ten times the threshold of "shown", and a mean over the whole image of at least 2 levels.
        EXPECT_GE(s.pixels_over, 10 * int(kVisibleFraction * kMeasureWidth * kMeasureHeight)) << s.pixels_over;
        EXPECT_GE(s.mean, 2.0) << s.mean;
        EXPECT_GE(s.max, 40) << s.max;
    }
}

TEST_F(GlPitfallDemos, NormalW1ShowsOnlyBesideWorld) {
    const PitfallDemo demo = pitfall_demo("normal_w1");
    EXPECT_TRUE(demo.pitfalls.normal_w1 && demo.pitfalls.normal_with_world);
    const Scene scene = scene_at(demo.scene_path);
    Pitfalls alone;
    alone.normal_w1 = true;
    EXPECT_FALSE(only(measure_pitfalls(renderer(), scene, with(scene, alone))).visible);
    // Beside world: the picture with both against the one with world only.
    ViewSettings world_only = with(scene, {});
    world_only.pitfalls.normal_with_world = true;
    ViewSettings both = world_only;
    both.pitfalls.normal_w1 = true;
    const Image a = render_view(renderer(), scene, world_only, kMeasureWidth, kMeasureHeight, 0);
    const Image b = render_view(renderer(), scene, both, kMeasureWidth, kMeasureHeight, 0);
    const DiffStats d = diff_images(a, b, {});
    EXPECT_GE(d.over(kVisibleLevels), 10 * int(kVisibleFraction * kMeasureWidth * kMeasureHeight)) << d.over(kVisibleLevels);
}

TEST_F(GlPitfallDemos, DemonstrationScenesAreShippedWithTheProgram) {
    for (const char* name : {"normal_with_world", "normal_w1", "no_renormalize", "specular_without_gate"})
        EXPECT_TRUE(std::filesystem::exists(pitfall_demo(name).scene_path)) << pitfall_demo(name).scene_path;
}
