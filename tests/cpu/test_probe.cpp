// The pixel probe: it shows what the CPU reference draws at that pixel (one
// code path), and its numbers are the lab's equation at the right point with
// the right n, checked on scenes whose answers are known.
#include "reference/rasterizer.hpp"
#include "ui/probe.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace lightlab;

namespace {

std::vector<ObjectGeometry> geometry_of(const Scene& s) {
    std::vector<ObjectGeometry> g;
    for (const Object& o : s.objects) g.push_back(build_geometry(s, o));
    return g;
}

Scene sphere_scene(int slices = 24, int stacks = 12) {
    Scene s;
    s.camera.eye = {0.0f, 0.6f, 3.2f};
    Light l;
    l.position = {2.0f, 2.5f, 2.0f};
    l.attenuation = {1.0f, 0.05f, 0.01f};
    s.lights.push_back(l);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {-1.0f, -1.2f, -0.8f};
    sun.diffuse = glm::vec3(0.3f);
    s.lights.push_back(sun);
    Object o;
    o.shape = ShapeKind::Sphere;
    o.params.slices = slices;
    o.params.stacks = stacks;
    o.has_material = true;
    o.material.lighting.ambient = {0.4f, 0.3f, 0.2f};
    o.material.lighting.diffuse = {0.7f, 0.45f, 0.25f};
    o.material.lighting.specular = {0.3f, 0.8f, 0.3f};
    s.objects.push_back(o);
    return s;
}

// A plane facing up, the camera looking at its centre, a light 1 above it.
Scene plane_scene() {
    Scene s;
    s.camera.eye = {0.0f, 3.0f, 3.0f};
    s.ambient = glm::vec3(0.1f);
    Light l;
    l.position = {0.0f, 1.0f, 0.0f};
    s.lights.push_back(l);
    Object o;
    o.shape = ShapeKind::Plane;
    o.params.size = 4.0f;
    o.params.subdivisions = 3;  // odd: no vertex at the centre
    o.has_material = true;
    o.material.lighting.diffuse = glm::vec3(0.5f);
    o.material.lighting.shininess = 30.0f;
    s.objects.push_back(o);
    return s;
}

using lightlab::test::expect_near;

class EveryMode : public ::testing::TestWithParam<ShadingMode> {};

}  // namespace

TEST_P(EveryMode, ProbeShowsWhatTheReferenceDraws) {
    Scene scene = sphere_scene();
    auto geometry = geometry_of(scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    view.shading = GetParam();
    const int W = 40, H = 32;
    ReferenceOptions opt;
    opt.width = W;
    opt.height = H;
    ReferenceImage ref = render_reference(scene, geometry, view, opt);
    Image img = ref.to_image();
    TextureCache textures;  // kept across the probes, as the window keeps it
    int hits = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            std::size_t i = std::size_t(y) * W + x;
            auto p = probe_pixel(scene, geometry, view, W, H, x, y, &textures);
            ASSERT_EQ(p.has_value(), bool(ref.covered[i])) << x << "," << y;
            if (!p) continue;
            ++hits;
            for (int c = 0; c < 3; ++c) ASSERT_EQ(p->color8[c], img.at(x, y)[c]) << x << "," << y;
            EXPECT_EQ(p->near_edge, bool(ref.ambiguous[i]));
            EXPECT_EQ(p->x, x);
            EXPECT_EQ(p->y, y);
        }
    EXPECT_GT(hits, W * H / 4);
}

