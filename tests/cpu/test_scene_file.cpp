// Tests of the scene file (src/scene/scene_file.cpp, docs/scene-format.md):
// defaults, the documented example, exact round trips, the exact text of
// every kind of error and warning, and file handling (missing, directory,
// empty, BOM, atomic save). No GL needed.
#include "scene/scene_file.hpp"
#include "scene/shape_params.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cfloat>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

#include <grp.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace glm {
// Readable failures for vectors (gtest would print their bytes).
void PrintTo(const vec3& v, std::ostream* os) { *os << "[" << v.x << ", " << v.y << ", " << v.z << "]"; }
}  // namespace glm

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

// The example of docs/scene-format.md (and of the format's brief).
const char* const full_example = R"({
  "camera": {"eye": [0, 5, 10], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "near": 0.1, "far": 100},
  "background": [0.125, 0.25, 0.5],
  "ambient": [0.2, 0.2, 0.2],
  "lights": [
    {"type": "point", "position": [3, 4, 3], "diffuse": [1, 1, 1], "specular": [1, 1, 1], "attenuation": [1, 0, 0], "enabled": true},
    {"type": "directional", "direction": [-1, -1, -0.5], "diffuse": [0.5, 0.5, 0.5], "specular": [0.5, 0.5, 0.5]}
  ],
  "objects": [
    {"shape": "plane", "size": 20, "subdivisions": 1,
     "material": {"ambient": [1, 1, 1], "diffuse": [1, 1, 1], "specular": [1, 1, 1], "shininess": 20, "texture": "textures/ground.png"}},
    {"shape": "sphere", "radius": 1, "slices": 32, "stacks": 16, "translate": [0, 1, 0],
     "rotate": {"axis": [0, 1, 0], "degrees": 30}, "scale": [1, 1, 1],
     "material": {"ambient": [0.4, 0.3, 0.2], "diffuse": [0.7, 0.45, 0.25], "specular": [0.3, 0.8, 0.3], "shininess": 20}},
    {"mesh": "models/thing.obj", "translate": [3, 0, 0]}
  ],
  "shading": "phong", "terms": "ads", "specular_model": "phong"
})";

SceneLoadResult parse(const std::string& text) { return parse_scene(text, "scene.json", ""); }

// The message of the SceneError that parsing `text` throws.
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string load_error_of(const std::string& path) {
    try {
        load_scene_file(path);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string save_error_of(const Scene& scene, const std::string& path) {
    try {
        save_scene_file(scene, path);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

// A scene with one object, given as the JSON of that object.
std::string with_object(const std::string& object) { return R"({"objects": [)" + object + "]}"; }
std::string with_light(const std::string& light) { return R"({"lights": [)" + light + "]}"; }
std::string with_camera(const std::string& camera) { return R"({"camera": )" + camera + "}"; }

// Field by field, so a failure names the field.
void expect_same(const Light& a, const Light& b) {
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.diffuse, b.diffuse);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.attenuation, b.attenuation);
    EXPECT_EQ(a.inner_cone_degrees, b.inner_cone_degrees);
    EXPECT_EQ(a.outer_cone_degrees, b.outer_cone_degrees);
    EXPECT_EQ(a.enabled, b.enabled);
    EXPECT_EQ(a.follow, b.follow);
    EXPECT_EQ(a.cast_shadows, b.cast_shadows);
}

void expect_same(const Object& a, const Object& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_EQ(a.params.size, b.params.size);
    EXPECT_EQ(a.params.subdivisions, b.params.subdivisions);
    EXPECT_EQ(a.params.radius, b.params.radius);
    EXPECT_EQ(a.params.slices, b.params.slices);
    EXPECT_EQ(a.params.stacks, b.params.stacks);
    EXPECT_EQ(a.params.major_radius, b.params.major_radius);
    EXPECT_EQ(a.params.minor_radius, b.params.minor_radius);
    EXPECT_EQ(a.params.tessellation, b.params.tessellation);
    EXPECT_EQ(a.params.mesh, b.params.mesh);
    EXPECT_EQ(a.transform.translate, b.transform.translate);
    EXPECT_EQ(a.transform.rotate_axis, b.transform.rotate_axis);
    EXPECT_EQ(a.transform.rotate_degrees, b.transform.rotate_degrees);
    EXPECT_EQ(a.transform.scale, b.transform.scale);
    EXPECT_EQ(a.spin.axis, b.spin.axis);
    EXPECT_EQ(a.spin.degrees_per_second, b.spin.degrees_per_second);
    EXPECT_EQ(a.has_material, b.has_material);
    EXPECT_EQ(a.material.lighting.ambient, b.material.lighting.ambient);
    EXPECT_EQ(a.material.lighting.diffuse, b.material.lighting.diffuse);
    EXPECT_EQ(a.material.lighting.specular, b.material.lighting.specular);
    EXPECT_EQ(a.material.lighting.shininess, b.material.lighting.shininess);
    EXPECT_EQ(a.material.texture, b.material.texture);
    EXPECT_EQ(a.material.lighting.emission, b.material.lighting.emission);
    EXPECT_EQ(a.material.lighting.unlit, b.material.lighting.unlit);
    EXPECT_EQ(a.material.lighting.opacity, b.material.lighting.opacity);
    EXPECT_EQ(a.material.maps.diffuse, b.material.maps.diffuse);
    EXPECT_EQ(a.material.maps.specular, b.material.maps.specular);
    EXPECT_EQ(a.material.maps.emission, b.material.maps.emission);
    EXPECT_EQ(a.material.maps.normal, b.material.maps.normal);
}

void expect_same(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.camera.target, b.camera.target);
    EXPECT_EQ(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.fov_y_degrees, b.camera.fov_y_degrees);
    EXPECT_EQ(a.camera.near_plane, b.camera.near_plane);
    EXPECT_EQ(a.camera.far_plane, b.camera.far_plane);
    EXPECT_EQ(a.background, b.background);
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.gamma, b.gamma);
    EXPECT_EQ(a.shadows, b.shadows);
    EXPECT_EQ(a.normal_maps, b.normal_maps);
    EXPECT_EQ(a.specular_model, b.specular_model);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
        SCOPED_TRACE("lights[" + std::to_string(i) + "]");
        expect_same(a.lights[i], b.lights[i]);
    }
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        SCOPED_TRACE("objects[" + std::to_string(i) + "]");
        expect_same(a.objects[i], b.objects[i]);
    }
    EXPECT_EQ(a.shading, b.shading);
    EXPECT_EQ(a.terms, b.terms);
    EXPECT_EQ(a.specular_model, b.specular_model);
    EXPECT_EQ(a.base_dir, b.base_dir);
}

