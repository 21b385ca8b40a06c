// The renderer's specialised programs (shaders/switches.glsl: every view
// and material switch a constant, and for a few lights their counts) against
// the generic ones (every switch a uniform), and the light counts changing
// without a compile when specialisation is deferred (the window's setting).
#include "gl_test_support.hpp"

#include <filesystem>
#include <thread>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlSpecialisation : public GlTest {
protected:
    void TearDown() override {
        renderer().set_specialised_programs(true);
        renderer().set_specialisation_delay(std::chrono::milliseconds(0));
        GlTest::TearDown();
    }
};

Image solid(glm::vec3 c) {
    Image img(4, 4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            std::uint8_t* p = img.at(x, y);
            for (int i = 0; i < 3; ++i) p[i] = std::uint8_t(c[i] * 255.0f);
            p[3] = 255;
        }
    return img;
}

// Every kind of light (one of them off, one casting shadows) over a floor
// with all four lighting maps, a textured sphere and an unlit ball.
Scene mixed_scene() {
    Scene s = plane_scene(8);
    s.camera.eye = {0.0f, 2.5f, 2.6f};
    s.camera.target = {0.0f, 0.2f, 0.0f};
    s.objects[0].material.maps.diffuse = save_test_png(solid({0.9f, 0.7f, 0.5f}), "spec-diffuse.png");
    s.objects[0].material.maps.specular = save_test_png(solid({0.5f, 0.5f, 0.5f}), "spec-specular.png");
    s.objects[0].material.maps.emission = save_test_png(solid({0.05f, 0.0f, 0.1f}), "spec-emission.png");
    s.objects[0].material.maps.normal = save_test_png(solid({0.5f, 0.6f, 0.9f}), "spec-normal.png");
    Object ball;
    ball.shape = ShapeKind::Sphere;
    ball.params.radius = 0.4f;
    ball.transform.translate = {-0.3f, 0.4f, 0.1f};
    ball.has_material = true;
    ball.material.texture = save_test_png(solid({0.8f, 0.9f, 0.6f}), "spec-texture.png");
    s.objects.push_back(ball);
    Object glow = ball;
    glow.transform.translate = {0.6f, 0.3f, -0.3f};
    glow.params.radius = 0.2f;
    glow.material.texture.clear();
    glow.material.lighting.unlit = true;
    glow.material.lighting.emission = {0.2f, 0.4f, 0.9f};
    s.objects.push_back(glow);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.5f, 2.0f, 0.8f};
    spot.direction = {-0.3f, -1.0f, -0.3f};
    spot.inner_cone_degrees = 20.0f;
    spot.outer_cone_degrees = 35.0f;
    spot.diffuse = spot.specular = glm::vec3(0.5f);
    spot.cast_shadows = true;
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {0.4f, -1.0f, -0.2f};
    sun.diffuse = sun.specular = glm::vec3(0.2f);
    Light off = s.lights[0];
    off.enabled = false;
    off.diffuse = glm::vec3(1.0f);
    s.lights[0].diffuse *= 0.5f;
    s.lights.insert(s.lights.begin(), spot);  // the shadow light first in the scene, not only in the packing
    s.lights.push_back(sun);
    s.lights.push_back(off);
    return s;
}

std::vector<ViewSettings> views_of(const Scene& s) {
    ViewSettings base = ViewSettings::from_scene(s);
    std::vector<ViewSettings> views;
    for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
        for (TermSet t : {TermSet::A, TermSet::AD, TermSet::ADS}) {
            ViewSettings v = base;
            v.shading = m;
            v.terms = t;
            views.push_back(v);
        }
    for (SpecularModel model : {SpecularModel::Blinn, SpecularModel::BlinnNormalized}) {
        ViewSettings v = base;
        v.specular_model = model;
        views.push_back(v);
    }
    for (DebugView d : {DebugView::Di, DebugView::Si, DebugView::Normal}) {
        ViewSettings v = base;
        v.debug_view = d;
        views.push_back(v);
    }
    ViewSettings srgb = base;
    srgb.gamma = Gamma::Srgb;
    views.push_back(srgb);
    ViewSettings flat_normals = base;
    flat_normals.normal_maps = false;
    flat_normals.shadows = false;
    views.push_back(flat_normals);
    ViewSettings pitfalls = base;
    pitfalls.pitfalls.specular_without_gate = pitfalls.pitfalls.no_renormalize = true;
    pitfalls.pitfalls.normal_w1 = true;
    views.push_back(pitfalls);
    return views;
}

}  // namespace

