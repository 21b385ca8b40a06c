// Many lights on the GPU (EGL, llvmpipe): the clustered light culling of
// the Phong pass (src/lighting/light_culling.hpp, shaders/light_clusters.glsl)
// against the CPU reference, which loops over every light. Culling is exact
// by construction (a light beyond its range adds exactly 0, lists keep scene
// order), so the usual per-pixel tolerance of test_gl_images.cpp applies:
// mean below 0.1 level, at most 2 anywhere, at most 1% of pixels above 1.
#include "gl_test_support.hpp"

#include "app/bench_command.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/gl_features.hpp"

#include <array>
#include <cstdlib>
#include <vector>

#include <cmath>

using namespace lightlab;
using namespace lightlab::test;

namespace {


// A floor of 10 x 10 with a sphere and a torus on it, seen from above at an
// angle so the floor fills the frame, lit by `count` lights of finite range
// (bench_command's grid) plus one directional and one unlimited point light.
Scene many_lights_scene(int count) {
    Scene s = plane_scene(16);
    s.objects[0].params.size = 10.0f;
    s.camera.eye = {0.0f, 6.0f, 5.5f};
    s.camera.target = {0.0f, 0.0f, 0.3f};
    s.ambient = glm::vec3(0.05f);
    s.objects[0].material.lighting.ambient = glm::vec3(1.0f);
    Object ball;
    ball.shape = ShapeKind::Sphere;
    ball.params.radius = 0.8f;
    ball.transform.translate = {-1.0f, 0.8f, 0.0f};
    s.objects.push_back(ball);
    Object ring;
    ring.shape = ShapeKind::Torus;
    ring.transform.translate = {2.0f, 0.35f, 1.0f};
    s.objects.push_back(ring);
    s.lights = grid_of_lights(s, count);
    for (Light& l : s.lights) l.diffuse *= 0.6f;  // keep sums below 1: clamping would hide errors
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {-0.3f, -1.0f, -0.4f};
    sun.diffuse = sun.specular = glm::vec3(0.15f);
    s.lights.push_back(sun);
    Light lamp;  // a point light of unlimited range: in every cluster
    lamp.position = {0.0f, 3.0f, 0.0f};
    lamp.diffuse = lamp.specular = glm::vec3(0.2f);
    lamp.attenuation = {1.0f, 0.1f, 0.0f};
    s.lights.push_back(lamp);
    return s;
}

class GlManyLights : public GlTest {
protected:
    void TearDown() override {
        renderer().set_light_culling(LightCulling::Auto);
        GlTest::TearDown();
    }
};

}  // namespace

TEST_F(GlManyLights, CulledPhongMatchesTheReference) {
    Scene scene = many_lights_scene(256);
    renderer().set_light_culling(LightCulling::On);
    for (SpecularModel m : {SpecularModel::Phong, SpecularModel::Blinn}) {
        Rendered r = render_both(scene, {ShadingMode::Phong, TermSet::ADS, m, {}}, 192, 108);
        EXPECT_TRUE(renderer().last_draw_culled());
        expect_matches_reference(r, test_name() + "_" + to_string(m));
    }
}

TEST_F(GlManyLights, CullingChangesNoPixel) {
    Scene scene = many_lights_scene(100);
    ViewSettings v = ViewSettings::from_scene(scene);
    sync_scene(scene);
    renderer().set_light_culling(LightCulling::Off);
    Image all = render_view(renderer(), scene, v, 160, 90, 0);
    EXPECT_FALSE(renderer().last_draw_culled());
    renderer().set_light_culling(LightCulling::On);
    Image culled = render_view(renderer(), scene, v, 160, 90, 0);
    EXPECT_TRUE(renderer().last_draw_culled());
    DiffStats d = diff_images(culled, all, {});
    EXPECT_LE(d.max, 1) << "the same lights in the same order";
    EXPECT_LT(d.mean, 0.01);
}

TEST_F(GlManyLights, ThousandLightsReachTheLastOne) {
    Scene scene = many_lights_scene(Renderer::kMaxLights - 2);  // + sun + lamp = kMaxLights
    ASSERT_EQ(int(scene.lights.size()), Renderer::kMaxLights);
    renderer().set_light_culling(LightCulling::On);
    expect_matches_reference(render_both(scene, ViewSettings::from_scene(scene), 128, 72), test_name());
    // Light kMaxLights - 1 (the lamp) matters: without it the image is darker.
    Scene without = scene;
    without.lights.back().enabled = false;
    Rendered r = render_both(without, ViewSettings::from_scene(without), 128, 72);
    Image with_lamp = render_both(scene, ViewSettings::from_scene(scene), 128, 72).gpu;
    EXPECT_GT(diff_images(with_lamp, r.gpu, {}).mean, 5.0);
}

