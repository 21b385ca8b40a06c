// The pixel probe against the GPU: the probe's final colour (CPU reference,
// ui/probe.hpp) equals the GPU's pixel read back with render_view, within 1
// level, at many pixels, in every shading mode and false-colour view. Pixels
// whose centre lies near a triangle edge are skipped: the GPU may show the
// neighbouring triangle there (see test_gl_images.cpp).
#include "gl_test_support.hpp"

#include "gpu/framebuffer.hpp"
#include "gpu/pixel_readback.hpp"
#include "ui/probe.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {

using Combo = std::tuple<ShadingMode, SpecularModel, DebugView>;

class ProbeAgainstGpu : public GlTest, public ::testing::WithParamInterface<Combo> {};
class GlProbe : public GlTest {};

std::string combo_name(const ::testing::TestParamInfo<Combo>& info) { return enum_param_name(info); }

}  // namespace

TEST_P(ProbeAgainstGpu, FinalColourIsTheGpuPixel) {
    auto [shading, model, debug] = GetParam();
    Scene scene = two_light_sphere();
    ViewSettings view{shading, TermSet::ADS, model, {}, debug};
    const int W = 80, H = 72;
    sync_scene(scene);
    Image gpu = render_view(renderer(), scene, view, W, H, /*msaa=*/0);
    std::vector<ObjectGeometry> geometry;
    for (const Object& o : scene.objects) geometry.push_back(build_geometry(scene, o));

    int probed = 0, worst = 0;
    for (int y = 1; y < H; y += 3)
        for (int x = 2; x < W; x += 3) {
            auto p = probe_pixel(scene, geometry, view, W, H, x, y);
            if (!p || p->near_edge) continue;
            ++probed;
            const int d = pixel_difference(p->color8.data(), gpu.at(x, y));
            worst = std::max(worst, d);
            EXPECT_LE(d, 1) << "pixel " << x << "," << y;
        }
    RecordProperty("probed", probed);
    RecordProperty("worst_levels", worst);
    EXPECT_GT(probed, 150) << "many pixels on the sphere";
}

INSTANTIATE_TEST_SUITE_P(
    Modes, ProbeAgainstGpu,
    ::testing::Combine(::testing::Values(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong),
                       ::testing::Values(SpecularModel::Phong, SpecularModel::Blinn),
                       ::testing::Values(DebugView::Shaded, DebugView::Di)),
    combo_name);

TEST_F(GlProbe, ReadPixelIsTheImagePixelInAGridCell) {
    // A view drawn into the second of two side-by-side viewports, as the
    // window's grid does: read_pixel counts from that viewport's top left.
    Scene scene = sphere_scene(LightType::Point, 24, 12);
    ViewSettings view = ViewSettings::from_scene(scene);
    sync_scene(scene);
    const int W = 64, H = 48;
    Image alone = render_view(renderer(), scene, view, W, H, 0);
    Framebuffer target(2 * W, H, 0);
    target.bind();
    Viewport cell{W, 0, W, H};
    renderer().draw(scene, view, cell);
    std::vector<ObjectGeometry> geometry{build_geometry(scene, scene.objects[0])};
    int compared = 0;
    for (int y = 0; y < H; y += 5)
        for (int x = 0; x < W; x += 5) {
            auto px = read_pixel(cell, x, y);
            ASSERT_TRUE(px);
            for (int c = 0; c < 3; ++c) EXPECT_EQ((*px)[c], alone.at(x, y)[c]) << x << "," << y;
            auto p = probe_pixel(scene, geometry, view, W, H, x, y);
            if (p && !p->near_edge) {
                ++compared;
                EXPECT_LE(pixel_difference(px->data(), p->color8.data()), 1) << x << "," << y;
            }
        }
    EXPECT_GT(compared, 20);
    EXPECT_FALSE(read_pixel(cell, W, 0));
    EXPECT_FALSE(read_pixel(cell, 0, -1));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
