// Shadow mapping against exact shadow rays: a known occluder casts a known
// shadow. Pixels within 3 px of a shadow edge are not compared: the map's
// texels (2048 over the scene) and its 3x3 filter soften the edge the rays
// draw sharp.
#include "gl_test_support.hpp"

#include "app/data_dir.hpp"
#include "app/render_job.hpp"
#include "scene/shadows.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlShadows : public GlTest {};

// A cube floating above a plane, lit from the side and above.
Scene occluder_scene(LightType type) {
    Scene s = plane_scene(8);
    s.camera.eye = {0.0f, 5.0f, 4.0f};
    s.ambient = glm::vec3(0.15f);
    Light& l = s.lights[0];
    l.type = type;
    l.direction = {0.6f, -1.0f, 0.0f};
    l.position = {-2.4f, 4.0f, 0.0f};  // spot: above and to the left, aimed along direction
    l.inner_cone_degrees = 35.0f;
    l.outer_cone_degrees = 45.0f;
    l.cast_shadows = true;
    Object cube;
    cube.shape = ShapeKind::Cube;
    cube.params.size = 1.2f;
    cube.transform.translate = {0.0f, 1.0f, 0.0f};
    cube.has_material = true;
    cube.material.lighting.diffuse = {0.9f, 0.3f, 0.2f};
    s.objects.push_back(cube);
    return s;
}

// 1 for the pixels where the reference's shadow does not change within
// `radius` pixels (and the reference is not ambiguous); 0 near a shadow edge.
std::vector<std::uint8_t> away_from_shadow_edges(const ReferenceImage& with, const ReferenceImage& without,
                                                 int radius) {
    const int W = with.width, H = with.height;
    std::vector<std::uint8_t> shadowed(std::size_t(W) * H);
    for (std::size_t i = 0; i < shadowed.size(); ++i)
        shadowed[i] = glm::length(with.color[i] - without.color[i]) > 1e-4f;
    std::vector<std::uint8_t> mask(shadowed.size(), 1);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            std::size_t i = std::size_t(y) * W + x;
            if (with.ambiguous[i]) mask[i] = 0;
            for (int dy = -radius; dy <= radius && mask[i]; ++dy)
                for (int dx = -radius; dx <= radius; ++dx) {
                    int xx = std::clamp(x + dx, 0, W - 1), yy = std::clamp(y + dy, 0, H - 1);
                    if (shadowed[std::size_t(yy) * W + xx] != shadowed[i]) {
                        mask[i] = 0;
                        break;
                    }
                }
        }
    return mask;
}

void check_known_shadow(LightType type) {
    Scene scene = occluder_scene(type);
    ViewSettings on = ViewSettings::from_scene(scene), off = on;
    off.shadows = false;
    Rendered lit = render_both(scene, off, 128, 96);
    Rendered shadowed = render_both(scene, on, 128, 96);
    ASSERT_EQ(shadow_light_index(scene, on), 0);

    // The shadow is really there: a region of the plane loses its light.
    int dark = 0;
    for (std::size_t i = 0; i < shadowed.ref.color.size(); ++i)
        dark += glm::length(shadowed.ref.color[i] - lit.ref.color[i]) > 0.05f;
    EXPECT_GT(dark, 200) << "the cube's shadow covers part of the plane";

    auto mask = away_from_shadow_edges(shadowed.ref, lit.ref, 3);
    Image expected = shadowed.ref.to_image();
    DiffStats d = diff_images(shadowed.gpu, expected, mask);
    std::printf("shadow test: %d pixels compared, mean %.3f, max %d\n", d.compared, d.mean, d.max);
    EXPECT_GT(d.compared, 128 * 96 / 2);
    EXPECT_LT(d.mean, 0.2);
    EXPECT_LE(d.max, 2);
    // Inside the shadow the GPU shows what the rays say: only ambient there.
    int agree = 0, inside = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i] || glm::length(shadowed.ref.color[i] - lit.ref.color[i]) < 0.05f) continue;
        ++inside;
        const std::uint8_t* g = &shadowed.gpu.pixels[i * 3];
        agree += std::abs(g[0] - expected.pixels[i * 3]) <= 2;
    }
    EXPECT_GT(inside, 60);
    EXPECT_EQ(agree, inside);
    if (::testing::Test::HasFailure()) write_failure_images(test_name(), shadowed.gpu, expected, mask);
}

}  // namespace

