// Scene files (JSON, docs/scene-format.md): parsing with validation into the
// structs of scene.hpp, serialization of every key, atomic save.
// See also tests/cpu/test_scene_file.cpp, which pins every message below.
#include "scene/scene_file.hpp"

#include "scene/atomic_file.hpp"
#include "scene/json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string_view>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lightlab {
namespace {

using namespace json_reader;  // json, Problem, fail, got, child, index, read_float, ...

// Limits, documented in docs/scene-format.md (the JSON text's own: json_reader.hpp).
constexpr int max_slices_stacks = 2048;
constexpr int max_subdivisions = 2048;
constexpr int max_tessellation = 256;
constexpr float max_shininess = 10000.0f;

std::string errno_text(int err) { return std::generic_category().message(err); }

// ---------------------------------------------------------------------------
// Message pieces
// ---------------------------------------------------------------------------

// Shortest text that reads back as the same float.
std::string float_text(float f) {
    char buf[32];
#ifdef __EMSCRIPTEN__
    // emscripten's libc++ (LLVM 14) has no floating-point to_chars: the
    // fewest %g digits that read back as the same float.
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(f));
        if (std::strtof(buf, nullptr) == f || std::isnan(f)) break;
    }
    return buf;
#else
    auto r = std::to_chars(buf, buf + sizeof buf, f);
    return std::string(buf, r.ptr);
#endif
}

std::string vec_text(const glm::vec3& v) {
    return "[" + float_text(v.x) + "," + float_text(v.y) + "," + float_text(v.z) + "]";
}

// ---------------------------------------------------------------------------
// Validation: JSON values -> scene structs. Each reader names the path of
// the value it rejects and what it expected.
// ---------------------------------------------------------------------------

glm::vec3 read_vec3(const json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers, got " + got(v));
    glm::vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = read_float(v[i], index(path, i), "a number");
    return r;
}

// Non-zero and of finite length as a float, so that normalize() is defined.
glm::vec3 read_direction(const json& v, const std::string& path) {
    glm::vec3 r = read_vec3(v, path);
    float length = glm::length(r);
    if (!(length > 0.0f)) fail(path, "expected a non-zero vector, got " + got(v));
    if (!std::isfinite(length))
        fail(path, "expected a vector whose length fits a float, got " + got(v));
    return r;
}

glm::vec3 read_colour(const json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 3)
        fail(path, "expected an array of 3 numbers >= 0, got " + got(v));
    glm::vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = read_non_negative(v[i], index(path, i));
    return r;
}

// One of the enum's names (scene/enum_names.hpp).
template <class E>
E read_choice(const json& v, const std::string& path, std::span<const Named<E>> choices = name_table(E{})) {
    if (v.is_string())
        if (std::optional<E> e = from_name(v.get_ref<const std::string&>(), choices)) return *e;
    std::string list;
    for (const Named<E>& c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c.name) + "\"";
    fail(path, "expected one of " + list + ", got " + got(v));
}

// The parameters each shape reads; the others are unknown keys for it.
std::span<const std::string_view> shape_param_keys(ShapeKind kind) {
    static constexpr std::string_view plane[] = {"size", "subdivisions"};
    static constexpr std::string_view sphere[] = {"radius", "slices", "stacks"};
    static constexpr std::string_view torus[] = {"major_radius", "minor_radius", "slices", "stacks"};
    static constexpr std::string_view cube[] = {"size"};
    static constexpr std::string_view teapot[] = {"size", "tessellation"};
    static constexpr std::string_view mesh[] = {"fit"};
    switch (kind) {
        case ShapeKind::Plane: return plane;
        case ShapeKind::Sphere: return sphere;
        case ShapeKind::Torus: return torus;
        case ShapeKind::Cube: return cube;
        case ShapeKind::Teapot: return teapot;
        case ShapeKind::Mesh: return mesh;
    }
    return {};
}

