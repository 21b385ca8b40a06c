// GPU (EGL, llvmpipe) against the CPU reference, per pixel, one sample per
// pixel: every term set, both light types, both specular models, every
// shading mode, plus the sheet's claims measured on the image.
//
// Tolerance, and why: both sides evaluate the same float32 equations, but
// the GPU's pow/normalize/rsqrt are approximations (llvmpipe's pow is
// exp2(y*log2(x)) with ~1e-6 relative error, amplified by the exponent) and
// interpolation happens in a different order. Each such difference moves a
// value across a rounding boundary now and then: we allow 1 level almost
// everywhere, at most 2 levels anywhere, and a mean below 0.1 level. Pixels
// whose centre lies within 1/32 px of a triangle edge are not compared: the
// GPU snaps vertices to 1/256 px and may pick the neighbouring triangle.
#include "gl_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

using namespace lightlab;
using namespace lightlab::test;

namespace {

constexpr double kMeanLevels = 0.1;
constexpr int kMaxLevels = 2;
constexpr double kOver1Fraction = 0.01;

struct Tolerance {
    double mean = kMeanLevels;
    int max = kMaxLevels;
    double over1 = kOver1Fraction;
};

// Textured surfaces: llvmpipe computes bilinear weights in 8-bit fixed
// point, so a step of D levels between neighbouring texels is off by up to
// D/256 levels (about 0.7 for this test texture's steps of 180), and many
// pixels round the other way.
constexpr Tolerance kTextured{0.6, 2, 0.5};

void expect_matches_reference(const Rendered& r, const std::string& name, Tolerance tol = {}) {
    auto mask = comparable_mask(r.ref);
    Image expected = r.ref.to_image();
    DiffStats d = diff_images(r.gpu, expected, mask);
    EXPECT_GT(d.compared, int(mask.size() / 2)) << "too few pixels compared";
    EXPECT_LT(d.mean, tol.mean) << name;
    EXPECT_LE(d.max, tol.max) << name;
    EXPECT_LE(d.over_fraction(1), tol.over1) << name;
    if (::testing::Test::HasFailure()) write_failure_images(name, r.gpu, expected, mask);
}

using Combo = std::tuple<ShadingMode, TermSet, SpecularModel, LightType>;

std::string combo_name(const ::testing::TestParamInfo<Combo>& info) {
    auto [s, t, m, l] = info.param;
    return std::string(to_string(s)) + "_" + to_string(t) + "_" + to_string(m) + "_" + to_string(l);
}

class EveryCombination : public GlTest, public ::testing::WithParamInterface<Combo> {};

}  // namespace

TEST_P(EveryCombination, GpuMatchesCpuReference) {
    auto [shading, terms, model, light] = GetParam();
    Scene scene = sphere_scene(light, 24, 12);  // coarse: flat and Gouraud differ visibly from Phong
    ViewSettings view{shading, terms, model, {}};
    expect_matches_reference(render_both(scene, view, 96, 96), test_name());
}

INSTANTIATE_TEST_SUITE_P(
    Lab, EveryCombination,
    ::testing::Combine(::testing::Values(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong),
                       ::testing::Values(TermSet::A, TermSet::AD, TermSet::ADS),
                       ::testing::Values(SpecularModel::Phong, SpecularModel::Blinn),
                       ::testing::Values(LightType::Point, LightType::Directional)),
    combo_name);

class GlImages : public GlTest {};

