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
                       ::testing::Values(SpecularModel::Phong, SpecularModel::Blinn, SpecularModel::BlinnNormalized),
                       ::testing::Values(LightType::Point, LightType::Directional, LightType::Spot)),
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
    sync_scene(scene);
    Image one = render_view(renderer(), scene, v, 96, 96, 0);
    Image four = render_view(renderer(), scene, v, 96, 96, 4);
    DiffStats d = diff_images(one, four, {});
    EXPECT_GT(d.max, 20) << "silhouette pixels are blended with MSAA";
    EXPECT_LT(d.mean, 2.0) << "interior pixels are the same";
}

TEST_F(GlImages, SpotConeFallsOffSmoothlyBetweenItsAngles) {
    // A spot straight down onto a plane: full inside the inner cone, dark
    // outside the outer one, in between a smooth ramp.
    Scene scene = plane_scene(16);
    scene.camera.eye = {0.0f, 4.0f, 0.01f};
    scene.ambient = glm::vec3(0.0f);
    Light& l = scene.lights[0];
    l.type = LightType::Spot;
    l.position = {0.0f, 2.0f, 0.0f};
    l.direction = {0.0f, -1.0f, 0.0f};
    l.inner_cone_degrees = 15.0f;
    l.outer_cone_degrees = 30.0f;
    ViewSettings ad{ShadingMode::Phong, TermSet::AD, SpecularModel::Phong, {}};
    Rendered r = render_both(scene, ad, 96, 96);
    expect_matches_reference(r, test_name());
    // Along the image's middle row: bright centre, zero far out, monotonic in between.
    int y = 48, centre = r.gpu.at(48, y)[0];
    EXPECT_GT(centre, 100);
    EXPECT_EQ(r.gpu.at(2, y)[0], 0);
    int prev = centre;
    for (int x = 48; x < 96; ++x) {
        int v = r.gpu.at(x, y)[0];
        EXPECT_LE(v, prev + 1) << "x " << x;
        prev = v;
    }
}

TEST_F(GlImages, NormalizedBlinnKeepsHighlightEnergyAsShininessGrows) {
    // Plain Blinn's highlight gets smaller and no brighter as the exponent
    // grows; the normalized one gets smaller and brighter.
    auto peak = [](const Image& img) {
        int best = 0;
        for (std::size_t i = 0; i < img.pixels.size(); i += 3) best = std::max(best, int(img.pixels[i + 1]));
        return best;
    };
    Scene scene = sphere_scene(LightType::Directional, 64, 32);
    scene.objects[0].material.lighting.specular = glm::vec3(0.1f);
    scene.objects[0].material.lighting.diffuse = glm::vec3(0.0f);
    scene.ambient = glm::vec3(0.0f);
    int plain[2], normalized[2];
    float shininess[2] = {10.0f, 200.0f};
    for (int i = 0; i < 2; ++i) {
        scene.objects[0].material.lighting.shininess = shininess[i];
        Rendered p = render_both(scene, {ShadingMode::Phong, TermSet::ADS, SpecularModel::Blinn, {}}, 96, 96);
        Rendered n = render_both(scene, {ShadingMode::Phong, TermSet::ADS, SpecularModel::BlinnNormalized, {}}, 96, 96);
        expect_matches_reference(n, test_name() + "_" + std::to_string(i));
        plain[i] = peak(p.gpu);
        normalized[i] = peak(n.gpu);
    }
    EXPECT_LE(plain[1], plain[0] + 1);
    EXPECT_GT(normalized[1], normalized[0] * 3);
}