// Every field away from its default (shape parameters: those of the
// object's own shape, the only ones a file holds).
Scene rich_scene() {
    Scene s;
    s.camera.eye = {1.5f, 2.25f, -3.0f};
    s.camera.target = {0.1f, 0.2f, 0.3f};
    s.camera.up = {0.0f, 0.0f, 1.0f};
    s.camera.fov_y_degrees = 60.5f;
    s.camera.near_plane = 0.01f;
    s.camera.far_plane = 512.0f;
    s.background = {0.3f, 0.2f, 0.1f};
    s.ambient = {0.05f, 0.5f, 2.0f};

    Light point;
    point.position = {-3.0f, 7.5f, 1.0f / 3.0f};
    point.direction = {1.0f, 2.0f, 3.0f};
    point.diffuse = {0.9f, 0.8f, 0.7f};
    point.specular = {4.0f, 5.0f, 6.0f};
    point.attenuation = {1.0f, 0.09f, 0.032f};
    point.enabled = false;
    Light sun;
    sun.type = LightType::Directional;
    sun.position = {9.0f, 9.0f, 9.0f};
    sun.direction = {-1.0f, -1.0f, -0.5f};
    sun.diffuse = {0.25f, 0.5f, 0.75f};
    sun.specular = {0.0f, 0.0f, 0.0f};
    sun.attenuation = {0.0f, 0.0f, 1.0f};
    s.lights = {point, sun};

    Object plane;
    plane.name = "ground";
    plane.shape = ShapeKind::Plane;
    plane.params.size = 20.0f;
    plane.params.subdivisions = 7;
    plane.has_material = true;
    plane.material.lighting = {{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}, {0.7f, 0.8f, 0.9f}, 0.0f};
    plane.material.texture = "textures/ground.png";

    Object sphere;
    sphere.name = "ball \"quoted\"\n";
    sphere.params.radius = 0.75f;
    sphere.params.slices = 2048;
    sphere.params.stacks = 2;
    sphere.transform.translate = {0.0f, 1.0f, -2.5f};
    sphere.transform.rotate_axis = {1.0f, 1.0f, 0.0f};
    sphere.transform.rotate_degrees = -33.3f;
    sphere.transform.scale = {1.0f, -2.0f, 0.5f};
    sphere.has_material = true;
    sphere.material.lighting.shininess = 10000.0f;

    Object torus;
    torus.shape = ShapeKind::Torus;
    torus.params.major_radius = 2.0f;
    torus.params.minor_radius = 1.999f;
    torus.params.slices = 3;
    torus.params.stacks = 5;

    Object cube;
    cube.shape = ShapeKind::Cube;
    cube.params.size = 0.001f;
    cube.transform.scale = glm::vec3(3.0f);

    Object teapot;
    teapot.name = "Utah";
    teapot.shape = ShapeKind::Teapot;
    teapot.params.size = 1.25f;
    teapot.params.tessellation = 256;

    Object mesh;
    mesh.name = "thing";
    mesh.shape = ShapeKind::Mesh;
    mesh.params.mesh = "models/thing.obj";
    mesh.transform.translate = {3.0f, 0.0f, 0.0f};

    s.objects = {plane, sphere, torus, cube, teapot, mesh};
    s.shading = ShadingMode::Gouraud;
    s.terms = TermSet::AD;
    s.specular_model = SpecularModel::Blinn;
    s.base_dir = "some/dir";
    return s;
}

// A unique folder under /tmp (tests/cpu/cpu_test_support.hpp).
class SceneFileOnDisk : public ::testing::Test {
protected:
    std::string write(const std::string& name, const std::string& text) {
        std::string path = tmp / name;
        test::write_file(path, text);
        return path;
    }
    static std::string read(const std::string& path) { return test::read_file(path); }
    static std::vector<std::string> listing(const std::string& folder) { return test::listing(folder); }

    test::TempDir tmp{"lightlab-test-scene-file"};
    const std::string dir = tmp.path();
};

// ---------------------------------------------------------------------------
// Defaults and the documented example
// ---------------------------------------------------------------------------

TEST(SceneFileDefaults, EmptyObjectGivesTheStructDefaults) {
    SceneLoadResult r = parse("{}");
    expect_same(r.scene, Scene{});
    EXPECT_TRUE(r.warnings.empty());
}

TEST(SceneFileDefaults, EmptyLightAndMinimalObjectGiveTheStructDefaults) {
    SceneLoadResult r = parse(R"({"lights": [{}], "objects": [{"shape": "sphere"}]})");
    ASSERT_EQ(r.scene.lights.size(), 1u);
    expect_same(r.scene.lights[0], Light{});
    ASSERT_EQ(r.scene.objects.size(), 1u);
    expect_same(r.scene.objects[0], Object{});
    EXPECT_FALSE(r.scene.objects[0].has_material);
}

TEST(SceneFileDefaults, EmptyMaterialIsPresentWithDefaults) {
    SceneLoadResult r = parse(with_object(R"({"shape": "cube", "material": {}})"));
    EXPECT_TRUE(r.scene.objects[0].has_material);
    EXPECT_EQ(r.scene.objects[0].material.lighting.shininess, Material{}.shininess);
    EXPECT_EQ(r.scene.objects[0].material.texture, "");
}

TEST(SceneFileParse, FullExampleGivesItsValues) {
    SceneLoadResult r = parse_scene(full_example, "scene.json", "scenes");
    EXPECT_TRUE(r.warnings.empty());
    const Scene& s = r.scene;
    EXPECT_EQ(s.camera.eye, glm::vec3(0, 5, 10));
    EXPECT_EQ(s.camera.target, glm::vec3(0, 0, 0));
    EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.camera.fov_y_degrees, 45.0f);
    EXPECT_EQ(s.camera.near_plane, 0.1f);
    EXPECT_EQ(s.camera.far_plane, 100.0f);
    EXPECT_EQ(s.background, glm::vec3(0.125f, 0.25f, 0.5f));
    EXPECT_EQ(s.ambient, glm::vec3(0.2f));

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    EXPECT_EQ(s.lights[0].position, glm::vec3(3, 4, 3));
    EXPECT_EQ(s.lights[0].diffuse, glm::vec3(1));
    EXPECT_EQ(s.lights[0].specular, glm::vec3(1));
    EXPECT_EQ(s.lights[0].attenuation, glm::vec3(1, 0, 0));
    EXPECT_TRUE(s.lights[0].enabled);
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    EXPECT_EQ(s.lights[1].direction, glm::vec3(-1, -1, -0.5f));
    EXPECT_EQ(s.lights[1].diffuse, glm::vec3(0.5f));
    EXPECT_EQ(s.lights[1].specular, glm::vec3(0.5f));
    EXPECT_TRUE(s.lights[1].enabled);

    ASSERT_EQ(s.objects.size(), 3u);
    const Object& plane = s.objects[0];
    EXPECT_EQ(plane.shape, ShapeKind::Plane);
    EXPECT_EQ(plane.params.size, 20.0f);
    EXPECT_EQ(plane.params.subdivisions, 1);
    EXPECT_TRUE(plane.has_material);
    EXPECT_EQ(plane.material.lighting.ambient, glm::vec3(1));
    EXPECT_EQ(plane.material.lighting.shininess, 20.0f);
    EXPECT_EQ(plane.material.texture, "textures/ground.png");
    EXPECT_EQ(s.resolve(plane.material.texture), "scenes/textures/ground.png");

    const Object& sphere = s.objects[1];
    EXPECT_EQ(sphere.shape, ShapeKind::Sphere);
    EXPECT_EQ(sphere.params.radius, 1.0f);
    EXPECT_EQ(sphere.params.slices, 32);
    EXPECT_EQ(sphere.params.stacks, 16);
    EXPECT_EQ(sphere.transform.translate, glm::vec3(0, 1, 0));
    EXPECT_EQ(sphere.transform.rotate_axis, glm::vec3(0, 1, 0));
    EXPECT_EQ(sphere.transform.rotate_degrees, 30.0f);
    EXPECT_EQ(sphere.transform.scale, glm::vec3(1));
    EXPECT_TRUE(sphere.has_material);
    EXPECT_EQ(sphere.material.lighting.ambient, glm::vec3(0.4f, 0.3f, 0.2f));
    EXPECT_EQ(sphere.material.lighting.diffuse, glm::vec3(0.7f, 0.45f, 0.25f));
    EXPECT_EQ(sphere.material.lighting.specular, glm::vec3(0.3f, 0.8f, 0.3f));
    EXPECT_EQ(sphere.material.lighting.shininess, 20.0f);
    EXPECT_EQ(sphere.material.texture, "");

    const Object& mesh = s.objects[2];
    EXPECT_EQ(mesh.shape, ShapeKind::Mesh);
    EXPECT_EQ(mesh.params.mesh, "models/thing.obj");
    EXPECT_EQ(mesh.transform.translate, glm::vec3(3, 0, 0));
    EXPECT_FALSE(mesh.has_material);

    EXPECT_EQ(s.shading, ShadingMode::Phong);
    EXPECT_EQ(s.terms, TermSet::ADS);
    EXPECT_EQ(s.specular_model, SpecularModel::Phong);
    EXPECT_EQ(s.base_dir, "scenes");
}

