// Scene objects into meshes: built-in shapes or model files.
#include "scene/geometry.hpp"

#include "scene/mesh_cache.hpp"
#include "scene/shapes.hpp"

#include <cmath>
#include <sstream>

namespace lightlab {

namespace {
MaterialMaps resolve_maps(const Scene& scene, const MaterialMaps& m) {
    return {scene.resolve(m.diffuse), scene.resolve(m.specular), scene.resolve(m.emission), scene.resolve(m.normal)};
}
}  // namespace

ObjectGeometry build_geometry(const Scene& scene, const Object& object, const GeometryProgress& progress,
                              const std::atomic<bool>* cancel) {
    const ShapeParams& p = object.params;
    ObjectGeometry g;
    if (object.shape == ShapeKind::Mesh) {
        ModelOptions options;
        options.fit_unit_box = p.fit;
        options.progress = progress;
        options.cancel = cancel;
        g = load_model_cached(scene.resolve(p.mesh), options);  // load_model, cached by file (mesh_cache.hpp)
        apply_scene_material(scene, object, g);
        for (Part& part : g.parts)
            if (!part.maps.normal.empty()) compute_tangents(part.mesh);
        return g;
    }
    Part part;
    try {
        switch (object.shape) {
            case ShapeKind::Plane: part.mesh = make_plane(p.size, p.subdivisions); break;
            case ShapeKind::Sphere: part.mesh = make_sphere(p.radius, p.slices, p.stacks); break;
            case ShapeKind::Torus: part.mesh = make_torus(p.major_radius, p.minor_radius, p.slices, p.stacks); break;
            case ShapeKind::Cube: part.mesh = make_cube(p.size); break;
            case ShapeKind::Teapot: part.mesh = make_teapot(p.size, p.tessellation); break;
            case ShapeKind::Mesh: break;
        }
    } catch (const std::invalid_argument& e) {
        throw GeometryError(std::string(to_string(object.shape)) + ": " + e.what());
    }
    g.parts.push_back(std::move(part));
    apply_scene_material(scene, object, g);
    if (!g.parts[0].maps.normal.empty()) compute_tangents(g.parts[0].mesh);
    return g;
}

void apply_scene_material(const Scene& scene, const Object& object, ObjectGeometry& geometry) {
    if (object.shape == ShapeKind::Mesh && !object.has_material) return;  // the model file's own
    for (Part& part : geometry.parts) {
        part.material = object.material.lighting;
        part.texture = scene.resolve(object.material.texture);
        part.maps = resolve_maps(scene, object.material.maps);
    }
}

void compute_tangents(Mesh& mesh) {
    std::vector<glm::vec3> tan(mesh.vertices.size(), glm::vec3(0.0f)), bitan(mesh.vertices.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const Vertex &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
        glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-12f) continue;  // no UV area: no direction to give
        float r = 1.0f / det;
        glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;  // d position / du
        glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;  // d position / dv
        for (std::uint32_t i : {i0, i1, i2}) {
            tan[i] += sdir;
            bitan[i] += tdir;
        }
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        Vertex& vx = mesh.vertices[v];
        glm::vec3 t = tan[v] - vx.normal * glm::dot(vx.normal, tan[v]);  // Gram-Schmidt
        float len = glm::length(t);
        if (len < 1e-12f) {  // no UV gradient here: any direction perpendicular to n
            t = glm::cross(vx.normal, std::abs(vx.normal.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
            len = glm::length(t);
        }
        t /= len;
        float w = glm::dot(glm::cross(vx.normal, t), bitan[v]) < 0.0f ? -1.0f : 1.0f;
        vx.tangent = glm::vec4(t, w);
    }
}

std::string geometry_key(const Scene& scene, const Object& object) {
    const ShapeParams& p = object.params;
    std::ostringstream k;
    k << to_string(object.shape) << '|' << (object.material.maps.normal.empty() ? "" : "tangents|");
    switch (object.shape) {
        case ShapeKind::Plane: k << p.size << ',' << p.subdivisions; break;
        case ShapeKind::Sphere: k << p.radius << ',' << p.slices << ',' << p.stacks; break;
        case ShapeKind::Torus: k << p.major_radius << ',' << p.minor_radius << ',' << p.slices << ',' << p.stacks; break;
        case ShapeKind::Cube: k << p.size; break;
        case ShapeKind::Teapot: k << p.size << ',' << p.tessellation; break;
        case ShapeKind::Mesh: k << (p.fit ? "fit," : "") << scene.resolve(p.mesh); break;
    }
    return k.str();
}

}  // namespace lightlab
