// The overlays on the GPU: drawn with the scene's camera where the maths
// says (pixels at projected points), depth-tested against the scene (no
// normal shows through a sphere in front of it), and nothing drawn when all
// are off.
#include "gl_test_support.hpp"

#include "gpu/framebuffer.hpp"
#include "gpu/overlay_renderer.hpp"
#include "scene/shapes.hpp"

#include <cmath>
#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlOverlays : public GlTest {
protected:
    void SetUp() override { overlays_ = std::make_unique<OverlayRenderer>(shader_dir()); }
    void TearDown() override {
        if (HasFailure()) {  // what the test looked at, for the reader
            std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
            for (std::size_t i = 0; i < shots_.size(); ++i)
                write_png(shots_[i], std::string(LIGHTLAB_TEST_OUT) + "/" + test_name() + "-" + std::to_string(i) + ".png");
        }
        overlays_.reset();
        GlTest::TearDown();
    }

    Image render(const Scene& scene, const OverlaySettings& settings, const std::optional<ProbeResult>& probe = {}) {
        const ViewSettings view = ViewSettings::from_scene(scene);
        sync_scene(scene);
        geometry_.clear();
        for (const Object& o : scene.objects) geometry_.push_back(build_geometry(scene, o));
        Framebuffer target(W, H, 0);
        target.bind();
        renderer().draw(scene, view, {0, 0, W, H});
        overlays_->draw(scene, geometry_, view, settings, {0, 0, W, H}, probe);
        Image img = target.read_rgb();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        shots_.push_back(img);
        return img;
    }

    // Pixel (y from the top) a world point projects to.
    glm::ivec2 project(const Scene& s, const glm::vec3& p) const {
        glm::vec4 c = s.camera.projection(float(W) / float(H)) * s.camera.view() * glm::vec4(p, 1.0f);
        glm::vec3 ndc = glm::vec3(c) / c.w;
        int x = int(std::floor((ndc.x * 0.5f + 0.5f) * W));
        int y = int(std::floor((ndc.y * 0.5f + 0.5f) * H));
        return {x, H - 1 - y};
    }

    static bool is(const std::uint8_t* p, const glm::vec3& colour) {
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(p[c]) - int(std::lround(colour[c] * 255.0f))) > 1) return false;
        return true;
    }

    // `colour` within `radius` pixels of `at`.
    static bool colour_near(const Image& img, glm::ivec2 at, const glm::vec3& colour, int radius = 1) {
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
                int x = at.x + dx, y = at.y + dy;
                if (x >= 0 && y >= 0 && x < img.width && y < img.height && is(img.at(x, y), colour)) return true;
            }
        return false;
    }

    static int count(const Image& img, const glm::vec3& colour) {
        int n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) n += is(img.at(x, y), colour);
        return n;
    }

    static OverlaySettings none() {
        OverlaySettings s;
        s.lights = false;
        s.probe_arrows = false;
        return s;
    }

    static constexpr int W = 128, H = 96;
    std::unique_ptr<OverlayRenderer> overlays_;
    std::vector<ObjectGeometry> geometry_;
    std::vector<Image> shots_;
};

}  // namespace

TEST_F(GlOverlays, AllOffLeavesTheSceneAsItWas) {
    Scene scene = sphere_scene(LightType::Point, 24, 12);
    sync_scene(scene);
    Image plain = render_view(renderer(), scene, ViewSettings::from_scene(scene), W, H, 0);
    Image with = render(scene, none());
    EXPECT_EQ(diff_images(plain, with, {}).max, 0);
}

TEST_F(GlOverlays, NormalsAreHiddenBehindObjects) {
    // The floor's vertex normals, and a wall standing across the floor's far
    // half: the normals behind the wall must not show through it. The wall's
    // own four vertices (and so its normals) lie far outside the view.
    Scene scene = plane_scene(16);
    Object wall;
    wall.shape = ShapeKind::Plane;
    wall.params.size = 20.0f;
    wall.params.subdivisions = 1;
    wall.transform.rotate_axis = {1.0f, 0.0f, 0.0f};
    wall.transform.rotate_degrees = 90.0f;  // normal +y -> +z, facing the camera
    wall.transform.translate = {0.0f, 0.0f, -0.5f};
    scene.objects.push_back(wall);
    OverlaySettings s = none();
    s.vertex_normals = true;
    s.normal_length = 0.3f;
    Image img = render(scene, s);

    // Wall pixels above y = 0.4 on the wall: no normal in front of the wall
    // reaches that high (they are 0.3 long), every one behind it would.
    Rendered ref = render_both(scene, ViewSettings::from_scene(scene), W, H);
    const int floor_triangles = 6 * 16 * 16 / 3;
    const int top_row = project(scene, {0.0f, 0.4f, -0.5f}).y;
    int on_wall = 0, wall_pixels = 0;
    for (int y = 0; y < top_row; ++y)
        for (int x = 0; x < W; ++x) {
            std::size_t i = std::size_t(y) * W + x;
            if (ref.ref.triangle[i] < floor_triangles || ref.ref.ambiguous[i]) continue;
            ++wall_pixels;
            on_wall += is(img.at(x, y), s.vertex_normal_colour);
        }
    EXPECT_GT(wall_pixels, 1000);
    EXPECT_EQ(on_wall, 0) << "normal lines drawn over the wall in front of them";
    EXPECT_GT(count(img, s.vertex_normal_colour), 200) << "the floor's other normals are drawn";
    // A normal in plain sight, at the floor vertex (1, 0, 1), half-way up.
    EXPECT_TRUE(colour_near(img, project(scene, {1.0f, 0.15f, 1.0f}), s.vertex_normal_colour));
}