TEST_F(GlImages, NonUniformScaleNeedsTheInverseTranspose) {
    Scene scene = sphere_scene(LightType::Point, 64, 32);
    scene.objects[0].transform.scale = {0.5f, 1.3f, 1.0f};
    scene.objects[0].transform.rotate_axis = {0, 0, 1};
    scene.objects[0].transform.rotate_degrees = 35;
    ViewSettings right = ViewSettings::from_scene(scene);
    Rendered r = render_both(scene, right, 96, 96);
    expect_matches_reference(r, test_name());

    // The same render with normals carried by `world` (the classic mistake)
    // is far from the right one: a GPU using `world` would fail the test above.
    ViewSettings wrong = right;
    wrong.pitfalls.normal_with_world = true;
    Rendered w = render_both(scene, wrong, 96, 96);
    expect_matches_reference(w, test_name() + "_pitfall");  // the switch itself is mirrored
    DiffStats d = diff_images(r.gpu, w.gpu, comparable_mask(r.ref));
    EXPECT_GT(d.mean, 3.0) << "world vs inverse transpose should differ visibly";
    EXPECT_GT(d.max, 40);
}

TEST_F(GlImages, UniformScaleGivesTheSameNormalsEitherWay) {
    // Sanity of the pitfall above: with a uniform scale world and worldIT
    // only differ by a factor, which normalize() removes.
    Scene scene = sphere_scene(LightType::Point, 32, 16);
    scene.objects[0].transform.scale = glm::vec3(0.8f);
    ViewSettings right = ViewSettings::from_scene(scene), wrong = right;
    wrong.pitfalls.normal_with_world = true;
    Rendered a = render_both(scene, right, 64, 64), b = render_both(scene, wrong, 64, 64);
    EXPECT_LE(diff_images(a.gpu, b.gpu, {}).max, 1);
}

TEST_F(GlImages, LightBehindTheSurfaceGivesNoSpecular) {
    // Eye and light both below a plane facing up: the eye sees the back, r
    // points at it, and only the sheet's di > 0 gate stops a highlight.
    Scene scene = plane_scene(8);
    scene.camera.eye = {0.0f, -3.0f, 3.0f};
    scene.lights[0].position = {0.0f, -1.0f, 0.0f};
    ViewSettings ads{ShadingMode::Phong, TermSet::ADS, SpecularModel::Phong, {}};
    ViewSettings ambient_only = ads;
    ambient_only.terms = TermSet::A;
    Rendered with_specular = render_both(scene, ads, 64, 64);
    Rendered ambient = render_both(scene, ambient_only, 64, 64);
    expect_matches_reference(with_specular, test_name());
    EXPECT_EQ(diff_images(with_specular.gpu, ambient.gpu, {}).max, 0) << "light behind: only ambient remains";

    ViewSettings ungated = ads;
    ungated.pitfalls.specular_without_gate = true;
    Rendered wrong = render_both(scene, ungated, 64, 64);
    expect_matches_reference(wrong, test_name() + "_pitfall");
    EXPECT_GT(diff_images(wrong.gpu, ambient.gpu, {}).max, 100) << "without the gate a highlight appears";
}

TEST_F(GlImages, CoarsePlanePhongShowsTheHighlightGouraudMisses) {
    Scene scene = plane_scene(1);  // two triangles, vertices only at the corners
    auto peak = [](const Image& img) {
        int best = 0;
        for (std::size_t i = 0; i < img.pixels.size(); i += 3)
            best = std::max(best, int(img.pixels[i]) + img.pixels[i + 1] + img.pixels[i + 2]);
        return best / 3;
    };
    Rendered phong = render_both(scene, {ShadingMode::Phong, TermSet::ADS, SpecularModel::Phong, {}}, 96, 96);
    Rendered gouraud = render_both(scene, {ShadingMode::Gouraud, TermSet::ADS, SpecularModel::Phong, {}}, 96, 96);
    expect_matches_reference(phong, test_name() + "_phong");
    expect_matches_reference(gouraud, test_name() + "_gouraud");
    int phong_peak = peak(phong.gpu), gouraud_peak = peak(gouraud.gpu);
    RecordProperty("phong_peak", phong_peak);
    RecordProperty("gouraud_peak", gouraud_peak);
    EXPECT_GE(phong_peak, 250) << "the highlight inside the quad, at full strength";
    EXPECT_LT(gouraud_peak, 120) << "Gouraud only sees the dim corners";

    // With a fine mesh Gouraud finds the highlight again (the sheet's remedy).
    Scene fine = plane_scene(64);
    Rendered gouraud_fine = render_both(fine, {ShadingMode::Gouraud, TermSet::ADS, SpecularModel::Phong, {}}, 96, 96);
    EXPECT_GE(peak(gouraud_fine.gpu), 230);
}