// The same equations either way: constants only remove what a switch turns
// off, and both sum the lights in one order, so the images agree to the level.
TEST_F(GlSpecialisation, SpecialisedProgramsDrawWhatTheGenericOnesDraw) {
    Scene s = mixed_scene();
    Renderer& r = renderer();
    sync_scene(r, s);
    int index = 0;
    for (const ViewSettings& v : views_of(s)) {
        r.set_specialised_programs(true);
        Image special = render_view(r, s, v, 96, 72, 0);
        r.set_specialised_programs(false);
        Image generic = render_view(r, s, v, 96, 72, 0);
        DiffStats d = diff_images(special, generic, {});
        const std::string name = "view" + std::to_string(index++);
        EXPECT_LE(d.max, 1) << name;
        EXPECT_LT(d.mean, 0.02) << name;
        if (HasFailure()) write_failure_images(name, special, generic, {});
    }
}

// The same scene against the CPU reference through the specialised programs
// (the other GL image tests cover single kinds of light; here they mix).
TEST_F(GlSpecialisation, MixedLightsMatchTheReference) {
    Scene s = mixed_scene();
    s.objects[0].material.maps = {};  // the reference samples base mip levels: no minified maps
    s.objects[1].material.texture.clear();
    s.lights[0].cast_shadows = false;  // shadow edges: test_gl_shadows.cpp
    ViewSettings v = ViewSettings::from_scene(s);
    expect_matches_reference(render_both(s, v, 96, 72), "mixed-lights");
}

// With a delay (the window's setting), lights come and go without a single
// compile: the program that reads the counts from a uniform draws, and its
// images are the reference's.
TEST_F(GlSpecialisation, LightCountChangesWithoutCompilingWhenDeferred) {
    Renderer& r = renderer();
    r.set_specialisation_delay(std::chrono::hours(1));
    Scene s = sphere_scene(LightType::Point);
    ViewSettings v = ViewSettings::from_scene(s);
    expect_matches_reference(render_both(s, v, 64, 64), "one light");  // compiles this view's program
    const std::size_t programs = r.compiled_programs();
    const Light first = s.lights[0];
    for (int n = 2; n <= 12; ++n) {
        Light l = first;
        l.position.x -= 0.4f * float(n);
        l.diffuse = glm::vec3(0.3f / float(n));
        l.type = n % 3 == 0 ? LightType::Directional : n % 3 == 1 ? LightType::Spot : LightType::Point;
        l.inner_cone_degrees = 25.0f;
        l.outer_cone_degrees = 40.0f;
        s.lights.push_back(l);
        expect_matches_reference(render_both(s, v, 64, 64), std::to_string(n) + " lights");
        EXPECT_FALSE(r.last_draw_fixed_light_counts());
    }
    s.lights.resize(1);
    render_both(s, v, 64, 64);
    EXPECT_EQ(r.compiled_programs(), programs) << "a light added or removed compiled a program";
}

// Once the lights have stayed as they are for the delay, the program with
// the counts fixed takes over; it draws the same image.
TEST_F(GlSpecialisation, FixedCountProgramTakesOverAfterTheDelay) {
    Renderer& r = renderer();
    r.set_specialisation_delay(std::chrono::milliseconds(150));
    Scene s = sphere_scene(LightType::Spot);
    s.lights.push_back(sphere_scene(LightType::Directional).lights[0]);
    s.lights.back().diffuse *= 0.3f;
    ViewSettings v = ViewSettings::from_scene(s);
    sync_scene(r, s);
    Image before = render_view(r, s, v, 64, 64, 0);
    EXPECT_FALSE(r.last_draw_fixed_light_counts());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    Image after = render_view(r, s, v, 64, 64, 0);
    EXPECT_TRUE(r.last_draw_fixed_light_counts());
    EXPECT_LE(diff_images(before, after, {}).max, 1);
    r.set_specialisation_delay(std::chrono::milliseconds(0));
    s.lights.push_back(s.lights[0]);  // without a delay: fixed at once
    s.lights.back().position.x = -2.0f;
    render_view(r, s, v, 64, 64, 0);
    EXPECT_TRUE(r.last_draw_fixed_light_counts());
}