TEST_P(EveryMode, NumbersAddUpToTheColour) {
    Scene scene = sphere_scene();
    auto geometry = geometry_of(scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    view.shading = GetParam();
    auto p = probe_pixel(scene, geometry, view, 64, 64, 27, 25);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->weights.x + p->weights.y + p->weights.z, 1.0f, 1e-5f);
    for (int i = 0; i < 3; ++i) EXPECT_GE(p->weights[i], -1e-6f);
    const ProbeEvaluation& e = p->at_point;
    ASSERT_EQ(e.lights.size(), 2u);
    glm::vec3 sum = e.ambient;
    for (const ProbeLight& l : e.lights) sum += l.terms.diffuse + l.terms.specular;
    expect_near(sum, e.lit, 1e-5f, "ambient + diffuse + specular");
    expect_near(e.lit, p->lit, 1e-5f, "the fragment's colour before the texture");
    expect_near(glm::clamp(p->lit * p->texel, 0.0f, 1.0f), p->color, 1e-6f, "final colour");
    expect_near(e.ambient, scene.ambient * scene.objects[0].material.lighting.ambient, 1e-6f, "La * Ka");
    // The surface point is on the unit sphere (up to the tessellation's chord).
    EXPECT_NEAR(glm::length(p->position_world), 1.0f, 0.02f);
    if (GetParam() == ShadingMode::Gouraud) {
        glm::vec3 mixed = p->vertices[0].lit * p->weights[0] + p->vertices[1].lit * p->weights[1] +
                          p->vertices[2].lit * p->weights[2];
        expect_near(mixed, p->lit, 1e-5f, "Gouraud: the vertex colours interpolated");
        for (const ProbeEvaluation& v : p->vertices) EXPECT_NEAR(glm::length(v.position_world), 1.0f, 1e-5f);
    } else {
        EXPECT_NEAR(glm::length(e.normal), 1.0f, 1e-5f);
        for (const ProbeLight& l : e.lights) {
            EXPECT_NEAR(l.terms.di, glm::clamp(glm::dot(l.terms.to_light, e.normal), 0.0f, 1.0f), 1e-6f);
            if (l.terms.di > 0)
                expect_near(l.terms.mirror, glm::reflect(-l.terms.to_light, e.normal), 1e-5f, "r");
        }
    }
    if (GetParam() == ShadingMode::Flat) {
        const auto& v = p->vertices;
        glm::vec3 n = glm::normalize(glm::cross(v[1].position_world - v[0].position_world,
                                                v[2].position_world - v[0].position_world));
        expect_near(e.normal, n, 1e-5f, "flat: the face normal");
        expect_near(e.position_world, (v[0].position_world + v[1].position_world + v[2].position_world) / 3.0f,
                    1e-5f, "flat: at the triangle's centre");
    }
    if (GetParam() == ShadingMode::Phong) {
        expect_near(e.position_world, p->position_world, 0.0f, "phong: at the pixel's point");
        // The interpolated normal of a fine sphere is nearly the radius.
        expect_near(e.normal, glm::normalize(p->position_world), 0.03f, "phong: n");
    }
}

INSTANTIATE_TEST_SUITE_P(Probe, EveryMode,
                         ::testing::Values(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong),
                         [](const auto& param_info) { return std::string(to_string(param_info.param)); });

