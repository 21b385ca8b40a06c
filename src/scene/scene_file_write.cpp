// Scene files (JSON, docs/scene-format.md): serialization of every key, and
// the atomic save that checks the text as the loader will.
// See also scene_file.cpp, which reads what this writes; the shapes'
// parameters come from shape_params.cpp.
#include "scene/scene_file.hpp"

#include "scene/atomic_file.hpp"
#include "scene/float_text.hpp"
#include "scene/json_reader.hpp"
#include "scene/shape_params.hpp"

#include <charconv>
#include <cstdlib>
#include <string>
#include <system_error>
#include <utility>

namespace lightlab {
namespace {

using ordered_json = nlohmann::ordered_json;

// nlohmann writes a double's shortest text; a float widened to double would
// print as 0.10000000149011612. Write the float's shortest text instead,
// when it reads back (double, then float) as the same float.
ordered_json number(float f) {
    std::string text = float_text(f);
    double d = 0.0;
#ifdef __EMSCRIPTEN__
    char* end = nullptr;
    d = std::strtod(text.c_str(), &end);  // no floating-point from_chars there either
    const bool read = end == text.c_str() + text.size();
#else
    auto r = std::from_chars(text.data(), text.data() + text.size(), d);
    const bool read = r.ec == std::errc();
#endif
    if (!read || static_cast<float>(d) != f) d = static_cast<double>(f);
    return d;
}

ordered_json vec(const glm::vec3& v) { return ordered_json::array({number(v.x), number(v.y), number(v.z)}); }

ordered_json light_json(const Light& l, const LightAnimation* animation) {
    ordered_json j;
    j["type"] = to_string(l.type);
    j["position"] = vec(l.position);
    j["direction"] = vec(l.direction);
    j["diffuse"] = vec(l.diffuse);
    j["specular"] = vec(l.specular);
    j["attenuation"] = vec(l.attenuation);
    j["inner_cone"] = number(l.inner_cone_degrees);
    j["outer_cone"] = number(l.outer_cone_degrees);
    if (l.range > 0.0f) j["range"] = number(l.range);  // absent: unlimited
    j["enabled"] = l.enabled;
    if (!l.follow.empty()) j["follow"] = l.follow;
    if (l.cast_shadows) j["shadows"] = true;
    // Written only when set, so scenes without animation keep their keys.
    if (animation && *animation != LightAnimation{})
        j["animation"] = {{"enabled", animation->enabled},
                          {"centre", vec(animation->centre)},
                          {"radius", number(animation->radius)},
                          {"degrees_per_second", number(animation->degrees_per_second)}};
    return j;
}

ordered_json object_json(const Object& o) {
    ordered_json j;
    j["name"] = o.name;
    const ShapeParams& s = o.params;
    // Only the shape's own parameters: the others would be unknown keys.
    if (o.shape != ShapeKind::Mesh) j["shape"] = to_string(o.shape);
    if (o.shape == ShapeKind::Mesh) j["mesh"] = s.mesh;
    for (const ShapeParam& param : shape_params(o.shape)) {
        if (param.real) j[param.key] = number(s.*param.real);
        if (param.count) j[param.key] = s.*param.count;
        if (param.flag && s.*param.flag) j[param.key] = true;  // as files usually have it: absent
    }
    j["translate"] = vec(o.transform.translate);
    j["rotate"] = {{"axis", vec(o.transform.rotate_axis)}, {"degrees", number(o.transform.rotate_degrees)}};
    j["scale"] = vec(o.transform.scale);
    if (o.spin.degrees_per_second != 0.0f)
        j["spin"] = {{"axis", vec(o.spin.axis)}, {"degrees_per_second", number(o.spin.degrees_per_second)}};
    // Absent material means "the mesh's own", so it is written only when set.
    if (o.has_material) {
        const Material& m = o.material.lighting;
        j["material"] = {{"ambient", vec(m.ambient)},
                         {"diffuse", vec(m.diffuse)},
                         {"specular", vec(m.specular)},
                         {"shininess", number(m.shininess)},
                         {"texture", o.material.texture},
                         {"emission", vec(m.emission)},
                         {"unlit", m.unlit},
                         {"opacity", number(m.opacity)}};
        const MaterialMaps& maps = o.material.maps;
        for (auto [key, value] : {std::pair{"diffuse_map", &maps.diffuse}, {"specular_map", &maps.specular},
                                  {"emission_map", &maps.emission}, {"normal_map", &maps.normal}})
            if (!value->empty()) j["material"][key] = *value;
    }
    return j;
}

}  // namespace

std::string scene_to_json(const Scene& scene) {
    ordered_json j;
    const Camera& c = scene.camera;
    j["camera"] = {{"eye", vec(c.eye)},
                   {"target", vec(c.target)},
                   {"up", vec(c.up)},
                   {"fov_y", number(c.fov_y_degrees)},
                   {"near", number(c.near_plane)},
                   {"far", number(c.far_plane)}};
    j["background"] = vec(scene.background);
    j["ambient"] = vec(scene.ambient);
    j["lights"] = ordered_json::array();
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        j["lights"].push_back(
            light_json(scene.lights[i], i < scene.light_animations.size() ? &scene.light_animations[i] : nullptr));
    j["objects"] = ordered_json::array();
    for (const Object& o : scene.objects) j["objects"].push_back(object_json(o));
    j["shading"] = to_string(scene.shading);
    j["terms"] = to_string(scene.terms);
    j["specular_model"] = to_string(scene.specular_model);
    j["gamma"] = to_string(scene.gamma);
    j["shadows"] = scene.shadows;
    j["normal_maps"] = scene.normal_maps;
    return j.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

void save_scene_file(const Scene& scene, const std::string& path) {
    std::string text = scene_to_json(scene);
    // Never write a file that would not load (a NaN is written as null, a
    // zero radius is rejected...): check it as the loader will.
    try {
        json_reader::Warnings warnings(path);
        scene_from_json(json_reader::parse_json(text, warnings), warnings);
    } catch (const json_reader::Problem& p) {
        const std::string name = path + ": cannot write: invalid scene";
        throw SceneError(p.where.empty() ? name + ": " + p.what : name + ": " + p.where + ": " + p.what);
    }

    try {
        write_file_atomically(path, text);
    } catch (const FileWriteError& e) {
        throw SceneError(path + ": cannot write: " + e.what());
    }
}

}  // namespace lightlab