// Whether any light has a finite range is fixed in the program too (without
// one, range_window() is 1 and its code goes). Giving a light a range, or
// taking it away, is a layout change like a light added: deferred in the
// window, and each program draws the reference's image.
TEST_F(GlSpecialisation, AFiniteRangeGivenOrTakenAwayIsFixedAfterTheDelay) {
    Renderer& r = renderer();
    Scene s = sphere_scene(LightType::Point);
    s.lights.push_back(s.lights[0]);
    s.lights[1].position = {-1.5f, 1.0f, 1.5f};
    ViewSettings v = ViewSettings::from_scene(s);
    r.set_specialisation_delay(std::chrono::hours(1));
    render_both(s, v, 64, 64);  // the window's start: the counts read from uniforms
    r.set_specialisation_delay(std::chrono::milliseconds(0));
    expect_matches_reference(render_both(s, v, 64, 64), "unlimited");
    EXPECT_TRUE(r.last_draw_fixed_light_counts());

    r.set_specialisation_delay(std::chrono::hours(1));
    const std::size_t programs = r.compiled_programs();
    s.lights[1].range = 2.5f;  // cuts off part of the sphere
    Image ranged = render_both(s, v, 64, 64).gpu;
    expect_matches_reference(render_both(s, v, 64, 64), "ranged, deferred");
    EXPECT_FALSE(r.last_draw_fixed_light_counts()) << "the change is deferred";
    EXPECT_EQ(r.compiled_programs(), programs) << "a range given compiled a program";

    r.set_specialisation_delay(std::chrono::milliseconds(0));
    Rendered fixed = render_both(s, v, 64, 64);
    expect_matches_reference(fixed, "ranged, fixed");
    EXPECT_TRUE(r.last_draw_fixed_light_counts());
    EXPECT_LE(diff_images(ranged, fixed.gpu, {}).max, 1);
    s.lights[1].range = 0.0f;
    Image unlimited = render_both(s, v, 64, 64).gpu;
    EXPECT_GT(diff_images(unlimited, fixed.gpu, {}).max, 10) << "the range shows";
}

// With the light counts fixed, each kind's slots are written out for
// lighting.glsl to unroll its loops with (SwiftShader runs a loop to
// constant ends as a loop); more lights than kMaxFixedLights keep the loops.
TEST(ProgramDefines, FixedEndsWriteOutEachKindsSlots) {
    LightLayout l;
    l.count = 6;
    l.ends = {1, 3, 4, 6};  // the shadow light, two points, a spot, two directionals
    const std::string d = program_defines(layout_key(l));
    EXPECT_NE(d.find("#define FIXED_LIGHT_ENDS 1, 3, 4, 6\n"), std::string::npos) << d;
    EXPECT_NE(d.find("#define FIXED_POINT_SLOTS(F) F(1) F(2)\n"), std::string::npos) << d;
    EXPECT_NE(d.find("#define FIXED_SPOT_SLOTS(F) F(3)\n"), std::string::npos) << d;
    EXPECT_NE(d.find("#define FIXED_DIRECTIONAL_SLOTS(F) F(4) F(5)\n"), std::string::npos) << d;
    l.ends = {0, 0, 0, 2};
    l.count = 2;
    const std::string none = program_defines(layout_key(l));
    EXPECT_NE(none.find("#define FIXED_POINT_SLOTS(F)\n"), std::string::npos) << none;
    l.count = kMaxFixedLights + 1;
    l.ends = {0, kMaxFixedLights + 1, kMaxFixedLights + 1, kMaxFixedLights + 1};
    EXPECT_EQ(program_defines(layout_key(l)).find("FIXED_POINT_SLOTS"), std::string::npos);
}