Camera read_camera(const json& v, const std::string& path, Warnings& warnings) {
    const json& o = expect_object(v, path);
    warn_unknown(o, path, warnings, {"eye", "target", "up", "fov_y", "near", "far"});
    Camera c;
    if (auto* x = find(o, "eye")) c.eye = read_vec3(*x, child(path, "eye"));
    if (auto* x = find(o, "target")) c.target = read_vec3(*x, child(path, "target"));
    if (auto* x = find(o, "up")) c.up = read_direction(*x, child(path, "up"));
    if (auto* x = find(o, "fov_y")) {
        std::string p = child(path, "fov_y");
        c.fov_y_degrees = read_float(*x, p, "a number > 0 and < 180");
        if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
            fail(p, "expected a number > 0 and < 180, got " + got(*x));
    }
    if (auto* x = find(o, "near")) c.near_plane = read_positive(*x, child(path, "near"));
    if (auto* x = find(o, "far")) c.far_plane = read_positive(*x, child(path, "far"));

    // Blame the key that was written; the other one holds its default.
    if (!(c.far_plane > c.near_plane)) {
        if (find(o, "far"))
            fail(child(path, "far"), "expected a number > near (" + float_text(c.near_plane) +
                                         "), got " + got(*find(o, "far")));
        fail(child(path, "near"), "expected a number < far (" + float_text(c.far_plane) +
                                      "), got " + got(*find(o, "near")));
    }
    glm::vec3 forward = c.target - c.eye;
    float distance = glm::length(forward);
    if (!(distance > 0.0f) || !std::isfinite(distance)) {
        std::string expected = !(distance > 0.0f) ? "expected a point other than "
                                                  : "expected a point less than 3.4e38 from ";
        if (const json* target = find(o, "target"))
            fail(child(path, "target"), expected + "eye " + vec_text(c.eye) + ", got " + got(*target));
        fail(child(path, "eye"), expected + "target " + vec_text(c.target) + ", got " +
                                     got(*find(o, "eye")));
    }
    // glm::lookAt normalizes cross(forward, up): zero when they are parallel.
    float sine = glm::length(glm::cross(forward / distance, glm::normalize(c.up)));
    if (!(sine > 1e-6f))
        fail(child(path, "up"),
             "expected a vector not parallel to target - eye, got " + vec_text(c.up));
    return c;
}

LightAnimation read_light_animation(const json& v, const std::string& path, Warnings& warnings) {
    const json& o = expect_object(v, path);
    warn_unknown(o, path, warnings, {"enabled", "centre", "radius", "degrees_per_second"});
    LightAnimation a;
    a.enabled = true;  // writing the key asks for the animation unless it says otherwise
    if (auto* x = find(o, "enabled")) a.enabled = read_bool(*x, child(path, "enabled"));
    if (auto* x = find(o, "centre")) a.centre = read_vec3(*x, child(path, "centre"));
    if (auto* x = find(o, "radius")) a.radius = read_positive(*x, child(path, "radius"));
    if (auto* x = find(o, "degrees_per_second"))
        a.degrees_per_second = read_float(*x, child(path, "degrees_per_second"), "a number");
    return a;
}