TEST_F(GlImages, FlatShadingGivesOneColourPerTriangle) {
    Scene scene = sphere_scene(LightType::Point, 12, 6);
    Rendered r = render_both(scene, {ShadingMode::Flat, TermSet::ADS, SpecularModel::Phong, {}}, 128, 128);
    expect_matches_reference(r, test_name());
    std::map<int, std::set<std::tuple<int, int, int>>> colours;  // triangle -> distinct GPU colours
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            std::size_t i = std::size_t(y) * 128 + x;
            if (r.ref.triangle[i] < 0 || r.ref.ambiguous[i]) continue;
            const std::uint8_t* p = r.gpu.at(x, y);
            colours[r.ref.triangle[i]].insert({p[0], p[1], p[2]});
        }
    EXPECT_GT(colours.size(), 40u) << "many triangles visible";
    int multi = 0;
    for (auto& [tri, set] : colours) multi += set.size() > 1;
    EXPECT_EQ(multi, 0) << "every triangle has exactly one colour";

    // And the triangles really differ from each other (a faceted look).
    std::set<std::tuple<int, int, int>> all;
    for (auto& [tri, set] : colours) all.insert(*set.begin());
    EXPECT_GT(all.size(), colours.size() / 3);
}

TEST_F(GlImages, TexturesMultiplyTheLighting) {
    // A 4x4 texture stretched over the plane: magnified, so the GPU samples
    // the base level bilinearly, exactly what the CPU reference does.
    Image tex(4, 4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            std::uint8_t* p = tex.at(x, y);
            p[0] = std::uint8_t(60 * x + 40), p[1] = std::uint8_t(60 * y + 40), p[2] = std::uint8_t((x + y) % 2 ? 220 : 90);
            p[3] = 255;
        }
    std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
    std::string path = std::string(LIGHTLAB_TEST_OUT) + "/texture-4x4.png";
    write_png(tex, path);
    Scene scene = plane_scene(4);
    scene.camera.eye = {0.0f, 2.2f, 0.8f};
    scene.objects[0].material.texture = path;
    for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
        expect_matches_reference(render_both(scene, {m, TermSet::ADS, SpecularModel::Phong, {}}, 96, 96),
                                 test_name() + "_" + to_string(m), kTextured);
}

TEST_F(GlImages, SeveralLightsAddUp) {
    Scene scene = sphere_scene(LightType::Point, 32, 16);
    for (int i = 0; i < 8; ++i) {
        Light l;
        l.type = i % 2 ? LightType::Directional : LightType::Point;
        float a = i * 0.785f;
        l.position = {3 * std::cos(a), 1.5f, 3 * std::sin(a)};
        l.direction = -l.position;
        l.diffuse = glm::vec3(0.1f + 0.02f * i, 0.12f, 0.1f);
        l.specular = glm::vec3(0.2f);
        l.enabled = i != 5;  // one switched off
        scene.lights.push_back(l);
    }
    expect_matches_reference(render_both(scene, ViewSettings::from_scene(scene), 96, 96), test_name());
}

TEST_F(GlImages, MultisamplingSmoothsEdgesOnly) {
    Scene scene = sphere_scene(LightType::Point, 48, 24);
    ViewSettings v = ViewSettings::from_scene(scene);
    renderer().sync(scene);
    Image one = render_view(renderer(), scene, v, 96, 96, 0);
    Image four = render_view(renderer(), scene, v, 96, 96, 4);
    DiffStats d = diff_images(one, four, {});
    EXPECT_GT(d.max, 20) << "silhouette pixels are blended with MSAA";
    EXPECT_LT(d.mean, 2.0) << "interior pixels are the same";
}
