// Scene objects into meshes: built-in shapes or model files.
#include "scene/geometry.hpp"

#include "scene/model_loader.hpp"
#include "scene/shapes.hpp"

#include <sstream>

namespace lightlab {

ObjectGeometry build_geometry(const Scene& scene, const Object& object, const GeometryProgress& progress) {
    const ShapeParams& p = object.params;
    ObjectGeometry g;
    if (object.shape == ShapeKind::Mesh) {
        ModelOptions options;
        options.fit_unit_box = p.fit;
        options.progress = progress;
        g = load_model(scene.resolve(p.mesh), options);
        if (object.has_material)
            for (Part& part : g.parts) {
                part.material = object.material.lighting;
                part.texture = scene.resolve(object.material.texture);
            }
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
    part.material = object.material.lighting;
    part.texture = scene.resolve(object.material.texture);
    g.parts.push_back(std::move(part));
    return g;
}

std::string geometry_key(const Scene& scene, const Object& object) {
    const ShapeParams& p = object.params;
    std::ostringstream k;
    k << to_string(object.shape) << '|';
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