TEST_F(GlManyLights, GouraudAndFlatLoopOverAllLights) {
    Scene scene = many_lights_scene(64);
    for (ShadingMode m : {ShadingMode::Gouraud, ShadingMode::Flat})
        expect_matches_reference(render_both(scene, {m, TermSet::ADS, SpecularModel::Phong, {}}, 160, 90),
                                 test_name() + "_" + to_string(m));
}

TEST_F(GlManyLights, EyeInsideALightsRange) {
    Scene scene = many_lights_scene(64);
    Light near_eye;  // its sphere contains the eye: every tile
    near_eye.position = scene.camera.eye + glm::vec3(0.0f, -1.0f, -0.5f);
    near_eye.range = 5.0f;
    near_eye.diffuse = glm::vec3(0.3f, 0.2f, 0.1f);
    scene.lights.push_back(near_eye);
    renderer().set_light_culling(LightCulling::On);
    expect_matches_reference(render_both(scene, ViewSettings::from_scene(scene), 160, 90), test_name());
}

// The window draws several views into one framebuffer: the cluster lookup
// must use the viewport's own corner.
TEST_F(GlManyLights, OffsetViewportFindsItsClusters) {
    Scene scene = many_lights_scene(144);
    ViewSettings v = ViewSettings::from_scene(scene);
    sync_scene(scene);
    renderer().set_light_culling(LightCulling::On);
    const int w = 160, h = 90;
    Image alone = render_view(renderer(), scene, v, w, h, 0);
    Framebuffer target(2 * w, 2 * h, 0);
    target.bind();
    renderer().draw(scene, v, {w, h, w, h});  // the top right quarter
    Image both = target.read_rgb();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    Image quarter(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) quarter.at(x, y)[c] = both.at(w + x, y)[c];
    DiffStats d = diff_images(quarter, alone, {});
    EXPECT_LE(d.max, 1);
}

// The cluster lists are rebuilt only when the view or a point light moves:
// a light moved, switched off or given another range between two draws of
// the same view is seen in the second, and so are a camera moved and a
// viewport resized.
TEST_F(GlManyLights, ListsFollowALightOrTheViewThatMoves) {
    renderer().set_light_culling(LightCulling::On);
    Scene scene = many_lights_scene(64);
    const ViewSettings view = ViewSettings::from_scene(scene);
    expect_matches_reference(render_both(scene, view, 160, 90), "before");
    scene.lights[10].position.x += 1.5f;
    expect_matches_reference(render_both(scene, view, 160, 90), "moved");
    scene.lights[11].range *= 2.0f;
    expect_matches_reference(render_both(scene, view, 160, 90), "range");
    scene.lights[12].enabled = false;
    expect_matches_reference(render_both(scene, view, 160, 90), "off");
    scene.camera.eye.x += 2.0f;
    expect_matches_reference(render_both(scene, view, 160, 90), "camera moved");
    expect_matches_reference(render_both(scene, view, 200, 90), "viewport widened");
    EXPECT_TRUE(renderer().last_draw_culled());
}

// The browser's route for the light data and cluster lists (2D textures,
// WebGL2 has no texture buffers; gpu/texture_buffer.hpp) taken on desktop GL
// through LIGHTLAB_TEXTURE_ROWS: the same texels, so the same pixels as the
// texture buffers, culled (every light found through its cluster) and not.
TEST_F(GlManyLights, TextureRowsDrawWhatTextureBuffersDraw) {
    if (!gl_has_texture_buffers()) GTEST_SKIP() << "LIGHTLAB_TEXTURE_ROWS is set: both renderers would take the 2D route";
    Scene scene = many_lights_scene(256);
    const ViewSettings v = ViewSettings::from_scene(scene);
    const std::array<LightCulling, 2> cullings{LightCulling::On, LightCulling::Off};
    // The route is the process's: every image of the texture buffers first,
    // while the shared renderer's programs are built for them.
    sync_scene(scene);
    std::vector<Image> buffers;
    for (LightCulling culling : cullings) {
        renderer().set_light_culling(culling);
        buffers.push_back(render_view(renderer(), scene, v, 160, 90, 0));
    }
    ::setenv("LIGHTLAB_TEXTURE_ROWS", "1", 1);
    ASSERT_FALSE(gl_has_texture_buffers());
    {
        Renderer rows(shader_dir());
        sync_scene(rows, scene);
        for (std::size_t i = 0; i < cullings.size(); ++i) {
            const std::string name = cullings[i] == LightCulling::On ? "culled" : "all";
            rows.set_light_culling(cullings[i]);
            const Image rows_image = render_view(rows, scene, v, 160, 90, 0);
            EXPECT_EQ(rows.last_draw_culled(), cullings[i] == LightCulling::On);
            const DiffStats d = diff_images(rows_image, buffers[i], {});
            EXPECT_EQ(d.max, 0) << name;
            if (d.max != 0) write_failure_images(test_name() + "_" + name, rows_image, buffers[i], {});
        }
    }
    ::unsetenv("LIGHTLAB_TEXTURE_ROWS");
}