Light read_light(const json& v, const std::string& path, Warnings& warnings, LightAnimation& animation) {
    const json& o = expect_object(v, path);
    warn_unknown(o, path, warnings,
                 {"type", "position", "direction", "diffuse", "specular", "attenuation", "range", "inner_cone",
                  "outer_cone", "enabled", "follow", "shadows", "animation"});
    if (auto* x = find(o, "animation")) animation = read_light_animation(*x, child(path, "animation"), warnings);
    Light l;
    // Every value is checked whatever the type, so switching the type (in
    // the UI) never exposes an invalid one.
    if (auto* x = find(o, "type")) l.type = read_choice<LightType>(*x, child(path, "type"));
    if (auto* x = find(o, "position")) l.position = read_vec3(*x, child(path, "position"));
    if (auto* x = find(o, "direction")) l.direction = read_direction(*x, child(path, "direction"));
    if (auto* x = find(o, "diffuse")) l.diffuse = read_colour(*x, child(path, "diffuse"));
    if (auto* x = find(o, "specular")) l.specular = read_colour(*x, child(path, "specular"));
    if (auto* x = find(o, "attenuation")) {
        std::string p = child(path, "attenuation");
        if (!x->is_array() || x->size() != 3)
            fail(p, "expected an array of 3 numbers >= 0, not all zero, got " + got(*x));
        l.attenuation = read_colour(*x, p);
        if (l.attenuation == glm::vec3(0.0f))
            fail(p, "expected an array of 3 numbers >= 0, not all zero, got " + got(*x));
    }
    // Spot cone half-angles in degrees: 0 <= inner < outer <= 90.
    if (auto* x = find(o, "inner_cone")) {
        std::string p = child(path, "inner_cone");
        l.inner_cone_degrees = read_non_negative(*x, p);
        if (l.inner_cone_degrees >= 90.0f) fail(p, "expected a number of degrees >= 0 and < 90, got " + got(*x));
    }
    if (auto* x = find(o, "outer_cone")) {
        std::string p = child(path, "outer_cone");
        l.outer_cone_degrees = read_float(*x, p, "a number of degrees > 0 and <= 90");
        if (!(l.outer_cone_degrees > 0.0f && l.outer_cone_degrees <= 90.0f))
            fail(p, "expected a number of degrees > 0 and <= 90, got " + got(*x));
    }
    if (!(l.inner_cone_degrees < l.outer_cone_degrees))
        fail(child(path, find(o, "outer_cone") ? "outer_cone" : "inner_cone"),
             "expected inner_cone < outer_cone, got " + float_text(l.inner_cone_degrees) + " and " +
                 float_text(l.outer_cone_degrees));
    // A finite range lets the renderer cull the light (lighting.hpp's range_window).
    if (auto* x = find(o, "range")) l.range = read_positive(*x, child(path, "range"));
    if (auto* x = find(o, "enabled")) l.enabled = read_bool(*x, child(path, "enabled"));
    if (auto* x = find(o, "follow")) l.follow = read_string(*x, child(path, "follow"));
    if (auto* x = find(o, "shadows")) {
        l.cast_shadows = read_bool(*x, child(path, "shadows"));
        if (l.cast_shadows && l.type == LightType::Point)
            fail(child(path, "shadows"), "only directional and spot lights cast shadows, got a point light");
    }
    return l;
}

Transform read_transform(const json& o, const std::string& path, Warnings& warnings) {
    Transform t;
    if (auto* x = find(o, "translate")) t.translate = read_vec3(*x, child(path, "translate"));
    if (auto* x = find(o, "rotate")) {
        std::string p = child(path, "rotate");
        const json& r = expect_object(*x, p);
        warn_unknown(r, p, warnings, {"axis", "degrees"});
        if (auto* a = find(r, "axis")) t.rotate_axis = read_direction(*a, child(p, "axis"));
        if (auto* d = find(r, "degrees")) t.rotate_degrees = read_float(*d, child(p, "degrees"), "a number");
    }
    if (auto* x = find(o, "scale")) {
        std::string p = child(path, "scale");
        if (x->is_number()) {
            float s = read_float(*x, p, "a number");
            if (s == 0.0f) fail(p, "expected a non-zero number, got " + got(*x));
            t.scale = glm::vec3(s);
        } else if (x->is_array() && x->size() == 3) {
            for (int i = 0; i < 3; ++i) {
                std::string pi = index(p, i);
                t.scale[i] = read_float((*x)[i], pi, "a non-zero number");
                if (t.scale[i] == 0.0f) fail(pi, "expected a non-zero number, got " + got((*x)[i]));
            }
        } else {
            fail(p, "expected a non-zero number or an array of 3 non-zero numbers, got " + got(*x));
        }
    }
    return t;
}

