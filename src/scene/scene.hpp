// What is drawn: the in-memory form of a scene file (docs/scene-format.md).
// Plain structs that the UI edits, the scene file round-trips and the
// renderers (GPU and CPU reference) read. Defaults here are the documented
// defaults of every key.
#pragma once

#include "lighting/lighting.hpp"
#include "scene/enum_names.hpp"  // to_string() of the enums below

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

// Lighting maps (docs/beyond-the-sheet.md): images that vary the material
// over the surface, applied per fragment in Phong shading.
struct MaterialMaps {
    std::string diffuse;   // multiplies Kd
    std::string specular;  // multiplies Ks
    std::string emission;  // added to the emission
    std::string normal;    // tangent-space normals (RGB = xyz * 0.5 + 0.5)

    bool any() const { return !diffuse.empty() || !specular.empty() || !emission.empty() || !normal.empty(); }
};

struct SceneMaterial {
    Material lighting;
    std::string texture;  // as written in the scene file; empty means white
    MaterialMaps maps;    // as written in the scene file
};

// An object turning about its own origin (its translate point) over time.
struct Spin {
    glm::vec3 axis{0.0f, 1.0f, 0.0f};
    float degrees_per_second = 0.0f;  // 0: still
};

struct Object {
    std::string name;  // optional, shown in the UI; lights can follow it by name
    Spin spin;
    ShapeKind shape = ShapeKind::Sphere;
    ShapeParams params;
    Transform transform;
    bool has_material = false;  // a mesh keeps its file's materials unless given
    SceneMaterial material;
};

// A light moving on a horizontal circle, as the course's example animates
// its light. The window advances it each frame (animate_lights); renderers
// only see the light's resulting position or direction.
struct LightAnimation {
    bool enabled = false;
    glm::vec3 centre{0.0f, 5.0f, 0.0f};  // point lights circle around it at its height
    float radius = 3.0f;                 // > 0
    float degrees_per_second = 45.0f;    // counter-clockwise seen from above when > 0

    bool operator==(const LightAnimation&) const = default;
};

// How colours reach the screen: the sheet's linear output (colour values
// written as they are), or a correct sRGB pipeline (textures decoded from
// sRGB, lighting in linear space, the result encoded to sRGB).
enum class Gamma { Linear, Srgb };

struct Scene {
    Camera camera;
    glm::vec3 background{0.125f, 0.25f, 0.5f};
    glm::vec3 ambient{0.2f};  // La
    std::vector<Light> lights;
    // One per light, same order (the scene file keeps them in step); a
    // shorter vector means the lights past its end are not animated.
    std::vector<LightAnimation> light_animations;
    std::vector<Object> objects;
    ShadingMode shading = ShadingMode::Phong;
    TermSet terms = TermSet::ADS;
    SpecularModel specular_model = SpecularModel::Phong;
    Gamma gamma = Gamma::Linear;
    bool shadows = true;  // lights with cast_shadows cast them (a switch for comparing)
    bool normal_maps = true;  // materials' normal maps apply (a switch for comparing)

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
    DebugView debug_view = DebugView::Shaded;  // the false-colour views of di, si and n
    Gamma gamma = Gamma::Linear;
    bool shadows = true;
    bool normal_maps = true;  // off: the same surfaces without their normal maps, to compare
    TermMask kept_terms{};    // the exercise checker's references only (LightingInputs::kept)

    static ViewSettings from_scene(const Scene& s) {
        return {s.shading, s.terms, s.specular_model, {}, DebugView::Shaded, s.gamma, s.shadows, s.normal_maps};
    }
};

// Advance the animated lights by `seconds`: a point light moves along its
// circle from the angle it is at (snapping onto the circle); a directional
// light's direction turns around world y, keeping its elevation.
void animate_lights(Scene& scene, float seconds);

}  // namespace lightlab