TEST(SceneFileParse, EveryChoiceIsRead) {
    SceneLoadResult r = parse(R"({"shading": "flat", "terms": "a", "specular_model": "blinn"})");
    EXPECT_EQ(r.scene.shading, ShadingMode::Flat);
    EXPECT_EQ(r.scene.terms, TermSet::A);
    EXPECT_EQ(r.scene.specular_model, SpecularModel::Blinn);
    r = parse(R"({"shading": "gouraud", "terms": "ad"})");
    EXPECT_EQ(r.scene.shading, ShadingMode::Gouraud);
    EXPECT_EQ(r.scene.terms, TermSet::AD);
}

TEST(SceneFileParse, EachShapeReadsItsOwnParameters) {
    SceneLoadResult r = parse(R"({"objects": [
        {"shape": "torus", "major_radius": 2, "minor_radius": 0.5, "slices": 40, "stacks": 20},
        {"shape": "cube", "size": 3},
        {"shape": "teapot", "size": 2, "tessellation": 12},
        {"shape": "plane", "size": 5, "subdivisions": 4, "name": "floor"}]})");
    ASSERT_EQ(r.scene.objects.size(), 4u);
    EXPECT_TRUE(r.warnings.empty());
    const auto& o = r.scene.objects;
    EXPECT_EQ(o[0].shape, ShapeKind::Torus);
    EXPECT_EQ(o[0].params.major_radius, 2.0f);
    EXPECT_EQ(o[0].params.minor_radius, 0.5f);
    EXPECT_EQ(o[0].params.slices, 40);
    EXPECT_EQ(o[0].params.stacks, 20);
    EXPECT_EQ(o[1].shape, ShapeKind::Cube);
    EXPECT_EQ(o[1].params.size, 3.0f);
    EXPECT_EQ(o[2].shape, ShapeKind::Teapot);
    EXPECT_EQ(o[2].params.size, 2.0f);
    EXPECT_EQ(o[2].params.tessellation, 12);
    EXPECT_EQ(o[3].shape, ShapeKind::Plane);
    EXPECT_EQ(o[3].params.subdivisions, 4);
    EXPECT_EQ(o[3].name, "floor");
}

TEST(SceneFileParse, ScaleMayBeOneNumber) {
    SceneLoadResult r = parse(with_object(R"({"shape": "cube", "scale": -2.5})"));
    EXPECT_EQ(r.scene.objects[0].transform.scale, glm::vec3(-2.5f));
}

TEST(SceneFileParse, WholeNumbersWrittenWithAFractionAreIntegers) {
    SceneLoadResult r = parse(with_object(R"({"shape": "sphere", "slices": 48.0, "stacks": 1.2e1})"));
    EXPECT_EQ(r.scene.objects[0].params.slices, 48);
    EXPECT_EQ(r.scene.objects[0].params.stacks, 12);
}

TEST(SceneFileParse, ColoursAboveOneAndLimitsThemselvesAreAccepted) {
    SceneLoadResult r = parse(R"({"ambient": [0, 2.5, 1000],
        "objects": [{"shape": "sphere", "slices": 2048, "stacks": 2048, "material": {"shininess": 10000}},
                    {"shape": "plane", "subdivisions": 2048}, {"shape": "teapot", "tessellation": 256}]})");
    EXPECT_EQ(r.scene.ambient, glm::vec3(0, 2.5f, 1000));
    EXPECT_EQ(r.scene.objects[0].material.lighting.shininess, 10000.0f);
}

// ---------------------------------------------------------------------------
// Round trips
// ---------------------------------------------------------------------------

TEST(SceneFileRoundTrip, EveryFieldSurvivesWriteAndRead) {
    Scene s = rich_scene();
    SceneLoadResult r = parse_scene(scene_to_json(s), "x.json", s.base_dir);
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    expect_same(r.scene, s);
}

TEST(SceneFileRoundTrip, FullExampleSurvivesWriteAndRead) {
    Scene s = parse(full_example).scene;
    expect_same(parse(scene_to_json(s)).scene, s);
    // And the text is stable: writing what was read gives the same text.
    EXPECT_EQ(scene_to_json(parse(scene_to_json(s)).scene), scene_to_json(s));
}

TEST(SceneFileRoundTrip, FloatsAreExactAndShort) {
    std::vector<float> values = {0.1f, 1.0f / 3.0f, 16777216.0f, 16777218.0f, FLT_MAX, FLT_MIN,
                                 std::numeric_limits<float>::denorm_min(), 1e-7f, 123456.789f,
                                 -0.0f, std::nextafter(1.0f, 2.0f), 0.3f, 2.2250738e-38f};
    std::mt19937 random(12345);
    while (values.size() < 2000) {
        float f = std::bit_cast<float>(static_cast<std::uint32_t>(random()));
        if (std::isfinite(f)) values.push_back(f);
    }
    Scene s;
    s.objects.resize(1);
    for (float f : values) {
        s.objects[0].transform.translate = {f, -f, f};
        s.objects[0].transform.rotate_degrees = f;
        s.background = glm::vec3(std::abs(f));
        Scene back = parse(scene_to_json(s)).scene;
        const Object& o = back.objects.at(0);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(o.transform.translate.x), std::bit_cast<std::uint32_t>(f)) << f;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(o.transform.translate.y), std::bit_cast<std::uint32_t>(-f)) << f;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(o.transform.rotate_degrees), std::bit_cast<std::uint32_t>(f)) << f;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(back.background.x), std::bit_cast<std::uint32_t>(std::abs(f))) << f;
    }
    // The float's own shortest text, not that of the float widened to a double.
    s = Scene{};
    s.background = {0.1f, 0.3f, 0.7f};
    std::string text = scene_to_json(s);
    EXPECT_NE(text.find("\"background\": [\n    0.1,\n    0.3,\n    0.7\n  ]"), std::string::npos) << text;
}