SceneMaterial read_material(const json& v, const std::string& path, Warnings& warnings) {
    const json& o = expect_object(v, path);
    warn_unknown(o, path, warnings,
                 {"ambient", "diffuse", "specular", "shininess", "texture", "emission", "unlit", "opacity",
                  "diffuse_map", "specular_map", "emission_map", "normal_map"});
    SceneMaterial m;
    if (auto* x = find(o, "ambient")) m.lighting.ambient = read_colour(*x, child(path, "ambient"));
    if (auto* x = find(o, "diffuse")) m.lighting.diffuse = read_colour(*x, child(path, "diffuse"));
    if (auto* x = find(o, "specular")) m.lighting.specular = read_colour(*x, child(path, "specular"));
    if (auto* x = find(o, "shininess")) {
        std::string p = child(path, "shininess");
        m.lighting.shininess = read_non_negative(*x, p);
        if (m.lighting.shininess > max_shininess)
            fail(p, "expected a number <= " + float_text(max_shininess) + ", got " + got(*x));
    }
    if (auto* x = find(o, "texture")) m.texture = read_string(*x, child(path, "texture"));
    if (auto* x = find(o, "emission")) m.lighting.emission = read_colour(*x, child(path, "emission"));
    if (auto* x = find(o, "diffuse_map")) m.maps.diffuse = read_string(*x, child(path, "diffuse_map"));
    if (auto* x = find(o, "specular_map")) m.maps.specular = read_string(*x, child(path, "specular_map"));
    if (auto* x = find(o, "emission_map")) m.maps.emission = read_string(*x, child(path, "emission_map"));
    if (auto* x = find(o, "normal_map")) m.maps.normal = read_string(*x, child(path, "normal_map"));
    if (auto* x = find(o, "unlit")) m.lighting.unlit = read_bool(*x, child(path, "unlit"));
    if (auto* x = find(o, "opacity")) {
        std::string p = child(path, "opacity");
        m.lighting.opacity = read_float(*x, p, "a number >= 0 and <= 1");
        if (!(m.lighting.opacity >= 0.0f && m.lighting.opacity <= 1.0f))
            fail(p, "expected a number >= 0 and <= 1, got " + got(*x));
    }
    return m;
}