TEST(Probe, KnownAnswersAtThePlaneCentre) {
    Scene scene = plane_scene();
    auto geometry = geometry_of(scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    // Odd size: the middle pixel's centre is the image centre, where the
    // camera looks at the origin.
    auto p = probe_pixel(scene, geometry, view, 65, 65, 32, 32);
    ASSERT_TRUE(p);
    expect_near(p->position_world, glm::vec3(0.0f), 1e-4f, "the origin");
    const ProbeEvaluation& e = p->at_point;
    expect_near(e.normal, {0, 1, 0}, 1e-6f, "n");
    expect_near(e.to_eye, glm::normalize(glm::vec3(0, 3, 3)), 1e-4f, "e");
    ASSERT_EQ(e.lights.size(), 1u);
    const LightContribution& c = e.lights[0].terms;
    expect_near(c.to_light, {0, 1, 0}, 1e-4f, "toLight");
    EXPECT_NEAR(c.distance, 1.0f, 1e-4f);
    EXPECT_NEAR(c.attenuation, 1.0f, 1e-6f);
    EXPECT_NEAR(c.di, 1.0f, 1e-6f);
    expect_near(c.mirror, {0, 1, 0}, 1e-4f, "r");
    EXPECT_NEAR(c.si, std::pow(std::sqrt(0.5f), 30.0f), 1e-6f);  // cos 45 degrees, to the 30th
    expect_near(c.diffuse, glm::vec3(0.5f), 1e-5f, "Ld Kd di");
    expect_near(e.ambient, glm::vec3(0.1f), 1e-6f, "La Ka");

    view.specular_model = SpecularModel::Blinn;
    auto b = probe_pixel(scene, geometry, view, 65, 65, 32, 32);
    ASSERT_TRUE(b);
    expect_near(b->at_point.lights[0].terms.mirror, glm::normalize(glm::vec3(0, 1, 0) + glm::normalize(glm::vec3(0, 3, 3))),
                1e-4f, "h");
}

TEST(Probe, TheNearestSurfaceWins) {
    Scene scene = sphere_scene();
    Object front = scene.objects[0];
    front.transform.translate = {0.0f, 0.0f, 1.5f};  // between the camera and the first sphere
    front.transform.scale = glm::vec3(0.3f);
    scene.objects.push_back(front);
    auto geometry = geometry_of(scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    auto mid = probe_pixel(scene, geometry, view, 64, 64, 32, 31);
    ASSERT_TRUE(mid);
    EXPECT_EQ(mid->object, 1u) << "the small sphere in front";
    EXPECT_NEAR(glm::length(mid->position_world - glm::vec3(0.0f, 0.0f, 1.5f)), 0.3f, 0.01f) << "on its surface";
    auto side = probe_pixel(scene, geometry, view, 64, 64, 14, 32);
    ASSERT_TRUE(side);
    EXPECT_EQ(side->object, 0u);
}

TEST(Probe, BackgroundAndOutsideGiveNothing) {
    Scene scene = sphere_scene();
    auto geometry = geometry_of(scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    EXPECT_FALSE(probe_pixel(scene, geometry, view, 64, 64, 0, 0));
    EXPECT_FALSE(probe_pixel(scene, geometry, view, 64, 64, -1, 30));
    EXPECT_FALSE(probe_pixel(scene, geometry, view, 64, 64, 30, 64));
    EXPECT_FALSE(probe_pixel(scene, geometry, view, 0, 0, 0, 0));
    EXPECT_TRUE(probe_pixel(scene, geometry, view, 64, 64, 32, 32));
}

TEST(Probe, FalseColourViewsShowTheFactor) {
    Scene scene = plane_scene();
    auto geometry = geometry_of(scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    view.debug_view = DebugView::Di;
    auto di = probe_pixel(scene, geometry, view, 65, 65, 32, 32);
    ASSERT_TRUE(di);
    expect_near(di->color, glm::vec3(1.0f), 1e-5f, "di = 1 under the light");
    view.debug_view = DebugView::Si;
    auto si = probe_pixel(scene, geometry, view, 65, 65, 32, 32);
    ASSERT_TRUE(si);
    expect_near(si->color, glm::vec3(std::pow(std::sqrt(0.5f), 30.0f)), 1e-5f, "si");
    view.debug_view = DebugView::Normal;
    auto n = probe_pixel(scene, geometry, view, 65, 65, 32, 32);
    ASSERT_TRUE(n);
    expect_near(n->color, {0.5f, 1.0f, 0.5f}, 1e-6f, "n = +y as colour");
    // Terms a: the false colour still shows the factor (all three terms on).
    view.debug_view = DebugView::Di;
    view.terms = TermSet::A;
    auto di_a = probe_pixel(scene, geometry, view, 65, 65, 32, 32);
    ASSERT_TRUE(di_a);
    expect_near(di_a->color, glm::vec3(1.0f), 1e-5f, "di view with terms a");
}