TEST(SceneFileRoundTrip, EveryKeyIsWrittenWithTwoSpaceIndent) {
    std::string text = scene_to_json(rich_scene());
    EXPECT_EQ(text.substr(0, 15), "{\n  \"camera\": {");
    EXPECT_EQ(text.back(), '\n');
    nlohmann::json j = nlohmann::json::parse(text);
    auto keys = [](const nlohmann::json& o) {
        std::vector<std::string> k;
        for (const auto& [key, value] : o.items()) k.push_back(key);
        std::sort(k.begin(), k.end());
        return k;
    };
    using V = std::vector<std::string>;
    EXPECT_EQ(keys(j), (V{"ambient", "background", "camera", "gamma", "lights", "normal_maps", "objects",
                          "shading", "shadows", "specular_model", "terms"}));
    EXPECT_EQ(keys(j["camera"]), (V{"eye", "far", "fov_y", "near", "target", "up"}));
    EXPECT_EQ(keys(j["lights"][0]),
              (V{"attenuation", "diffuse", "direction", "enabled", "inner_cone", "outer_cone", "position",
                 "specular", "type"}));
    EXPECT_EQ(keys(j["objects"][0]),
              (V{"material", "name", "rotate", "scale", "shape", "size", "subdivisions", "translate"}));
    EXPECT_EQ(keys(j["objects"][0]["material"]),
              (V{"ambient", "diffuse", "emission", "opacity", "shininess", "specular", "texture", "unlit"}));
    EXPECT_EQ(keys(j["objects"][0]["rotate"]), (V{"axis", "degrees"}));
    EXPECT_EQ(keys(j["objects"][1]),
              (V{"material", "name", "radius", "rotate", "scale", "shape", "slices", "stacks", "translate"}));
    EXPECT_EQ(keys(j["objects"][2]), (V{"major_radius", "minor_radius", "name", "rotate", "scale", "shape",
                                        "slices", "stacks", "translate"}));
    EXPECT_EQ(keys(j["objects"][3]), (V{"name", "rotate", "scale", "shape", "size", "translate"}));
    EXPECT_EQ(keys(j["objects"][4]),
              (V{"name", "rotate", "scale", "shape", "size", "tessellation", "translate"}));
    // A mesh keeps its own materials: no "material" key, no "shape".
    EXPECT_EQ(keys(j["objects"][5]), (V{"mesh", "name", "rotate", "scale", "translate"}));
}

// ---------------------------------------------------------------------------
// Errors: the exact message of each kind
// ---------------------------------------------------------------------------

TEST(SceneFileErrors, WrongTypes) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "material": {"shininess": "high"}})")),
              R"(scene.json: objects[0].material.shininess: expected a number >= 0, got "high")");
    EXPECT_EQ(error_of(R"({"camera": [0, 5, 10]})"),
              "scene.json: camera: expected an object, got [0,5,10]");
    EXPECT_EQ(error_of(R"({"lights": {"type": "point"}})"),
              R"(scene.json: lights: expected an array, got {"type":"point"})");
    EXPECT_EQ(error_of(R"({"objects": ["sphere"]})"),
              R"(scene.json: objects[0]: expected an object, got "sphere")");
    EXPECT_EQ(error_of(with_light(R"({"enabled": 1})")),
              "scene.json: lights[0].enabled: expected true or false, got 1");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "name": 7})")),
              "scene.json: objects[0].name: expected a string, got 7");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"texture": null}})")),
              "scene.json: objects[0].material.texture: expected a string, got null");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": "red"})")),
              R"(scene.json: objects[0].material: expected an object, got "red")");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "rotate": 30})")),
              "scene.json: objects[0].rotate: expected an object, got 30");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "rotate": {"degrees": "30"}})")),
              R"(scene.json: objects[0].rotate.degrees: expected a number, got "30")");
    EXPECT_EQ(error_of(with_camera(R"({"eye": [0, "5", 10]})")),
              R"(scene.json: camera.eye[1]: expected a number, got "5")");
    EXPECT_EQ(error_of(R"({"background": "blue"})"),
              R"(scene.json: background: expected an array of 3 numbers >= 0, got "blue")");
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "radius": true})")),
              "scene.json: objects[0].radius: expected a number > 0, got true");
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "slices": "32"})")),
              R"(scene.json: objects[0].slices: expected an integer >= 3, got "32")");
}

TEST(SceneFileErrors, UnknownChoices) {
    EXPECT_EQ(error_of(with_light(R"({"type": "area"})")),
              R"(scene.json: lights[0].type: expected one of "point", "directional", "spot", got "area")");
    EXPECT_EQ(error_of(R"({"shading": "toon"})"),
              R"(scene.json: shading: expected one of "flat", "gouraud", "phong", got "toon")");
    EXPECT_EQ(error_of(R"({"terms": "ADS"})"),
              R"(scene.json: terms: expected one of "a", "ad", "ads", got "ADS")");
    EXPECT_EQ(error_of(R"({"specular_model": 1})"),
              R"(scene.json: specular_model: expected one of "phong", "blinn", "blinn_normalized", got 1)");
    EXPECT_EQ(error_of(R"({"gamma": 2.2})"), R"(scene.json: gamma: expected one of "linear", "srgb", got 2.2)");
    EXPECT_EQ(error_of(with_object(R"({"shape": "mesh"})")),
              R"(scene.json: objects[0].shape: expected one of "plane", "sphere", "torus", "cube", "teapot", got "mesh")");
}

// nlohmann stops at 1e999 (as a double, infinity): a syntax error, placed
// at the start of the number.
TEST(SceneFileErrors, NumberTooLargeForADoubleIsASyntaxError) {
    EXPECT_EQ(error_of("{\n  \"ambient\": [1e999, 0, 0]\n}"),
              "scene.json: line 2, column 15: number overflow parsing '1e999'");
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "radius": -1e400})")),
              "scene.json: line 1, column 44: number overflow parsing '-1e400'");
}

TEST(SceneFileErrors, NumberTooLargeForAFloat) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "translate": [0, 1e39, 0]})")),
              "scene.json: objects[0].translate[1]: expected a number between -3.4e38 and 3.4e38, got 1e+39");
    EXPECT_EQ(error_of(R"({"ambient": [1e300, 0, 0]})"),
              "scene.json: ambient[0]: expected a number between -3.4e38 and 3.4e38, got 1e+300");
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "slices": 1e300})")),
              "scene.json: objects[0].slices: expected an integer <= 2048, got 1e+300");
}

TEST(SceneFileErrors, NegativeColours) {
    EXPECT_EQ(error_of(R"({"background": [0.1, -0.5, 0]})"),
              "scene.json: background[1]: expected a number >= 0, got -0.5");
    EXPECT_EQ(error_of(with_light(R"({"specular": [1, 1, -1]})")),
              "scene.json: lights[0].specular[2]: expected a number >= 0, got -1");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"diffuse": [-1, 0, 0]}})")),
              "scene.json: objects[0].material.diffuse[0]: expected a number >= 0, got -1");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"shininess": -1}})")),
              "scene.json: objects[0].material.shininess: expected a number >= 0, got -1");
}

TEST(SceneFileErrors, ArraysOfTheWrongLength) {
    EXPECT_EQ(error_of(R"({"ambient": [0.2, 0.2]})"),
              "scene.json: ambient: expected an array of 3 numbers >= 0, got [0.2,0.2]");
    EXPECT_EQ(error_of(R"({"ambient": [1, 1, 1, 1]})"),
              "scene.json: ambient: expected an array of 3 numbers >= 0, got [1,1,1,1]");
    EXPECT_EQ(error_of(with_camera(R"({"target": [0, 0]})")),
              "scene.json: camera.target: expected an array of 3 numbers, got [0,0]");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "scale": [2, 2]})")),
              "scene.json: objects[0].scale: expected a non-zero number or an array of 3 non-zero numbers, got [2,2]");
}

TEST(SceneFileErrors, FractionalIntegers) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "slices": 2.5})")),
              "scene.json: objects[0].slices: expected an integer >= 3, got 2.5");
    EXPECT_EQ(error_of(with_object(R"({"shape": "plane", "subdivisions": 1.5})")),
              "scene.json: objects[0].subdivisions: expected an integer >= 1, got 1.5");
    EXPECT_EQ(error_of(with_object(R"({"shape": "teapot", "tessellation": 8.001})")),
              "scene.json: objects[0].tessellation: expected an integer >= 1, got 8.001");
}