TEST_F(GlShadows, DirectionalLightCastsTheCubesShadow) { check_known_shadow(LightType::Directional); }

TEST_F(GlShadows, SpotLightCastsTheCubesShadow) { check_known_shadow(LightType::Spot); }

// As `lightlab render` draws: a fresh renderer whose programs are built on
// demand, one draw. The shadow program is then built inside that draw, and
// its uniform's location must be read after it (read before, the first
// frame of every headless render would have no shadow).
TEST_F(GlShadows, FirstDrawOfAFreshOnDemandRendererHasTheShadow) {
    Scene scene = occluder_scene(LightType::Directional);
    ViewSettings on = ViewSettings::from_scene(scene), off = on;
    off.shadows = false;
    Renderer fresh(shader_dir(), Renderer::GenericPrograms::OnDemand);
    sync_scene(fresh, scene);
    Image shadowed = render_view(fresh, scene, on, 128, 96, 0);
    Renderer other(shader_dir(), Renderer::GenericPrograms::OnDemand);
    sync_scene(other, scene);
    Image lit = render_view(other, scene, off, 128, 96, 0);
    int dark = 0;
    for (std::size_t i = 0; i + 2 < shadowed.pixels.size(); i += 3)
        dark += lit.pixels[i] > shadowed.pixels[i] + 10;
    EXPECT_GT(dark, 200) << "the cube's shadow on the plane, in the first draw";
}

TEST_F(GlShadows, SwitchedOffMeansTheSheetsPicture) {
    Scene scene = occluder_scene(LightType::Directional);
    ViewSettings off = ViewSettings::from_scene(scene);
    off.shadows = false;
    Scene no_caster = scene;
    no_caster.lights[0].cast_shadows = false;
    sync_scene(scene);
    Image a = render_view(renderer(), scene, off, 64, 48, 0);
    Image b = render_view(renderer(), no_caster, ViewSettings::from_scene(no_caster), 64, 48, 0);
    EXPECT_EQ(diff_images(a, b, {}).max, 0);
}

TEST_F(GlShadows, ShadowMapViewShowsTheOccluder) {
    Scene scene = occluder_scene(LightType::Directional);
    sync_scene(scene);
    render_view(renderer(), scene, ViewSettings::from_scene(scene), 32, 32, 0);
    Image map = renderer().shadow_map_image();
    ASSERT_EQ(map.width, 512);
    // The cube is nearer the light than the plane: brighter in the view.
    int lo = 255, hi = 0;
    for (std::size_t i = 0; i < map.pixels.size(); i += 3) {
        lo = std::min<int>(lo, map.pixels[i]);
        hi = std::max<int>(hi, map.pixels[i]);
    }
    EXPECT_GT(hi - lo, 20);
}

// The window syncs the renderer every frame: the map is redrawn only when
// what casts shadows changed (geometry, which parts are opaque, where the
// objects are, the light), not for a material's colour, and the picture
// drawn from the kept map is the one a fresh map gives.
TEST_F(GlShadows, MapIsRedrawnOnlyWhenWhatCastsItChanged) {
    Scene scene = occluder_scene(LightType::Directional);
    const ViewSettings on = ViewSettings::from_scene(scene);
    Renderer r(shader_dir(), Renderer::GenericPrograms::OnDemand);
    auto frame = [&] {
        sync_scene(r, scene);
        return render_view(r, scene, on, 64, 48, 0);
    };
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 1);
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 1) << "nothing changed";

    scene.objects[0].has_material = true;
    scene.objects[0].material.lighting.diffuse = {0.2f, 0.8f, 0.3f};  // the plane's colour
    const Image kept = frame();
    EXPECT_EQ(r.shadow_map_draws(), 1) << "a colour casts no other shadow";
    Renderer fresh(shader_dir(), Renderer::GenericPrograms::OnDemand);
    sync_scene(fresh, scene);
    EXPECT_EQ(diff_images(kept, render_view(fresh, scene, on, 64, 48, 0), {}).max, 0);

    scene.objects[1].material.lighting.opacity = 0.5f;  // the cube now casts none
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 2);
    scene.objects[1].material.lighting.opacity = 1.0f;
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 3);
    scene.objects[1].transform.translate.x += 0.5f;
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 4);
    scene.lights[0].direction.z += 0.2f;
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 5);
    std::string log;
    ASSERT_TRUE(r.reload_shaders(&log)) << log;
    frame();
    EXPECT_EQ(r.shadow_map_draws(), 6) << "the depth pass may have changed";
}
