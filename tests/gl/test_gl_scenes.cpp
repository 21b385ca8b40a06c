// The shipped scenes load, render, and show what they are for.
#include "gl_test_support.hpp"

#include "scene/animation.hpp"
#include "scene/scene_file.hpp"

#include <filesystem>
#include <stdexcept>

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

// The lightsaber looks like one (docs/beyond-the-sheet.md): a near-white
// core inside blue glow shells, a hilt at its base, and its light on the
// surroundings in the blade's colour, moving with it.
TEST_F(GlScenes, LightsaberHasACoreAGlowAHiltAndLightOfItsColour) {
    Scene scene = posed(load("lightsaber.json"), 0.0);
    ViewSettings view = ViewSettings::from_scene(scene);
    // (No pixel comparison with the CPU reference here: the floor's texture
    // is minified, and the reference samples only the base mip level.)
    const int W = 320, H = 200;
    Rendered lit = render_both(scene, view, W, H);
    Scene dark = scene;
    dark.lights[0].enabled = false;
    Rendered unlit = render_both(dark, view, W, H);
    double blue_gain = 0, red_gain = 0;
    int off_colour = 0, core = 0, glow = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::uint8_t* a = lit.gpu.at(x, y);
            const std::uint8_t* b = unlit.gpu.at(x, y);
            blue_gain += a[2] - b[2];
            red_gain += a[0] - b[0];
            // The light's colour is the blade's: nowhere does it add more red than blue.
            off_colour += (a[0] - b[0]) > 20 && (a[0] - b[0]) > (a[2] - b[2]);
            core += a[0] > 200 && a[1] > 210 && a[2] > 220;                      // near white
            glow += a[2] > 70 && a[2] > a[0] + 40 && a[0] < 150 && (a[2] - b[2]) < 10;  // blue, not from the light
        }
    EXPECT_GT(blue_gain, red_gain * 1.5) << "the blade's blue light dominates";
    EXPECT_EQ(off_colour, 0) << "pixels lit in another colour than the blade's";
    EXPECT_GT(core, 20) << "no near-white core";
    EXPECT_GT(glow, 2 * core) << "no glow around the core";

    // The hilt, the core and the shells share one pose: the hilt's top is the
    // blade's base at any time, and the light stays on the blade's axis.
    auto object = [&](const Scene& s, const std::string& name) -> const Object& {
        for (const Object& o : s.objects)
            if (o.name == name) return o;
        throw std::runtime_error("no object " + name);
    };
    for (double t : {0.0, 2.0}) {
        const Scene s = posed(load("lightsaber.json"), t);
        const glm::vec3 base = glm::vec3(object(s, "blade").transform.world() * glm::vec4(0, 0, 0, 1));
        const glm::vec3 tip = glm::vec3(object(s, "blade").transform.world() * glm::vec4(0, 1.85f, 0, 1));
        const glm::vec3 hilt_top = glm::vec3(object(s, "hilt").transform.world() * glm::vec4(0, 0, 0, 1));
        EXPECT_LT(glm::length(base - hilt_top), 1e-4f) << "t = " << t;
        for (const char* shell : {"glow inner", "glow middle", "glow outer"})
            EXPECT_LT(glm::length(glm::vec3(object(s, shell).transform.world() * glm::vec4(0, 0, 0, 1)) - base), 1e-4f);
        const glm::vec3 axis = glm::normalize(tip - base), to_light = s.lights[0].position - base;
        EXPECT_LT(glm::length(to_light - glm::dot(to_light, axis) * axis), 1e-3f) << "the light is off the blade";
    }
    Scene later = posed(load("lightsaber.json"), 2.0);
    EXPECT_GT(glm::length(later.lights[0].position - scene.lights[0].position), 0.2f) << "the light does not move";
}