TEST(SceneFileErrors, IntegersBelowTheirMinimum) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "slices": 2})")),
              "scene.json: objects[0].slices: expected an integer >= 3, got 2");
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "stacks": 1})")),
              "scene.json: objects[0].stacks: expected an integer >= 2, got 1");
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "stacks": -4})")),
              "scene.json: objects[0].stacks: expected an integer >= 2, got -4");
    EXPECT_EQ(error_of(with_object(R"({"shape": "plane", "subdivisions": 0})")),
              "scene.json: objects[0].subdivisions: expected an integer >= 1, got 0");
    EXPECT_EQ(error_of(with_object(R"({"shape": "teapot", "tessellation": 0})")),
              "scene.json: objects[0].tessellation: expected an integer >= 1, got 0");
}

TEST(SceneFileErrors, AllocationAndShininessLimits) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "slices": 2049})")),
              "scene.json: objects[0].slices: expected an integer <= 2048, got 2049");
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "stacks": 18446744073709551615})")),
              "scene.json: objects[0].stacks: expected an integer <= 2048, got 18446744073709551615");
    EXPECT_EQ(error_of(with_object(R"({"shape": "plane", "subdivisions": 4096})")),
              "scene.json: objects[0].subdivisions: expected an integer <= 2048, got 4096");
    EXPECT_EQ(error_of(with_object(R"({"shape": "teapot", "tessellation": 257})")),
              "scene.json: objects[0].tessellation: expected an integer <= 256, got 257");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"shininess": 10000.5}})")),
              "scene.json: objects[0].material.shininess: expected a number <= 10000, got 10000.5");
}

TEST(SceneFileErrors, SizesMustBePositive) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "sphere", "radius": 0})")),
              "scene.json: objects[0].radius: expected a number > 0, got 0");
    EXPECT_EQ(error_of(with_object(R"({"shape": "plane", "size": -20})")),
              "scene.json: objects[0].size: expected a number > 0, got -20");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "size": -0.0})")),
              "scene.json: objects[0].size: expected a number > 0, got -0.0");
    // Positive as a double but 0 as a float.
    EXPECT_EQ(error_of(with_object(R"({"shape": "teapot", "size": 1e-50})")),
              "scene.json: objects[0].size: expected a number > 0, got 1e-50");
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "major_radius": 0, "minor_radius": 0})")),
              "scene.json: objects[0].major_radius: expected a number > 0, got 0");
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "minor_radius": -1})")),
              "scene.json: objects[0].minor_radius: expected a number > 0, got -1");
}

TEST(SceneFileErrors, TorusTubeMustBeThinnerThanItsRing) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "major_radius": 1, "minor_radius": 1})")),
              "scene.json: objects[0].minor_radius: expected a number < major_radius (1), got 1");
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "minor_radius": 1.5})")),
              "scene.json: objects[0].minor_radius: expected a number < major_radius (1), got 1.5");
    // Only the ring written: the tube keeps its default 0.35.
    EXPECT_EQ(error_of(with_object(R"({"shape": "torus", "major_radius": 0.3})")),
              "scene.json: objects[0].major_radius: expected a number > minor_radius (0.35), got 0.3");
}

TEST(SceneFileErrors, Attenuation) {
    EXPECT_EQ(error_of(with_light(R"({"attenuation": [1, -0.1, 0]})")),
              "scene.json: lights[0].attenuation[1]: expected a number >= 0, got -0.1");
    EXPECT_EQ(error_of(with_light(R"({"attenuation": [0, 0, 0]})")),
              "scene.json: lights[0].attenuation: expected an array of 3 numbers >= 0, not all zero, got [0,0,0]");
    EXPECT_EQ(error_of(with_light(R"({"attenuation": 1})")),
              "scene.json: lights[0].attenuation: expected an array of 3 numbers >= 0, not all zero, got 1");
    // Checked on directional lights too: the UI may switch the type.
    EXPECT_EQ(error_of(with_light(R"({"type": "directional", "attenuation": [0, 0, 0]})")),
              "scene.json: lights[0].attenuation: expected an array of 3 numbers >= 0, not all zero, got [0,0,0]");
}

TEST(SceneFileErrors, ZeroVectors) {
    EXPECT_EQ(error_of(with_light(R"({"type": "directional", "direction": [0, 0, 0]})")),
              "scene.json: lights[0].direction: expected a non-zero vector, got [0,0,0]");
    // Non-zero as doubles, but its length underflows as a float.
    EXPECT_EQ(error_of(with_light(R"({"type": "directional", "direction": [1e-30, 0, 0]})")),
              "scene.json: lights[0].direction: expected a non-zero vector, got [1e-30,0,0]");
    EXPECT_EQ(error_of(with_light(R"({"direction": [3e38, 3e38, 0]})")),
              "scene.json: lights[0].direction: expected a vector whose length fits a float, got [3e+38,3e+38,0]");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "rotate": {"axis": [0, 0, 0], "degrees": 30}})")),
              "scene.json: objects[0].rotate.axis: expected a non-zero vector, got [0,0,0]");
    EXPECT_EQ(error_of(with_camera(R"({"up": [0, 0, 0]})")),
              "scene.json: camera.up: expected a non-zero vector, got [0,0,0]");
}

TEST(SceneFileErrors, ZeroScale) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "scale": 0})")),
              "scene.json: objects[0].scale: expected a non-zero number, got 0");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "scale": [1, 1, 0]})")),
              "scene.json: objects[0].scale[2]: expected a non-zero number, got 0");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "scale": [1, "2", 1]})")),
              R"(scene.json: objects[0].scale[1]: expected a non-zero number, got "2")");
}

TEST(SceneFileErrors, Camera) {
    EXPECT_EQ(error_of(with_camera(R"({"fov_y": 0})")),
              "scene.json: camera.fov_y: expected a number > 0 and < 180, got 0");
    EXPECT_EQ(error_of(with_camera(R"({"fov_y": 180})")),
              "scene.json: camera.fov_y: expected a number > 0 and < 180, got 180");
    EXPECT_EQ(error_of(with_camera(R"({"fov_y": "wide"})")),
              R"(scene.json: camera.fov_y: expected a number > 0 and < 180, got "wide")");
    EXPECT_EQ(error_of(with_camera(R"({"near": 0})")),
              "scene.json: camera.near: expected a number > 0, got 0");
    EXPECT_EQ(error_of(with_camera(R"({"near": 1, "far": 1})")),
              "scene.json: camera.far: expected a number > near (1), got 1");
    EXPECT_EQ(error_of(with_camera(R"({"near": 200})")),
              "scene.json: camera.near: expected a number < far (100), got 200");
    EXPECT_EQ(error_of(with_camera(R"({"eye": [1, 2, 3], "target": [1, 2, 3]})")),
              "scene.json: camera.target: expected a point other than eye [1,2,3], got [1,2,3]");
    EXPECT_EQ(error_of(with_camera(R"({"eye": [0, 0, 0]})")),
              "scene.json: camera.eye: expected a point other than target [0,0,0], got [0,0,0]");
    // Looking straight down with the default up.
    EXPECT_EQ(error_of(with_camera(R"({"eye": [0, 10, 0]})")),
              "scene.json: camera.up: expected a vector not parallel to target - eye, got [0,1,0]");
    EXPECT_EQ(error_of(with_camera(R"({"eye": [0, 0, 5], "up": [0, 0, -2]})")),
              "scene.json: camera.up: expected a vector not parallel to target - eye, got [0,0,-2]");
}