Object read_object(const json& v, const std::string& path, Warnings& warnings) {
    const json& o = expect_object(v, path);
    Object obj;
    const json* shape = find(o, "shape");
    const json* mesh = find(o, "mesh");
    if (shape && mesh) fail(path, "expected either \"shape\" or \"mesh\", not both");
    if (!shape && !mesh) fail(path, "expected a \"shape\" or a \"mesh\" key");
    if (mesh) {
        obj.shape = ShapeKind::Mesh;
        std::string p = child(path, "mesh");
        if (!mesh->is_string() || mesh->get_ref<const std::string&>().empty())
            fail(p, "expected a non-empty path string, got " + got(*mesh));
        obj.params.mesh = mesh->get<std::string>();
    } else {
        obj.shape = read_choice(*shape, child(path, "shape"), shape_key_names());
    }

    auto own_keys = shape_param_keys(obj.shape);
    warn_unknown(o, path, warnings,
                 {"name", "shape", "mesh", "translate", "rotate", "scale", "material", "spin"}, own_keys);
    // A parameter of another shape was warned about above and is not read.
    auto param = [&](std::string_view key) -> const json* {
        return std::find(own_keys.begin(), own_keys.end(), key) != own_keys.end() ? find(o, key)
                                                                                  : nullptr;
    };

    if (auto* x = find(o, "name")) obj.name = read_string(*x, child(path, "name"));
    ShapeParams& s = obj.params;
    if (auto* x = param("size")) s.size = read_positive(*x, child(path, "size"));
    if (auto* x = param("subdivisions"))
        s.subdivisions = read_int(*x, child(path, "subdivisions"), 1, max_subdivisions);
    if (auto* x = param("radius")) s.radius = read_positive(*x, child(path, "radius"));
    if (auto* x = param("slices")) s.slices = read_int(*x, child(path, "slices"), 3, max_slices_stacks);
    if (auto* x = param("stacks")) s.stacks = read_int(*x, child(path, "stacks"), 2, max_slices_stacks);
    if (auto* x = param("major_radius")) s.major_radius = read_positive(*x, child(path, "major_radius"));
    if (auto* x = param("minor_radius")) s.minor_radius = read_positive(*x, child(path, "minor_radius"));
    if (auto* x = param("tessellation"))
        s.tessellation = read_int(*x, child(path, "tessellation"), 1, max_tessellation);
    if (auto* x = param("fit")) s.fit = read_bool(*x, child(path, "fit"));
    if (obj.shape == ShapeKind::Torus && !(s.minor_radius < s.major_radius)) {
        // Blame the one written; with both written, the tube.
        if (const json* minor = find(o, "minor_radius"))
            fail(child(path, "minor_radius"), "expected a number < major_radius (" +
                                                  float_text(s.major_radius) + "), got " + got(*minor));
        fail(child(path, "major_radius"), "expected a number > minor_radius (" +
                                              float_text(s.minor_radius) + "), got " +
                                              got(*find(o, "major_radius")));
    }

    obj.transform = read_transform(o, path, warnings);
    if (auto* x = find(o, "spin")) {
        std::string p = child(path, "spin");
        const json& r = expect_object(*x, p);
        warn_unknown(r, p, warnings, {"axis", "degrees_per_second"});
        if (auto* a = find(r, "axis")) obj.spin.axis = read_direction(*a, child(p, "axis"));
        if (auto* d = find(r, "degrees_per_second"))
            obj.spin.degrees_per_second = read_float(*d, child(p, "degrees_per_second"), "a number");
    }
    if (auto* x = find(o, "material")) {
        obj.has_material = true;
        obj.material = read_material(*x, child(path, "material"), warnings);
    }
    return obj;
}

Scene read_scene(const json& root, Warnings& warnings) {
    if (!root.is_object()) fail("", "expected an object at the top level, got " + got(root));
    warn_unknown(root, "", warnings,
                 {"camera", "background", "ambient", "lights", "objects", "shading", "terms",
                  "specular_model", "gamma", "shadows", "normal_maps"});
    Scene scene;
    if (auto* x = find(root, "camera")) scene.camera = read_camera(*x, "camera", warnings);
    if (auto* x = find(root, "background")) scene.background = read_colour(*x, "background");
    if (auto* x = find(root, "ambient")) scene.ambient = read_colour(*x, "ambient");
    if (auto* x = find(root, "lights")) {
        const json& a = expect_array(*x, "lights");
        for (std::size_t i = 0; i < a.size(); ++i) {
            LightAnimation animation;
            scene.lights.push_back(read_light(a[i], index("lights", i), warnings, animation));
            scene.light_animations.push_back(animation);
        }
    }
    if (auto* x = find(root, "objects")) {
        const json& a = expect_array(*x, "objects");
        for (std::size_t i = 0; i < a.size(); ++i)
            scene.objects.push_back(read_object(a[i], index("objects", i), warnings));
    }
    if (auto* x = find(root, "shading")) scene.shading = read_choice<ShadingMode>(*x, "shading");
    if (auto* x = find(root, "terms")) scene.terms = read_choice<TermSet>(*x, "terms");
    if (auto* x = find(root, "specular_model"))
        scene.specular_model = read_choice<SpecularModel>(*x, "specular_model");
    if (auto* x = find(root, "gamma")) scene.gamma = read_choice<Gamma>(*x, "gamma");
    if (auto* x = find(root, "shadows")) scene.shadows = read_bool(*x, "shadows");
    if (auto* x = find(root, "normal_maps")) scene.normal_maps = read_bool(*x, "normal_maps");
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const std::string& name = scene.lights[i].follow;
        if (name.empty()) continue;
        bool found = std::any_of(scene.objects.begin(), scene.objects.end(),
                                 [&](const Object& o) { return o.name == name; });
        if (!found) fail(child(index("lights", i), "follow"), "no object is named " + got(json(name)));
    }
    return scene;
}

