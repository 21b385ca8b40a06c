// Scene files (JSON, docs/scene-format.md): parsing with validation into the
// structs of scene.hpp, and the loading of a file. The writing is in
// scene_file_write.cpp; the shapes' parameters in shape_params.cpp.
// See also tests/cpu/test_scene_file.cpp, which pins every message below.
#include "scene/scene_file.hpp"

#include "scene/float_text.hpp"
#include "scene/json_reader.hpp"
#include "scene/scene_limits.hpp"  // the limits, documented in docs/scene-format.md
#include "scene/shape_params.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <span>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lightlab {
namespace {

using namespace json_reader;  // json, Problem, fail, got, child, index, read_float, ...

std::string errno_text(int err) { return std::generic_category().message(err); }

// ---------------------------------------------------------------------------
// Message pieces
// ---------------------------------------------------------------------------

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
        if (m.lighting.shininess > kMaxShininess)
            fail(p, "expected a number <= " + float_text(kMaxShininess) + ", got " + got(*x));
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

    // A parameter of another shape is an unknown key for this one, and not read.
    std::span<const ShapeParam> params = shape_params(obj.shape);
    std::vector<std::string_view> own_keys;
    for (const ShapeParam& param : params) own_keys.push_back(param.key);
    warn_unknown(o, path, warnings,
                 {"name", "shape", "mesh", "translate", "rotate", "scale", "material", "spin"}, own_keys);

    if (auto* x = find(o, "name")) obj.name = read_string(*x, child(path, "name"));
    ShapeParams& s = obj.params;
    for (const ShapeParam& param : params) {
        const json* x = find(o, param.key);
        if (!x) continue;
        std::string p = child(path, param.key);
        if (param.real) s.*param.real = read_positive(*x, p);
        if (param.count) s.*param.count = read_int(*x, p, param.min, param.max);
        if (param.flag) s.*param.flag = read_bool(*x, p);
    }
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

}  // namespace

// ---------------------------------------------------------------------------
// Public functions
// ---------------------------------------------------------------------------

Scene scene_from_json(const json& root, Warnings& warnings) { return read_scene(root, warnings); }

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

}  // namespace lightlab