TEST(SceneFileErrors, ShapeOrMeshButNotBothNorNeither) {
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "mesh": "a.obj"})")),
              R"(scene.json: objects[0]: expected either "shape" or "mesh", not both)");
    EXPECT_EQ(error_of(R"({"objects": [{"shape": "cube"}, {"translate": [0, 1, 0]}]})"),
              R"(scene.json: objects[1]: expected a "shape" or a "mesh" key)");
    EXPECT_EQ(error_of(with_object(R"({"mesh": ""})")),
              R"(scene.json: objects[0].mesh: expected a non-empty path string, got "")");
    EXPECT_EQ(error_of(with_object(R"({"mesh": ["a.obj"]})")),
              R"(scene.json: objects[0].mesh: expected a non-empty path string, got ["a.obj"])");
}

TEST(SceneFileErrors, TopLevelMustBeAnObject) {
    EXPECT_EQ(error_of("[]"), "scene.json: expected an object at the top level, got []");
    EXPECT_EQ(error_of("42"), "scene.json: expected an object at the top level, got 42");
    EXPECT_EQ(error_of("null"), "scene.json: expected an object at the top level, got null");
}

TEST(SceneFileErrors, MessagesAreOneShortLine) {
    std::string long_name(500, 'x');
    std::string e = error_of(R"({"shading": ")" + long_name + "\"}");
    EXPECT_EQ(e, R"(scene.json: shading: expected one of "flat", "gouraud", "phong", got ")" +
                     std::string(47, 'x') + "...");
    // A newline in a value is shown escaped.
    EXPECT_EQ(error_of(R"({"terms": "a\nd"})"),
              R"(scene.json: terms: expected one of "a", "ad", "ads", got "a\nd")");
    // A syntax error after a long string quotes only its start.
    EXPECT_EQ(error_of("{\"a\": \"" + long_name + "\x01\"}"),
              "scene.json: line 1, column 508: syntax error while parsing value - invalid string: "
              "control character U+0001 (SOH) must be escaped to \\u0001");
}

// ---------------------------------------------------------------------------
// Syntax errors
// ---------------------------------------------------------------------------

// The position is nlohmann's: the last character read, so the end of an
// unexpected token.
TEST(SceneFileSyntax, LineAndColumnOfTheError) {
    EXPECT_EQ(error_of("{\n  \"ambient\": [1, 1, 1],\n  \"shading\" \"phong\"\n}"),
              "scene.json: line 3, column 19: syntax error while parsing object separator - "
              "unexpected string literal; expected ':'");
    EXPECT_EQ(error_of("{\"a\": 1,,}"),
              "scene.json: line 1, column 9: syntax error while parsing object key - unexpected ','; "
              "expected string literal");
    EXPECT_EQ(error_of("{\"lights\": [{}"),
              "scene.json: line 1, column 15: syntax error while parsing array - unexpected end of "
              "input; expected ']'");
    EXPECT_EQ(error_of(""),
              "scene.json: line 1, column 1: syntax error while parsing value - unexpected end of "
              "input; expected '[', '{', or a literal");
    // Comments are not JSON.
    EXPECT_EQ(error_of("{\n// note\n}"),
              "scene.json: line 2, column 1: syntax error while parsing object key - invalid literal; "
              "expected string literal");
    EXPECT_EQ(error_of("{\"enabled\": tru}"),
              "scene.json: line 1, column 16: syntax error while parsing value - invalid literal");
}

TEST(SceneFileSyntax, CrlfAndBomLeavePositionsAlone) {
    std::string lf = "{\n  \"ambient\": [1, 1, 1],\n  \"shading\" \"phong\"\n}";
    std::string crlf = "\xEF\xBB\xBF{\r\n  \"ambient\": [1, 1, 1],\r\n  \"shading\" \"phong\"\r\n}";
    EXPECT_EQ(error_of(crlf), error_of(lf));
    EXPECT_EQ(parse("\xEF\xBB\xBF{\r\n\"terms\": \"a\"\r\n}\r\n").scene.terms, TermSet::A);
}

TEST(SceneFileSyntax, ColumnsCountCharactersNotBytes) {
    // "é" is two bytes, one column.
    EXPECT_EQ(error_of("{\"name\": \"\xC3\xA9\xC3\xA9\", x}"),
              "scene.json: line 1, column 16: syntax error while parsing object key - invalid literal; "
              "expected string literal");
}

TEST(SceneFileSyntax, InvalidUtf8IsASyntaxError) {
    EXPECT_EQ(error_of("{\"objects\": [{\"name\": \"\xFF\"}]}"),
              "scene.json: line 1, column 24: syntax error while parsing value - invalid string: "
              "ill-formed UTF-8 byte");
}

TEST(SceneFileSyntax, NestingDeeperThan64LevelsIsRejected) {
    EXPECT_EQ(error_of(std::string(100000, '[')),
              "scene.json: line 1, column 65: nesting deeper than 64 levels");
    // Brackets inside strings do not count.
    std::string deep = "{\"s\": \"[[[[{{\\\"\",\n \"x\": " + std::string(64, '[') + std::string(64, ']') + "}";
    EXPECT_EQ(error_of(deep), "scene.json: line 2, column 70: nesting deeper than 64 levels");
}

TEST(SceneFileSyntax, SixtyFourLevelsAreAccepted) {
    std::string deep = "{\"x\": " + std::string(63, '[') + std::string(63, ']') + "}";
    SceneLoadResult r = parse(deep);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "scene.json: x: unknown key (ignored)");
}

TEST(SceneFileSyntax, TextOver64MiBIsRejected) {
    std::string text = "{}" + std::string((64u << 20) - 1, ' ');
    EXPECT_EQ(error_of(text), "scene.json: too large (more than 64 MiB)");
    text.pop_back();
    EXPECT_EQ(error_of(text), "(no error)");
}

// ---------------------------------------------------------------------------
// Warnings
// ---------------------------------------------------------------------------

TEST(SceneFileWarnings, UnknownKeysAreNamedByTheirPath) {
    SceneLoadResult r = parse(R"({
        "colour": 1,
        "camera": {"fov": 60},
        "lights": [{}, {"cone": 30}],
        "objects": [{"shape": "cube", "colour": [1, 0, 0],
                     "rotate": {"angle": 3},
                     "material": {"Ka": [1, 1, 1], "odd key.": 1}}]})");
    std::vector<std::string> expected = {
        "scene.json: colour: unknown key (ignored)",
        "scene.json: camera.fov: unknown key (ignored)",
        "scene.json: lights[1].cone: unknown key (ignored)",
        "scene.json: objects[0].colour: unknown key (ignored)",
        "scene.json: objects[0].rotate.angle: unknown key (ignored)",
        "scene.json: objects[0].material.Ka: unknown key (ignored)",
        R"(scene.json: objects[0].material["odd key."]: unknown key (ignored))",
    };
    EXPECT_EQ(r.warnings, expected);
}