TEST_F(GlOverlays, FaceNormalsAndWireframeLieWhereTheMeshIs) {
    Scene scene = plane_scene(4);  // grid lines every unit, x and z in [-2, 2]
    OverlaySettings s = none();
    s.wireframe = true;
    Image wire = render(scene, s);
    EXPECT_EQ(count(render(scene, none()), s.wireframe_colour), 0);
    for (glm::vec3 p : {glm::vec3(0.0f, 0.0f, 0.5f), glm::vec3(-1.0f, 0.0f, 1.5f), glm::vec3(0.5f, 0.0f, 1.0f)})
        EXPECT_TRUE(colour_near(wire, project(scene, p), s.wireframe_colour)) << p.x << "," << p.z;
    // Inside a quad's triangle, away from every edge, the surface shows.
    EXPECT_FALSE(colour_near(wire, project(scene, {0.3f, 0.0f, 1.6f}), s.wireframe_colour, 0));

    s = none();
    s.face_normals = true;
    s.normal_length = 0.4f;
    Image faces = render(scene, s);
    // Every triangle's normal rises straight up from its centre.
    Mesh plane = make_plane(4.0f, 4);
    int found = 0, in_view = 0;
    for (std::size_t t = 0; t < plane.indices.size(); t += 3) {
        glm::vec3 centre = (plane.vertices[plane.indices[t]].position + plane.vertices[plane.indices[t + 1]].position +
                            plane.vertices[plane.indices[t + 2]].position) / 3.0f;
        glm::ivec2 at = project(scene, centre + glm::vec3(0.0f, 0.2f, 0.0f));
        if (at.x < 3 || at.y < 3 || at.x >= W - 3 || at.y >= H - 3) continue;  // at the view's border
        ++in_view;
        found += colour_near(faces, at, s.face_normal_colour, 2);
    }
    EXPECT_GT(in_view, 24);
    EXPECT_EQ(found, in_view) << "every triangle in view has its normal";
}

TEST_F(GlOverlays, LightsAreDrawnInTheirColour) {
    Scene scene = sphere_scene(LightType::Point, 24, 12);
    scene.lights[0].position = {-1.4f, 0.8f, 0.5f};  // in view, beside the sphere
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {-1.0f, 0.0f, 0.0f};
    sun.diffuse = {0.2f, 0.9f, 0.3f};
    scene.lights.push_back(sun);
    OverlaySettings s = none();
    s.lights = true;
    s.light_radius = 0.1f;
    s.light_arrow_length = 0.8f;
    Image img = render(scene, s);
    EXPECT_TRUE(colour_near(img, project(scene, scene.lights[0].position), scene.lights[0].diffuse, 0));
    EXPECT_GT(count(img, scene.lights[0].diffuse), 10) << "a small sphere, not a dot";
    // The sun's arrow points along -x at the target and ends 0.8 short of
    // it: its shaft runs from x = 1.6 to 0.96, its head is inside the sphere.
    EXPECT_TRUE(colour_near(img, project(scene, {1.3f, 0.0f, 0.0f}), sun.diffuse));
}

TEST_F(GlOverlays, ProbeArrowsPointAlongItsVectors) {
    Scene scene = plane_scene(8);
    scene.lights[0].position = {1.0f, 1.0f, 0.0f};  // toLight at 45 degrees, r mirrored
    ViewSettings view = ViewSettings::from_scene(scene);
    std::vector<ObjectGeometry> geometry;
    for (const Object& o : scene.objects) geometry.push_back(build_geometry(scene, o));
    auto probe = probe_pixel(scene, geometry, view, 65, 65, 32, 32);  // the plane's centre
    ASSERT_TRUE(probe);
    OverlaySettings s = none();
    s.probe_arrows = true;
    s.arrow_length = 0.6f;
    Image img = render(scene, s, probe);
    const glm::vec3 o = probe->at_point.position_world;
    const float half = 0.5f * s.arrow_length * 0.8f;  // half the shaft (the head is the last fifth)
    EXPECT_TRUE(colour_near(img, project(scene, o + glm::vec3(0, 1, 0) * half), kArrowNormal)) << "n";
    EXPECT_TRUE(colour_near(img, project(scene, o + glm::normalize(glm::vec3(1, 1, 0)) * half), kArrowToLight))
        << "toLight";
    EXPECT_TRUE(colour_near(img, project(scene, o + glm::normalize(glm::vec3(-1, 1, 0)) * half), kArrowMirror))
        << "r";
    EXPECT_GT(count(img, kArrowToEye), 0) << "e";
    EXPECT_EQ(count(render(scene, none(), probe), kArrowNormal), 0);
}