SceneLoadResult parse_or_throw_problem(const std::string& json_text, const std::string& name,
                                       const std::string& base_dir) {
    std::string_view text = json_text;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
    Warnings warnings(name);
    json root = parse_json(text, warnings);
    SceneLoadResult result;
    result.scene = read_scene(root, warnings);
    result.scene.base_dir = base_dir;
    result.warnings = warnings.take();
    return result;
}

std::string message(const std::string& name, const Problem& p) {
    return p.where.empty() ? name + ": " + p.what : name + ": " + p.where + ": " + p.what;
}

// ---------------------------------------------------------------------------
// Serialization
// ---------------------------------------------------------------------------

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
    switch (o.shape) {
        case ShapeKind::Plane:
            j["size"] = number(s.size);
            j["subdivisions"] = s.subdivisions;
            break;
        case ShapeKind::Sphere:
            j["radius"] = number(s.radius);
            j["slices"] = s.slices;
            j["stacks"] = s.stacks;
            break;
        case ShapeKind::Torus:
            j["major_radius"] = number(s.major_radius);
            j["minor_radius"] = number(s.minor_radius);
            j["slices"] = s.slices;
            j["stacks"] = s.stacks;
            break;
        case ShapeKind::Cube:
            j["size"] = number(s.size);
            break;
        case ShapeKind::Teapot:
            j["size"] = number(s.size);
            j["tessellation"] = s.tessellation;
            break;
        case ShapeKind::Mesh:
            j["mesh"] = s.mesh;
            if (s.fit) j["fit"] = true;  // written only when set, as files usually have it
            break;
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

// ---------------------------------------------------------------------------
// Public functions
// ---------------------------------------------------------------------------

SceneLoadResult parse_scene(const std::string& json_text, const std::string& name,
                            const std::string& base_dir) {
    try {
        return parse_or_throw_problem(json_text, name, base_dir);
    } catch (const Problem& p) {
        throw SceneError(message(name, p));
    }
}

SceneLoadResult load_scene_file(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw SceneError(path + ": cannot open: " + errno_text(errno));
    std::string text;
    std::string problem;
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        problem = "cannot read: " + errno_text(errno);
    } else if (S_ISDIR(st.st_mode)) {
        problem = "is a directory";
    } else if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > json_reader::max_text_bytes) {
        problem = "too large (more than 64 MiB)";
    } else {
        // Read to the limit and one byte past it, so pipes and devices
        // (no size to ask) are bounded too.
        char buf[1 << 16];
        while (text.size() <= json_reader::max_text_bytes) {
            ssize_t n = ::read(fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                problem = "cannot read: " + errno_text(errno);
                break;
            }
            if (n == 0) break;
            text.append(buf, static_cast<std::size_t>(n));
        }
        if (problem.empty() && text.size() > json_reader::max_text_bytes) problem = "too large (more than 64 MiB)";
        if (problem.empty() && text.empty()) problem = "empty file";
    }
    ::close(fd);
    if (!problem.empty()) throw SceneError(path + ": " + problem);
    return parse_scene(text, path, std::filesystem::path(path).parent_path().string());
}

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
        parse_or_throw_problem(text, path, "");
    } catch (const Problem& p) {
        throw SceneError(message(path + ": cannot write: invalid scene", p));
    }

    try {
        write_file_atomically(path, text);
    } catch (const FileWriteError& e) {
        throw SceneError(path + ": cannot write: " + e.what());
    }
}

}  // namespace lightlab