TEST(SceneFileWarnings, ParametersOfAnotherShapeAreUnknownKeys) {
    SceneLoadResult r = parse(with_object(R"({"shape": "plane", "radius": 2, "subdivisions": 3})"));
    EXPECT_EQ(r.warnings, std::vector<std::string>{"scene.json: objects[0].radius: unknown key (ignored)"});
    EXPECT_EQ(r.scene.objects[0].params.radius, ShapeParams{}.radius);  // not read
    EXPECT_EQ(r.scene.objects[0].params.subdivisions, 3);
    r = parse(with_object(R"({"mesh": "m.obj", "size": 2})"));
    EXPECT_EQ(r.warnings, std::vector<std::string>{"scene.json: objects[0].size: unknown key (ignored)"});
    // A bad value in an ignored key is not an error.
    r = parse(with_object(R"({"shape": "cube", "slices": -1})"));
    EXPECT_EQ(r.warnings, std::vector<std::string>{"scene.json: objects[0].slices: unknown key (ignored)"});
}

TEST(SceneFileWarnings, DuplicateKeysKeepTheLastValue) {
    SceneLoadResult r = parse(R"({"terms": "a", "terms": "ad",
                                  "lights": [{}, {"diffuse": [1, 1, 1], "diffuse": [0, 0, 1]}]})");
    std::vector<std::string> expected = {
        "scene.json: terms: duplicate key (the last one is used)",
        "scene.json: lights[1].diffuse: duplicate key (the last one is used)",
    };
    EXPECT_EQ(r.warnings, expected);
    EXPECT_EQ(r.scene.terms, TermSet::AD);
    EXPECT_EQ(r.scene.lights[1].diffuse, glm::vec3(0, 0, 1));
}

TEST(SceneFileWarnings, ManyWarningsAreCountedNotListed) {
    std::string text = "{";
    for (int i = 0; i < 250; ++i) text += "\"k" + std::to_string(1000 + i) + "\": 0,";
    text += "\"terms\": \"a\"}";
    SceneLoadResult r = parse(text);
    ASSERT_EQ(r.warnings.size(), 101u);
    EXPECT_EQ(r.warnings[0], "scene.json: k1000: unknown key (ignored)");
    EXPECT_EQ(r.warnings[100], "scene.json: 150 more warnings not shown");
}

// ---------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------

TEST_F(SceneFileOnDisk, LoadSetsBaseDirToTheFilesFolder) {
    std::string path = write("scene.json", full_example);
    SceneLoadResult r = load_scene_file(path);
    EXPECT_EQ(r.scene.base_dir, dir);
    EXPECT_EQ(r.scene.resolve(r.scene.objects[2].params.mesh), dir + "/models/thing.obj");
    EXPECT_EQ(r.scene.resolve("/abs/tex.png"), "/abs/tex.png");
}

TEST_F(SceneFileOnDisk, LoadSkipsAUtf8Bom) {
    std::string path = write("bom.json", "\xEF\xBB\xBF{\r\n  \"shading\": \"flat\"\r\n}\r\n");
    SceneLoadResult r = load_scene_file(path);
    EXPECT_EQ(r.scene.shading, ShadingMode::Flat);
    EXPECT_TRUE(r.warnings.empty());
}

TEST_F(SceneFileOnDisk, LoadNamesTheFileInMessages) {
    std::string path = write("bad.json", "{\n  \"shading\": \"toon\"\n}");
    EXPECT_EQ(load_error_of(path),
              path + R"(: shading: expected one of "flat", "gouraud", "phong", got "toon")");
    path = write("warn.json", R"({"x": 1})");
    EXPECT_EQ(load_scene_file(path).warnings, std::vector<std::string>{path + ": x: unknown key (ignored)"});
}

TEST_F(SceneFileOnDisk, LoadMissingFile) {
    std::string path = dir + "/nothing.json";
    EXPECT_EQ(load_error_of(path), path + ": cannot open: No such file or directory");
}

TEST_F(SceneFileOnDisk, LoadDirectory) {
    EXPECT_EQ(load_error_of(dir), dir + ": is a directory");
}

TEST_F(SceneFileOnDisk, LoadEmptyFile) {
    std::string path = write("empty.json", "");
    EXPECT_EQ(load_error_of(path), path + ": empty file");
}

TEST_F(SceneFileOnDisk, LoadTooLargeFile) {
    std::string path = write("huge.json", "{}");
    fs::resize_file(path, (64u << 20) + 1);  // sparse: costs no disk
    EXPECT_EQ(load_error_of(path), path + ": too large (more than 64 MiB)");
}

// Permissions mean nothing to root, as which a container's tests often run: there `run`
// happens in a forked child that has dropped to the user nobody (65534),
// and hands its answer back through a pipe. Elsewhere it runs here.
std::string as_unprivileged(const std::function<std::string()>& run) {
    if (::geteuid() != 0) return run();
    int fds[2];
    if (::pipe(fds) != 0) return "pipe failed";
    pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::string answer = ::setgroups(0, nullptr) == 0 && ::setgid(65534) == 0 && ::setuid(65534) == 0
                                 ? run()
                                 : "could not drop privileges";
        std::size_t at = 0;
        while (at < answer.size()) {
            ssize_t n = ::write(fds[1], answer.data() + at, answer.size() - at);
            if (n <= 0) break;
            at += std::size_t(n);
        }
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string answer;
    char chunk[4096];
    for (ssize_t n; (n = ::read(fds[0], chunk, sizeof chunk)) > 0;) answer.append(chunk, std::size_t(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return answer;
}

TEST_F(SceneFileOnDisk, LoadUnreadableFile) {
    std::string path = write("secret.json", "{}");
    fs::permissions(path, fs::perms::none);
    fs::permissions(dir, fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);  // nobody may look in
    EXPECT_EQ(as_unprivileged([&] { return load_error_of(path); }), path + ": cannot open: Permission denied");
}

TEST_F(SceneFileOnDisk, SaveThenLoadGivesTheSameScene) {
    Scene s = rich_scene();
    std::string path = dir + "/saved.json";
    save_scene_file(s, path);
    EXPECT_EQ(listing(dir), std::vector<std::string>{"saved.json"});
    EXPECT_EQ(read(path), scene_to_json(s));
    SceneLoadResult r = load_scene_file(path);
    EXPECT_TRUE(r.warnings.empty());
    s.base_dir = dir;
    expect_same(r.scene, s);
}

TEST_F(SceneFileOnDisk, SaveReplacesAnExistingFileWhole) {
    std::string path = write("scene.json", std::string(1 << 20, ' ') + full_example);
    Scene s;
    s.terms = TermSet::A;
    save_scene_file(s, path);
    EXPECT_EQ(read(path), scene_to_json(s));
    EXPECT_EQ(listing(dir), std::vector<std::string>{"scene.json"});
}

TEST_F(SceneFileOnDisk, SaveIntoAMissingFolderFailsAndLeavesNothing) {
    std::string path = dir + "/missing/scene.json";
    EXPECT_EQ(save_error_of(Scene{}, path), path + ": cannot write: No such file or directory");
    EXPECT_TRUE(listing(dir).empty());
}

TEST_F(SceneFileOnDisk, SaveBelowAFileFails) {
    std::string file = write("plain", "x");
    std::string path = file + "/scene.json";
    EXPECT_EQ(save_error_of(Scene{}, path), path + ": cannot write: Not a directory");
    EXPECT_EQ(listing(dir), std::vector<std::string>{"plain"});
}

// The temporary file is written, then the rename fails: it must go.
TEST_F(SceneFileOnDisk, SaveOverAFolderFailsAndRemovesItsTemporaryFile) {
    std::string path = dir + "/taken";
    fs::create_directory(path);
    EXPECT_EQ(save_error_of(Scene{}, path), path + ": cannot write: Is a directory");
    EXPECT_EQ(listing(dir), std::vector<std::string>{"taken"});
    EXPECT_TRUE(fs::is_empty(path));
}

TEST_F(SceneFileOnDisk, SaveIntoAReadOnlyFolderFailsAndLeavesTheOldFile) {
    std::string path = write("scene.json", full_example);
    using fs::perms;
    fs::permissions(dir, perms::owner_read | perms::owner_exec | perms::group_read | perms::group_exec |
                             perms::others_read | perms::others_exec);  // read-only for everyone
    EXPECT_EQ(as_unprivileged([&] { return save_error_of(Scene{}, path); }),
              path + ": cannot write: Permission denied");
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_EQ(read(path), full_example);
    EXPECT_EQ(listing(dir), std::vector<std::string>{"scene.json"});
}

TEST_F(SceneFileOnDisk, SaveRefusesASceneThatWouldNotLoad) {
    std::string path = write("scene.json", full_example);
    Scene s;
    s.objects.resize(2);
    s.objects[1].params.radius = 0.0f;
    EXPECT_EQ(save_error_of(s, path),
              path + ": cannot write: invalid scene: objects[1].radius: expected a number > 0, got 0.0");
    s = Scene{};
    s.ambient.y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(save_error_of(s, path),
              path + ": cannot write: invalid scene: ambient[1]: expected a number >= 0, got null");
    EXPECT_EQ(read(path), full_example);
    EXPECT_EQ(listing(dir), std::vector<std::string>{"scene.json"});
}

}  // namespace
// ---------------------------------------------------------------------------
// Beyond the sheet: spot lights, normalized Blinn, gamma, emission, opacity
// ---------------------------------------------------------------------------

TEST(SceneFileBeyond, SpotLightsAndTheirCones) {
    SceneLoadResult r = parse(with_light(R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0],
                                            "inner_cone": 10, "outer_cone": 20.5})"));
    const Light& l = r.scene.lights[0];
    EXPECT_EQ(l.type, LightType::Spot);
    EXPECT_EQ(l.inner_cone_degrees, 10.0f);
    EXPECT_EQ(l.outer_cone_degrees, 20.5f);
    EXPECT_EQ(error_of(with_light(R"({"type": "spot", "inner_cone": 30, "outer_cone": 20})")),
              "scene.json: lights[0].outer_cone: expected inner_cone < outer_cone, got 30 and 20");
    EXPECT_EQ(error_of(with_light(R"({"outer_cone": 120})")),
              "scene.json: lights[0].outer_cone: expected a number of degrees > 0 and <= 90, got 120");
    EXPECT_EQ(error_of(with_light(R"({"inner_cone": -1})")),
              "scene.json: lights[0].inner_cone: expected a number >= 0, got -1");
}