TEST_F(GlImages, SrgbPipelineDiffersFromLinearAsTheTransferCurveSays) {
    // A grey ramp texture on a plane lit at exactly 1: the linear pipeline
    // writes the texels as they are; the sRGB one decodes, lights, encodes,
    // so with light 1 it also returns the texel, but half the light gives
    // encode(0.5 * decode(t)), far brighter than the linear 0.5 * t.
    Image ramp(16, 1, 4);
    for (int x = 0; x < 16; ++x) {
        std::uint8_t v = std::uint8_t(x * 17);
        std::uint8_t* p = ramp.at(x, 0);
        p[0] = p[1] = p[2] = v;
        p[3] = 255;
    }
    std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
    std::string path = std::string(LIGHTLAB_TEST_OUT) + "/ramp.png";
    write_png(ramp, path);
    Scene scene = plane_scene(1);
    scene.camera.eye = {0.0f, 2.5f, 0.01f};
    scene.ambient = glm::vec3(0.5f);  // only ambient: exactly 0.5 * Ka everywhere
    scene.objects[0].material.texture = path;
    ViewSettings linear{ShadingMode::Phong, TermSet::A, SpecularModel::Phong, {}, DebugView::Shaded, Gamma::Linear};
    ViewSettings srgb = linear;
    srgb.gamma = Gamma::Srgb;
    Rendered l = render_both(scene, linear, 96, 96), s = render_both(scene, srgb, 96, 96);
    expect_matches_reference(l, test_name() + "_linear", kTextured);
    expect_matches_reference(s, test_name() + "_srgb", kTextured);
    // Every pixel darker in linear than in sRGB (same light, different curve).
    int brighter = 0, compared = 0;
    for (int x = 8; x < 88; ++x) {
        compared++;
        brighter += s.gpu.at(x, 48)[0] > l.gpu.at(x, 48)[0];
    }
    EXPECT_GE(brighter, compared - 8) << "all but the black end";

    // Numbers: a uniform texel of 136 at half light. Linear: 0.5 * 136 = 68;
    // sRGB: encode(0.5 * decode(136 / 255)) * 255 = 98.4.
    Image grey(4, 4, 4);
    for (std::size_t i = 0; i < grey.pixels.size(); i += 4)
        grey.pixels[i] = grey.pixels[i + 1] = grey.pixels[i + 2] = 136, grey.pixels[i + 3] = 255;
    std::string grey_path = std::string(LIGHTLAB_TEST_OUT) + "/grey136.png";
    write_png(grey, grey_path);
    scene.objects[0].material.texture = grey_path;
    int lc = render_both(scene, linear, 32, 32).gpu.at(16, 16)[0];
    int sc = render_both(scene, srgb, 32, 32).gpu.at(16, 16)[0];
    RecordProperty("linear_centre", lc);
    RecordProperty("srgb_centre", sc);
    EXPECT_EQ(lc, 68);
    EXPECT_NEAR(sc, 98, 1);
}

TEST_F(GlImages, TranslucentSurfacesBlendBackToFront) {
    // Two translucent spheres, one behind the other, in front of an opaque
    // plane: drawn after the plane, the far one first, depth writes off.
    Scene scene = sphere_scene(LightType::Point, 32, 16);
    scene.objects[0].material.lighting.opacity = 0.5f;
    Object back = scene.objects[0];
    back.transform.translate = {0.6f, 0.2f, -1.5f};
    back.material.lighting.diffuse = {0.1f, 0.3f, 0.9f};
    back.material.lighting.opacity = 0.6f;
    Object wall;
    wall.shape = ShapeKind::Plane;
    wall.params.size = 8.0f;
    wall.transform.translate = {0.0f, 0.0f, -3.0f};
    wall.transform.rotate_axis = {1, 0, 0};
    wall.transform.rotate_degrees = 90.0f;  // facing +z, the camera
    wall.has_material = true;
    wall.material.lighting.diffuse = {0.8f, 0.8f, 0.2f};
    // Scene order: the near sphere first, so a renderer that did not sort would be wrong.
    scene.objects.push_back(back);
    scene.objects.push_back(wall);
    ViewSettings v = ViewSettings::from_scene(scene);
    Rendered r = render_both(scene, v, 96, 96);
    // llvmpipe blends in 8-bit integer arithmetic with its own rounding (the
    // reference quantizes source, alpha and destination the same way but
    // rounds the products exactly): up to one level per blended layer.
    expect_matches_reference(r, test_name(), {0.5, 3, 0.5});

    // The near sphere's centre shows both what is behind it and itself.
    Scene opaque = scene;
    for (Object& o : opaque.objects) o.material.lighting.opacity = 1.0f;
    Rendered o = render_both(opaque, v, 96, 96);
    EXPECT_GT(diff_images(r.gpu, o.gpu, {}).mean, 5.0);

}

TEST_F(GlImages, UnlitEmissionIgnoresTheLights) {
    Scene scene = sphere_scene(LightType::Point, 32, 16);
    Material& m = scene.objects[0].material.lighting;
    m.unlit = true;
    m.emission = {0.2f, 0.5f, 1.0f};
    Rendered r = render_both(scene, ViewSettings::from_scene(scene), 64, 64);
    expect_matches_reference(r, test_name());
    const std::uint8_t* centre = r.gpu.at(32, 32);
    EXPECT_EQ(centre[0], 51);
    EXPECT_EQ(centre[1], 128);
    EXPECT_EQ(centre[2], 255);
}
