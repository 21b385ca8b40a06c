// The false-colour views (ViewSettings::debug_view: di, si, the normal) on
// the GPU against the CPU reference, every shading mode, with the image
// tests' tolerance and for the same reasons (test_gl_images.cpp): at most 2
// levels anywhere, 1% of pixels above 1, mean below 0.1.
#include "gl_test_support.hpp"

#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

using Combo = std::tuple<ShadingMode, DebugView, SpecularModel>;

class FalseColour : public GlTest, public ::testing::WithParamInterface<Combo> {};

std::string combo_name(const ::testing::TestParamInfo<Combo>& info) { return enum_param_name(info); }

}  // namespace

TEST_P(FalseColour, GpuMatchesCpuReference) {
    auto [shading, debug, model] = GetParam();
    Scene scene = two_light_sphere();
    ViewSettings view{shading, TermSet::ADS, model, {}, debug};
    expect_matches_reference(render_both(scene, view, 96, 96), test_name());
}

INSTANTIATE_TEST_SUITE_P(
    Views, FalseColour,
    ::testing::Combine(::testing::Values(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong),
                       ::testing::Values(DebugView::Di, DebugView::Si, DebugView::Normal),
                       ::testing::Values(SpecularModel::Phong, SpecularModel::Blinn)),
    combo_name);

class GlFalseColour : public GlTest {};

TEST_F(GlFalseColour, ViewsDifferFromTheShadedPictureAndIgnoreTheTexture) {
    Scene scene = plane_scene(8);
    Image tex(2, 2, 4);
    for (int i = 0; i < 4; ++i) {
        std::uint8_t* p = tex.at(i % 2, i / 2);
        p[0] = std::uint8_t(i * 60), p[1] = 200, p[2] = std::uint8_t(255 - i * 60), p[3] = 255;
    }
    std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
    std::string path = std::string(LIGHTLAB_TEST_OUT) + "/false-colour-texture.png";
    write_png(tex, path);
    scene.objects[0].material.texture = path;
    ViewSettings shaded = ViewSettings::from_scene(scene);
    Rendered lit = render_both(scene, shaded, 64, 64);
    for (DebugView d : {DebugView::Di, DebugView::Si, DebugView::Normal}) {
        ViewSettings v = shaded;
        v.debug_view = d;
        Rendered r = render_both(scene, v, 64, 64);
        expect_matches_reference(r, test_name() + "_" + to_string(d));
        EXPECT_GT(diff_images(r.gpu, lit.gpu, comparable_mask(r.ref)).mean, 10.0) << to_string(d);
        // Untextured: a plane facing +y is one flat colour (0.5, 1, 0.5) in the normal view,
        // and grey in the di and si views.
        for (int y = 20; y < 64; y += 7)
            for (int x = 4; x < 64; x += 9) {
                std::size_t i = std::size_t(y) * 64 + x;
                if (!r.ref.covered[i] || r.ref.ambiguous[i]) continue;
                const std::uint8_t* p = r.gpu.at(x, y);
                if (d == DebugView::Normal) {
                    EXPECT_NEAR(p[0], 128, 1);
                    EXPECT_EQ(p[1], 255);
                    EXPECT_NEAR(p[2], 128, 1);
                } else {
                    EXPECT_EQ(p[0], p[1]);
                    EXPECT_EQ(p[1], p[2]);
                }
            }
    }
}

TEST_F(GlFalseColour, DiPeaksUnderThePointLight) {
    // The plane's light hangs 1 above the centre: di is 1 right under it and
    // falls off outwards, in every mode that evaluates per pixel.
    Scene scene = plane_scene(16);
    ViewSettings v{ShadingMode::Phong, TermSet::ADS, SpecularModel::Phong, {}, DebugView::Di};
    Rendered r = render_both(scene, v, 65, 65);
    const std::uint8_t* centre = r.gpu.at(32, 32);
    EXPECT_EQ(centre[0], 255);
    const std::uint8_t* nearer = r.gpu.at(32, 60);  // towards the camera's side of the plane
    EXPECT_LT(nearer[0], 200);
}
