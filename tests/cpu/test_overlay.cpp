// The overlays' line and triangle lists: counts per shape, and lines that
// start where the mesh is and point where its normals do.
#include "scene/shapes.hpp"
#include "ui/overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace lightlab;

namespace {

Scene one_sphere() {
    Scene s;
    Object o;
    o.shape = ShapeKind::Sphere;
    o.params.slices = 8;
    o.params.stacks = 4;  // 45 vertices, 6*8*3 = 144 indices: 48 triangles
    o.transform.translate = {1.0f, 2.0f, 3.0f};
    o.transform.scale = {2.0f, 1.0f, 1.0f};
    s.objects.push_back(o);
    return s;
}

OverlaySettings nothing() {
    OverlaySettings s;
    s.lights = false;
    s.probe_arrows = false;
    return s;
}

}  // namespace

TEST(Overlay, CountsPerShape) {
    Scene scene = one_sphere();
    std::vector<ObjectGeometry> g{build_geometry(scene, scene.objects[0])};
    ViewSettings view;
    EXPECT_TRUE(build_overlay(scene, g, view, nothing(), {}).lines.empty());
    OverlaySettings s = nothing();
    s.vertex_normals = true;
    EXPECT_EQ(build_overlay(scene, g, view, s, {}).lines.size(), 2u * 45);
    s = nothing();
    s.face_normals = true;
    EXPECT_EQ(build_overlay(scene, g, view, s, {}).lines.size(), 2u * 48);
    s = nothing();
    s.wireframe = true;
    EXPECT_EQ(build_overlay(scene, g, view, s, {}).lines.size(), 6u * 48);
}

TEST(Overlay, VertexNormalsStartAtTheVertexAlongTheInverseTranspose) {
    Scene scene = one_sphere();
    std::vector<ObjectGeometry> g{build_geometry(scene, scene.objects[0])};
    OverlaySettings s = nothing();
    s.vertex_normals = true;
    s.normal_length = 0.5f;
    ViewSettings view;
    OverlayGeometry o = build_overlay(scene, g, view, s, {});
    const glm::mat4 world = scene.objects[0].transform.world();
    const Mesh& mesh = g[0].parts[0].mesh;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        glm::vec3 p = glm::vec3(world * glm::vec4(mesh.vertices[v].position, 1.0f));
        glm::vec3 n = glm::normalize(glm::vec3(normal_matrix(world) * glm::vec4(mesh.vertices[v].normal, 0.0f)));
        const glm::vec3 &a = o.lines[2 * v].position_world, &b = o.lines[2 * v + 1].position_world;
        EXPECT_NEAR(glm::length(a - p), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(b - a), 0.5f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::normalize(b - a), n), 1.0f, 1e-5f);
    }
    // With the pitfall the drawn normals follow the wrong matrix: the
    // student sees them lean.
    view.pitfalls.normal_with_world = true;
    OverlayGeometry wrong = build_overlay(scene, g, view, s, {});
    float worst = 1.0f;
    for (std::size_t i = 0; i < o.lines.size(); i += 2)
        worst = std::min(worst, glm::dot(glm::normalize(o.lines[i + 1].position_world - o.lines[i].position_world),
                                         glm::normalize(wrong.lines[i + 1].position_world - wrong.lines[i].position_world)));
    EXPECT_LT(worst, 0.95f);
}

TEST(Overlay, SpotLightIsASphereAndItsOuterCone) {
    Scene scene;
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0f, 3.0f, 0.0f};
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.outer_cone_degrees = 30.0f;
    scene.lights = {spot};
    OverlaySettings s = nothing();
    s.lights = true;
    OverlayGeometry o = build_overlay(scene, {}, ViewSettings{}, s, {});
    EXPECT_EQ(o.triangles.size(), make_sphere(1.0f, 12, 6).indices.size());
    ASSERT_EQ(o.lines.size(), 2u * 32);  // 16 sides of the cone, 16 segments of its rim
    // Every rim point lies at the outer angle from the axis, one arrow length down.
    float r = s.light_arrow_length * std::tan(glm::radians(30.0f));
    for (std::size_t i = 0; i < o.lines.size(); i += 2) {
        glm::vec3 rim = o.lines[i + 1].position_world;
        EXPECT_NEAR(rim.y, 3.0f - s.light_arrow_length, 1e-4f);
        EXPECT_NEAR(glm::length(glm::vec2(rim.x, rim.z)), r, 1e-4f);
    }
}

TEST(Overlay, LightsAndArrows) {
    Scene scene;
    Light point;
    point.position = {0.0f, 3.0f, 0.0f};
    point.diffuse = {2.0f, 0.5f, 0.25f};  // brighter than 1: clamped for the marker
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {0.0f, -2.0f, 0.0f};
    scene.lights = {point, sun};
    OverlaySettings s = nothing();
    s.lights = true;
    OverlayGeometry o = build_overlay(scene, {}, ViewSettings{}, s, {});
    const std::size_t ball = make_sphere(1.0f, 12, 6).indices.size();
    ASSERT_EQ(o.triangles.size(), ball + 3u * 8);  // the sphere, the arrow's head
    EXPECT_EQ(o.triangles[0].colour, glm::vec3(1.0f, 0.5f, 0.25f));
    for (std::size_t i = 0; i < ball; ++i)
        EXPECT_NEAR(glm::length(o.triangles[i].position_world - point.position), s.light_radius, 1e-5f);
    ASSERT_EQ(o.lines.size(), 2u);
    // The sun's arrow ends light_arrow_length short of the target, along its direction.
    EXPECT_NEAR(o.lines[0].position_world.y, 2.0f * s.light_arrow_length, 1e-5f);
    EXPECT_NEAR(o.triangles.back().position_world.y, s.light_arrow_length, 1e-5f);  // the tip
}
