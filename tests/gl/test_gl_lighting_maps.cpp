// Lighting maps (diffuse, specular, emission) and normal mapping, against
// the CPU reference. The maps are small and stretched over the plane, so
// the GPU samples their base level (magnification), as the reference does.
#include "gl_test_support.hpp"

#include "scene/shapes.hpp"

#include <cmath>
#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlLightingMaps : public GlTest {};

Image pattern(int size, auto texel) {
    Image img(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec3 c = texel(x, y);
            std::uint8_t* p = img.at(x, y);
            for (int i = 0; i < 3; ++i) p[i] = std::uint8_t(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255));
            p[3] = 255;
        }
    return img;
}

// Bumps: normals tilted in a 4x4 pattern (tangent space, encoded * 0.5 + 0.5).
Image bump_map() {
    return pattern(8, [](int x, int y) {
        glm::vec3 n = glm::normalize(glm::vec3((x % 4) - 1.5f, (y % 4) - 1.5f, 3.0f) * glm::vec3(0.5f, 0.5f, 1.0f));
        return n * 0.5f + 0.5f;
    });
}

Scene map_scene() {
    Scene s = plane_scene(4);
    s.camera.eye = {0.0f, 2.2f, 1.2f};
    s.lights[0].position = {0.6f, 1.0f, 0.4f};
    return s;
}

// Texel steps of up to 255 levels: llvmpipe's 8-bit filter weights (see
// kTextured in test_gl_images.cpp); lit normals add pow()'s rounding.
void expect_close(const Rendered& r, const std::string& name, int max_levels = 4) {
    auto mask = comparable_mask(r.ref);
    Image expected = r.ref.to_image();
    DiffStats d = diff_images(r.gpu, expected, mask);
    std::printf("%s: mean %.3f, max %d\n", name.c_str(), d.mean, d.max);
    EXPECT_LT(d.mean, 0.8) << name;
    EXPECT_LE(d.max, max_levels) << name;
    EXPECT_LE(d.p99, 3) << name;
    if (::testing::Test::HasFailure()) write_failure_images(name, r.gpu, expected, mask);
}

}  // namespace

TEST_F(GlLightingMaps, DiffuseSpecularAndEmissionMapsVaryTheMaterial) {
    Scene scene = map_scene();
    MaterialMaps& m = scene.objects[0].material.maps;
    m.diffuse = save_test_png(pattern(4, [](int x, int y) { return glm::vec3(x / 3.0f, y / 3.0f, 0.5f); }), "diffuse4.png");
    m.specular = save_test_png(pattern(4, [](int x, int) { return glm::vec3(x % 2 ? 1.0f : 0.1f); }), "specular4.png");
    m.emission = save_test_png(pattern(4, [](int x, int y) { return glm::vec3((x + y) % 3 == 0 ? 0.3f : 0.0f, 0, 0); }),
                      "emission4.png");
    ViewSettings v{ShadingMode::Phong, TermSet::ADS, SpecularModel::Phong, {}};
    Rendered r = render_both(scene, v, 96, 96);
    expect_close(r, test_name());
    // Without the maps the plane is different: they really apply.
    Scene plain = map_scene();
    EXPECT_GT(diff_images(r.gpu, render_both(plain, v, 96, 96).gpu, {}).mean, 10.0);
}

TEST_F(GlLightingMaps, NormalMapBendsTheLightingAndCanBeSwitchedOff) {
    Scene scene = map_scene();
    scene.objects[0].material.maps.normal = save_test_png(bump_map(), "bumps8.png");
    ViewSettings on{ShadingMode::Phong, TermSet::ADS, SpecularModel::Phong, {}};
    Rendered bumpy = render_both(scene, on, 96, 96);
    // A normal from 8-bit-weighted texels, then raised to the 30th power by
    // the specular term: a few highlight pixels move by up to 8 levels.
    expect_close(bumpy, test_name() + "_on", 8);
    ViewSettings off = on;
    off.normal_maps = false;
    Rendered flat = render_both(scene, off, 96, 96);
    Rendered plain = render_both(map_scene(), on, 96, 96);
    EXPECT_EQ(diff_images(flat.gpu, plain.gpu, {}).max, 0) << "switched off: the plane without its map";
    EXPECT_GT(diff_images(bumpy.gpu, plain.gpu, {}).mean, 3.0) << "the bumps change the shading";
}

TEST_F(GlLightingMaps, TangentsFollowTheUvLayout) {
    Mesh plane = make_plane(2.0f, 2);
    compute_tangents(plane);
    for (const Vertex& v : plane.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);  // u runs along +x on the plane
        EXPECT_EQ(std::abs(v.tangent.w), 1.0f);
    }
}
