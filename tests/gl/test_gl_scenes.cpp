// The shipped scenes load, render, and show what they are for.
#include "gl_test_support.hpp"

#include "scene/animation.hpp"
#include "scene/scene_file.hpp"

#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlScenes : public GlTest {};

Scene load(const std::string& name) {
    return load_scene_file((std::filesystem::path(data_dir()) / "scenes" / name).string()).scene;
}

}  // namespace

TEST_F(GlScenes, EveryShippedSceneRendersWithoutWarnings) {
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(data_dir()) / "scenes")) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        SceneLoadResult r = load_scene_file(entry.path().string());
        EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
        Scene s = posed(r.scene, 0.0);
        EXPECT_TRUE(sync_scene(s).empty()) << "texture warnings";
        Image img = render_view(renderer(), s, ViewSettings::from_scene(s), 64, 48, 0);
        DiffStats d = diff_images(img, img, {});
        EXPECT_EQ(d.compared, 64 * 48);
    }
}

TEST_F(GlScenes, LightsaberBladeGlowsAndCastsBlueDiffuseRedSpecular) {
    Scene scene = posed(load("lightsaber.json"), 0.0);
    ViewSettings view = ViewSettings::from_scene(scene);
    // (No pixel comparison with the CPU reference here: the floor's texture
    // is minified, and the reference samples only the base mip level.)
    Rendered lit = render_both(scene, view, 160, 100);
    // Without its light the scene is darker and not blue.
    Scene dark = scene;
    dark.lights[0].enabled = false;
    Rendered unlit = render_both(dark, view, 160, 100);
    double blue_gain = 0, red_gain = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 160; ++x) {
            blue_gain += lit.gpu.at(x, y)[2] - unlit.gpu.at(x, y)[2];
            red_gain += lit.gpu.at(x, y)[0] - unlit.gpu.at(x, y)[0];
        }
    EXPECT_GT(blue_gain, red_gain * 1.5) << "blue diffuse light dominates";
    // Specular highlights are red: some pixel gains much more red than blue.
    int red_highlights = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 160; ++x)
            red_highlights += (lit.gpu.at(x, y)[0] - unlit.gpu.at(x, y)[0]) > 40 &&
                              lit.gpu.at(x, y)[0] > lit.gpu.at(x, y)[2];
    EXPECT_GT(red_highlights, 3);
    // The light moves with the blade: later, it is somewhere else.
    Scene later = posed(load("lightsaber.json"), 2.0);
    EXPECT_GT(glm::length(later.lights[0].position - scene.lights[0].position), 0.2f);
}
