// GL test support (see gl_test_support.hpp).
#include "gl_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace lightlab::test {

namespace {
std::unique_ptr<HeadlessContext> g_context;
std::unique_ptr<Renderer> g_renderer;
AssetCache g_assets;
}  // namespace

void GlTest::SetUpTestSuite() {
    if (!g_context) {
        g_context = std::make_unique<HeadlessContext>();
        install_gl_debug_output(/*fatal=*/true);
        g_renderer = std::make_unique<Renderer>(shader_dir());
    }
}

void GlTest::TearDown() {
    EXPECT_NO_THROW(check_gl_errors()) << "a GL error was reported through KHR_debug";
}

HeadlessContext& GlTest::context() { return *g_context; }
Renderer& GlTest::renderer() { return *g_renderer; }
AssetCache& GlTest::assets() { return g_assets; }

std::vector<std::string> sync_scene(Renderer& r, const Scene& scene) {
    std::vector<std::string> warnings = g_assets.update(scene);
    for (std::string& w : r.sync(scene, g_assets)) warnings.push_back(std::move(w));
    return warnings;
}

std::vector<std::string> sync_scene(const Scene& scene) { return sync_scene(*g_renderer, scene); }

std::string test_name() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (!info) return "unknown";
    std::string n = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(n.begin(), n.end(), '/', '_');
    return n;
}

DiffStats diff_images(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    if (a.width != b.width || a.height != b.height) {
        ADD_FAILURE() << "image sizes differ: " << a.width << "x" << a.height << " vs " << b.width << "x"
                      << b.height;
        return {};
    }
    return compare_images(a, b, mask);
}

void write_failure_images(const std::string& name, const Image& actual, const Image& expected,
                          const std::vector<std::uint8_t>& mask) {
    std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
    std::string base = std::string(LIGHTLAB_TEST_OUT) + "/" + name;
    auto rgb = [](const Image& img) {
        if (img.channels == 3) return img;
        Image out(img.width, img.height, 3);
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x)
                for (int c = 0; c < 3; ++c) out.at(x, y)[c] = img.at(x, y)[c];
        return out;
    };
    Image a = rgb(actual), e = rgb(expected);
    Image diff(a.width, a.height, 3);
    for (int y = 0; y < a.height && y < e.height; ++y)
        for (int x = 0; x < a.width && x < e.width; ++x) {
            std::size_t i = std::size_t(y) * a.width + x;
            std::uint8_t* p = diff.at(x, y);
            if (!mask.empty() && !mask[i]) {
                p[0] = 0, p[1] = 0, p[2] = 48;
                continue;
            }
            for (int c = 0; c < 3; ++c)
                p[c] = std::uint8_t(std::min(255, 16 * std::abs(int(a.at(x, y)[c]) - int(e.at(x, y)[c]))));
        }
    write_png(a, base + "-actual.png");
    write_png(e, base + "-expected.png");
    write_png(diff, base + "-diff.png");
    std::fprintf(stderr, "wrote %s-{actual,expected,diff}.png\n", base.c_str());
}

Rendered render_both(const Scene& scene, const ViewSettings& view, int width, int height) {
    Renderer& r = *g_renderer;
    sync_scene(r, scene);
    Rendered out;
    out.gpu = render_view(r, scene, view, width, height, /*msaa=*/0);
    std::vector<ObjectGeometry> geometry;
    for (const Object& o : scene.objects) geometry.push_back(build_geometry(scene, o));
    ReferenceOptions opt;
    opt.width = width;
    opt.height = height;
    out.ref = render_reference(scene, geometry, view, opt);
    return out;
}

void expect_matches_reference(const Rendered& r, const std::string& name, Tolerance tol) {
    auto mask = comparable_mask(r.ref);
    Image expected = r.ref.to_image();
    DiffStats d = diff_images(r.gpu, expected, mask);
    EXPECT_GT(d.compared, int(mask.size() / 2)) << "too few pixels compared";
    EXPECT_LT(d.mean, tol.mean) << name;
    EXPECT_LE(d.max, tol.max) << name;
    EXPECT_LE(d.over_fraction(1), tol.over1) << name;
    if (::testing::Test::HasFailure()) write_failure_images(name, r.gpu, expected, mask);
}

std::vector<std::uint8_t> comparable_mask(const ReferenceImage& ref) {
    std::vector<std::uint8_t> mask(ref.covered.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = !ref.ambiguous[i];
    return mask;
}

std::string save_test_png(const Image& img, const std::string& name) {
    std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
    std::string path = std::string(LIGHTLAB_TEST_OUT) + "/" + name;
    write_png(img, path);
    return path;
}

Scene sphere_scene(LightType light_type, int slices, int stacks) {
    Scene s;
    s.camera.eye = {0.0f, 0.6f, 3.2f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.fov_y_degrees = 45.0f;
    s.background = {0.1f, 0.1f, 0.15f};
    s.ambient = {0.2f, 0.2f, 0.2f};
    Light l;
    l.type = light_type;
    l.position = {2.0f, 2.5f, 2.0f};
    l.direction = {-1.0f, -1.2f, -0.8f};
    l.diffuse = {0.9f, 0.85f, 0.8f};
    l.specular = {1.0f, 1.0f, 1.0f};
    l.attenuation = {1.0f, 0.05f, 0.01f};
    l.inner_cone_degrees = 8.0f;  // spot: the cone's edge crosses the sphere
    l.outer_cone_degrees = 14.0f;
    s.lights.push_back(l);
    Object o;
    o.shape = ShapeKind::Sphere;
    o.params.radius = 1.0f;
    o.params.slices = slices;
    o.params.stacks = stacks;
    o.has_material = true;
    o.material.lighting.ambient = {0.4f, 0.3f, 0.2f};  // the sheet's brownish object
    o.material.lighting.diffuse = {0.7f, 0.45f, 0.25f};
    o.material.lighting.specular = {0.3f, 0.8f, 0.3f};  // with a greenish highlight
    o.material.lighting.shininess = 20.0f;
    s.objects.push_back(o);
    return s;
}

Scene two_light_sphere() {
    Scene scene = sphere_scene(LightType::Point, 24, 12);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {1.0f, -0.3f, -0.5f};
    sun.diffuse = glm::vec3(0.4f);
    scene.lights.push_back(sun);
    return scene;
}

Scene plane_scene(int subdivisions) {
    Scene s;
    s.camera.eye = {0.0f, 3.0f, 3.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.background = {0.0f, 0.0f, 0.0f};
    s.ambient = {0.1f, 0.1f, 0.1f};
    Light l;
    l.type = LightType::Point;
    l.position = {0.0f, 1.0f, 0.0f};  // above the centre of the plane
    s.lights.push_back(l);
    Object o;
    o.shape = ShapeKind::Plane;
    o.params.size = 4.0f;
    o.params.subdivisions = subdivisions;
    o.has_material = true;
    o.material.lighting.ambient = {1.0f, 1.0f, 1.0f};
    o.material.lighting.diffuse = {0.5f, 0.5f, 0.5f};
    o.material.lighting.specular = {1.0f, 1.0f, 1.0f};
    o.material.lighting.shininess = 30.0f;
    s.objects.push_back(o);
    return s;
}

}  // namespace lightlab::test
