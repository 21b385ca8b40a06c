// What is drawn: the in-memory form of a scene file (docs/scene-format.md).
// Plain structs that the UI edits, the scene file round-trips and the
// renderers (GPU and CPU reference) read. Defaults here are the documented
// defaults of every key.
#pragma once

#include "lighting/lighting.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace lightlab {

struct Camera {
    glm::vec3 eye{0.0f, 5.0f, 10.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 45.0f;
    float near_plane = 0.1f;
    float far_plane = 100.0f;

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;  // aspect = width / height
};

// world = T * R * S, as the sheet composes it.
struct Transform {
    glm::vec3 translate{0.0f};
    glm::vec3 rotate_axis{0.0f, 1.0f, 0.0f};
    float rotate_degrees = 0.0f;
    glm::vec3 scale{1.0f};  // may be non-uniform: normals then need the inverse transpose

    glm::mat4 world() const;
};

// The inverse transpose of the world matrix, the sheet's `worldIT`, which
// carries normals (with w = 0) from object to world space.
glm::mat4 normal_matrix(const glm::mat4& world);

enum class ShapeKind { Plane, Sphere, Torus, Cube, Teapot, Mesh };

struct ShapeParams {
    float size = 1.0f;             // plane side, cube side, teapot scale
    int subdivisions = 1;          // plane
    float radius = 1.0f;           // sphere
    int slices = 32;               // sphere, torus
    int stacks = 16;               // sphere, torus
    float major_radius = 1.0f;     // torus ring
    float minor_radius = 0.35f;    // torus tube
    int tessellation = 8;          // teapot, per patch side
    std::string mesh;              // model file, as written in the scene file
    bool fit = false;              // mesh: scale and centre into a unit box
};

struct SceneMaterial {
    Material lighting;
    std::string texture;  // as written in the scene file; empty means white
};

struct Object {
    std::string name;  // optional, shown in the UI
    ShapeKind shape = ShapeKind::Sphere;
    ShapeParams params;
    Transform transform;
    bool has_material = false;  // a mesh keeps its file's materials unless given
    SceneMaterial material;
};

struct Scene {
    Camera camera;
    glm::vec3 background{0.125f, 0.25f, 0.5f};
    glm::vec3 ambient{0.2f};  // La
    std::vector<Light> lights;
    std::vector<Object> objects;
    ShadingMode shading = ShadingMode::Phong;
    TermSet terms = TermSet::ADS;
    SpecularModel specular_model = SpecularModel::Phong;

    // Folder relative paths (textures, meshes) are resolved against: the
    // scene file's own folder; empty means the current directory.
    std::string base_dir;

    // Resolve a path written in the scene file against base_dir.
    std::string resolve(const std::string& path) const;
};

// How one view is drawn (the grid draws nine of them); the scene's own
// shading, terms and specular model are the usual source.
struct ViewSettings {
    ShadingMode shading = ShadingMode::Phong;
    TermSet terms = TermSet::ADS;
    SpecularModel specular_model = SpecularModel::Phong;
    Pitfalls pitfalls;

    static ViewSettings from_scene(const Scene& s) { return {s.shading, s.terms, s.specular_model, {}}; }
};

const char* to_string(ShadingMode m);
const char* to_string(TermSet t);
const char* to_string(SpecularModel s);
const char* to_string(LightType t);
const char* to_string(ShapeKind k);

}  // namespace lightlab