TEST(SceneFileBeyond, GammaAndNormalizedBlinn) {
    SceneLoadResult r = parse(R"({"gamma": "srgb", "specular_model": "blinn_normalized"})");
    EXPECT_EQ(r.scene.gamma, Gamma::Srgb);
    EXPECT_EQ(r.scene.specular_model, SpecularModel::BlinnNormalized);
    EXPECT_EQ(parse("{}").scene.gamma, Gamma::Linear);  // the sheet's linear output by default
}

TEST(SceneFileBeyond, EmissionUnlitAndOpacity) {
    SceneLoadResult r = parse(with_object(
        R"({"shape": "cube", "material": {"emission": [0.2, 0.4, 1], "unlit": true, "opacity": 0.35}})"));
    const Material& m = r.scene.objects[0].material.lighting;
    EXPECT_EQ(m.emission, glm::vec3(0.2f, 0.4f, 1.0f));
    EXPECT_TRUE(m.unlit);
    EXPECT_EQ(m.opacity, 0.35f);
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"opacity": 1.5}})")),
              "scene.json: objects[0].material.opacity: expected a number >= 0 and <= 1, got 1.5");
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"unlit": 1}})")),
              "scene.json: objects[0].material.unlit: expected true or false, got 1");
}

TEST(SceneFileBeyond, NewKeysRoundTrip) {
    Scene s = parse(R"({"gamma": "srgb", "specular_model": "blinn_normalized",
        "lights": [{"type": "spot", "inner_cone": 12.5, "outer_cone": 33}],
        "objects": [{"shape": "cube", "material": {"emission": [1, 0, 0], "unlit": true, "opacity": 0.25}}]})").scene;
    expect_same(parse(scene_to_json(s)).scene, s);
}

TEST(SceneFileBeyond, SpinAndFollow) {
    Scene s = parse(R"({"objects": [{"name": "blade", "shape": "sphere", "spin": {"axis": [0, 0, 1], "degrees_per_second": 45}}],
                        "lights": [{"follow": "blade", "position": [0, 1, 0]}]})").scene;
    EXPECT_EQ(s.objects[0].spin.degrees_per_second, 45.0f);
    EXPECT_EQ(s.objects[0].spin.axis, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.lights[0].follow, "blade");
    expect_same(parse(scene_to_json(s)).scene, s);
    EXPECT_EQ(error_of(R"({"lights": [{"follow": "hilt"}]})"),
              R"(scene.json: lights[0].follow: no object is named "hilt")");
}

TEST(SceneFileBeyond, Shadows) {
    Scene s = parse(R"({"shadows": false, "lights": [{"type": "directional", "shadows": true}]})").scene;
    EXPECT_FALSE(s.shadows);
    EXPECT_TRUE(s.lights[0].cast_shadows);
    expect_same(parse(scene_to_json(s)).scene, s);
    EXPECT_EQ(error_of(with_light(R"({"type": "point", "shadows": true})")),
              "scene.json: lights[0].shadows: only directional and spot lights cast shadows, got a point light");
}

TEST(SceneFileBeyond, LightingMaps) {
    Scene s = parse(with_object(R"({"shape": "cube", "material": {"diffuse_map": "d.png", "specular_map": "s.png",
                                                                  "emission_map": "e.png", "normal_map": "n.png"}})")).scene;
    const MaterialMaps& m = s.objects[0].material.maps;
    EXPECT_EQ(m.diffuse, "d.png");
    EXPECT_EQ(m.specular, "s.png");
    EXPECT_EQ(m.emission, "e.png");
    EXPECT_EQ(m.normal, "n.png");
    expect_same(parse(scene_to_json(s)).scene, s);
    EXPECT_EQ(error_of(with_object(R"({"shape": "cube", "material": {"normal_map": 3}})")),
              "scene.json: objects[0].material.normal_map: expected a string, got 3");
}

// The one table the reader, the writer and the panel loop over (scene/shape_params.hpp).
TEST(SceneFileShapeParams, EachParameterIsOneKindWithConsistentLimits) {
    for (ShapeKind kind : {ShapeKind::Plane, ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Cube,
                           ShapeKind::Teapot, ShapeKind::Mesh})
        for (const ShapeParam& p : shape_params(kind)) {
            SCOPED_TRACE(std::string(to_string(kind)) + "." + p.key);
            EXPECT_EQ((p.real != nullptr) + (p.count != nullptr) + (p.flag != nullptr), 1);
            EXPECT_EQ(p.label == nullptr, p.panel_id == nullptr);
            if (p.count) {  // the slider within what a file may ask
                EXPECT_LE(p.min, p.low);
                EXPECT_LT(p.low, p.high);
                EXPECT_LE(p.high, p.max);
            }
            if (p.real) {  // what the panel keeps is a valid file value (> 0)
                EXPECT_GT(p.floor, 0.0f);
                EXPECT_LE(p.floor, p.low);
                EXPECT_LT(p.low, p.high);
                EXPECT_GT(p.speed, 0.0f);
            }
        }
}

}  // namespace lightlab
