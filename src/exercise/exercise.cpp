// Exercise files: JSON -> Exercise, every problem one line naming the key path.
#include "exercise/exercise.hpp"

#include "scene/enum_names.hpp"
#include "scene/json_reader.hpp"
#include "scene/scene_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace lightlab {

namespace {

using namespace json_reader;  // json, Problem, fail, find, got, child, index, expect_object, ...

constexpr std::uintmax_t kMaxExerciseBytes = 4u << 20;

// --- The exercise schema's values: each names the path it rejects ---

const json& member(const json& object, const std::string& path, const char* key) {
    const json* v = find(object, key);
    if (!v) fail(path, std::string("missing \"") + key + "\"");
    return *v;
}
std::string non_empty_string(const json& v, const std::string& path) {
    if (!v.is_string() || v.get_ref<const std::string&>().empty())
        fail(path, "expected a non-empty string, got " + got(v));
    return v.get<std::string>();
}
std::string identifier(const json& v, const std::string& path) {
    std::string s = non_empty_string(v, path);
    for (char c : s)
        if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
            fail(path, "expected an id of a-z, 0-9 and _, got \"" + s + "\"");
    return s;
}
std::string format(double d) {
    std::ostringstream s;
    s << d;
    return s.str();
}
double number(const json& v, const std::string& path, double min, double max) {
    if (!v.is_number() || !(v.get<double>() >= min) || !(v.get<double>() <= max))
        fail(path, "expected a number from " + format(min) + " to " + format(max) + ", got " + got(v));
    return v.get<double>();
}
BilingualText text(const json& v, const std::string& path) {
    expect_object(v, path);
    return {non_empty_string(member(v, path, "en"), child(path, "en")),
            non_empty_string(member(v, path, "hu"), child(path, "hu"))};
}
glm::vec3 vec3(const json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers, got " + got(v));
    glm::vec3 r;
    for (std::size_t i = 0; i < 3; ++i) r[int(i)] = float(number(v[i], index(path, i), -1e6, 1e6));
    return r;
}
// An exercise file is strict: a key it does not know is an error, not a warning.
void known_keys(const json& v, const std::string& path, std::initializer_list<std::string_view> keys) {
    for (const auto& item : v.items())
        if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) fail(child(path, item.key()), "unknown key");
}
// A warning of the scene reader or the parser as an error: its text without
// what the lenient reader does about it (" (ignored)", " (the last one is used)").
[[noreturn]] void fail_warning(const Problem& warning, const std::string& prefix) {
    std::string what = warning.what;
    for (const std::string tail : {" (ignored)", " (the last one is used)"})
        if (what.size() > tail.size() && what.compare(what.size() - tail.size(), tail.size(), tail) == 0)
            what.resize(what.size() - tail.size());
    fail(prefix.empty() ? warning.where : prefix + "." + warning.where, what);
}

// The sheet's set-up: one light, point or directional, no attenuation, the
// Phong equation as the sheet writes it. Anything else the student's
// interface could not express.
void check_scene(const Scene& s, const std::string& path) {
    if (s.lights.size() != 1) fail(path + ".lights", "expected exactly one light (the student's light_pos)");
    const Light& l = s.lights[0];
    const std::string lp = path + ".lights[0]";
    if (l.type == LightType::Spot) fail(lp + ".type", "expected \"point\" or \"directional\" (light_pos.w 1 or 0)");
    if (!l.enabled) fail(lp + ".enabled", "the exercise's light must be enabled");
    if (l.attenuation != glm::vec3(1, 0, 0)) fail(lp + ".attenuation", "the sheet has no attenuation: [1, 0, 0]");
    if (l.range > 0.0f) fail(lp + ".range", "the sheet's lights have no range");
    if (!l.follow.empty()) fail(lp + ".follow", "the sheet's light follows nothing");
    if (l.cast_shadows) fail(lp + ".shadows", "the sheet has no shadows");
    if (!s.light_animations.empty() && s.light_animations[0].enabled) fail(lp + ".animation", "the checker's light stands still");
    if (s.shading != ShadingMode::Phong) fail(path + ".shading", "the exercise is Phong shading");
    if (s.terms != TermSet::ADS) fail(path + ".terms", "the exercise sums all three terms");
    if (s.specular_model != SpecularModel::Phong) fail(path + ".specular_model", "the sheet's specular is Phong's");
    if (s.gamma != Gamma::Linear) fail(path + ".gamma", "the sheet writes colours linearly");
    if (s.objects.empty()) fail(path + ".objects", "expected at least one object");
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const Object& o = s.objects[i];
        const std::string op = path + ".objects[" + std::to_string(i) + "]";
        if (o.spin.degrees_per_second != 0.0f) fail(op + ".spin", "the checker's objects stand still");
        if (o.material.maps.any()) fail(op + ".material", "the student's shader has no lighting maps");
        if (o.material.lighting.unlit || o.material.lighting.emission != glm::vec3(0.0f) ||
            o.material.lighting.opacity != 1.0f)
            fail(op + ".material", "the student's shader has no emission, unlit surfaces or opacity");
    }
}

ExerciseScene read_scene(const std::string& scene_name, const json& v, const std::string& path,
                         const std::string& base_dir) {
    expect_object(v, path);
    known_keys(v, path, {"scene", "worldIT_column3"});
    ExerciseScene out;
    out.name = scene_name;
    const std::string sp = child(path, "scene");
    const json& scene_json = expect_object(member(v, path, "scene"), sp);
    // The scene-file reader names its key paths from the scene; ours go in front.
    Warnings warnings("");
    try {
        out.scene = scene_from_json(scene_json, warnings);
    } catch (const Problem& p) {
        fail(p.where.empty() ? sp : sp + "." + p.where, p.what);
    }
    if (warnings.first()) fail_warning(*warnings.first(), sp);  // a teacher's typo must not pass unseen
    out.scene.base_dir = base_dir;
    check_scene(out.scene, sp);
    if (const json* c3 = find(v, "worldIT_column3")) out.normal_matrix_column3 = vec3(*c3, child(path, "worldIT_column3"));
    return out;
}

void set_pitfall_or_fail(Pitfalls& pitfalls, const json& v, const std::string& path);

// "terms": the letters of the terms the sum keeps, in the sheet's order:
// "DS" is the sum without the ambient term, "" none of them.
TermMask term_mask(const json& v, const std::string& path) {
    if (!v.is_string()) fail(path, "expected a string of the terms the sum keeps (\"DS\"; \"\" for none), got " + got(v));
    const std::string s = v.get<std::string>();
    static const std::string order = "ADS";
    TermMask t{false, false, false};
    std::size_t next = 0;  // letters in order, each once
    for (char c : s) {
        const std::size_t at = order.find(c, next);
        if (at == std::string::npos)
            fail(path, "expected the terms the sum keeps, some of A, D and S in that order (\"DS\"), got \"" + s + "\"");
        (at == 0 ? t.ambient : at == 1 ? t.diffuse : t.specular) = true;
        next = at + 1;
    }
    return t;
}

template <class E>
E enum_value(const json& v, const std::string& path) {
    const std::string s = non_empty_string(v, path);
    if (auto e = from_name<E>(s)) return *e;
    fail(path, "expected " + spoken_list<E>() + ", got \"" + s + "\"");
}

// A mistake's "pitfalls", "terms", "specular_model" and "shading": what the
// reference draws differently. At least one must change the picture.
void read_reference_variant(const json& m, const std::string& p, ReferenceVariant& out) {
    if (const json* pits = find(m, "pitfalls")) {
        expect_array(*pits, p + ".pitfalls");
        if (pits->empty()) fail(p + ".pitfalls", "expected at least one pitfall");
        for (std::size_t k = 0; k < pits->size(); ++k)
            set_pitfall_or_fail(out.pitfalls, (*pits)[k], p + ".pitfalls[" + std::to_string(k) + "]");
    }
    if (const json* t = find(m, "terms")) out.terms = term_mask(*t, p + ".terms");
    if (const json* sm = find(m, "specular_model")) out.specular_model = enum_value<SpecularModel>(*sm, p + ".specular_model");
    if (const json* sh = find(m, "shading")) out.shading = enum_value<ShadingMode>(*sh, p + ".shading");
    // The exercise's scenes are Phong's equation, Phong-shaded (check_scene).
    const bool changes = find(m, "pitfalls") || !(out.terms == TermMask{}) ||
                         out.specular_model.value_or(SpecularModel::Phong) != SpecularModel::Phong ||
                         out.shading.value_or(ShadingMode::Phong) != ShadingMode::Phong;
    if (!changes)
        fail(p, "expected \"pitfalls\", \"terms\" other than \"ADS\", or a \"specular_model\" or \"shading\" "
                "other than the scene's: what the reference draws differently");
}

}  // namespace

bool set_pitfall(Pitfalls& pitfalls, const std::string& name) {
    for (const NamedPitfall& p : pitfall_names())  // scene/enum_names.hpp
        if (p.name == name) {
            pitfalls.*(p.flag) = true;
            return true;
        }
    return false;
}

const InterfaceVariable* ExerciseInterface::find(const std::vector<InterfaceVariable>& list, const std::string& name) const {
    for (const InterfaceVariable& v : list)
        if (std::find(v.names.begin(), v.names.end(), name) != v.names.end()) return &v;
    return nullptr;
}

namespace {

std::vector<std::string> glsl_names(const json& v, const std::string& path) {
    expect_array(v, path);
    if (v.empty()) fail(path, "expected at least one name");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string p = index(path, i), s = non_empty_string(v[i], p);
        for (char c : s)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) fail(p, "\"" + s + "\" is not a GLSL name");
        out.push_back(s);
    }
    return out;
}

// One list of the interface: [{"names": [...], "types": [...], "location": n}].
std::vector<InterfaceVariable> read_variables(const json& v, const std::string& path, bool with_location) {
    expect_array(v, path);
    std::vector<InterfaceVariable> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string p = index(path, i);
        expect_object(v[i], p);
        known_keys(v[i], p, with_location ? std::initializer_list<std::string_view>{"names", "types", "location"}
                                          : std::initializer_list<std::string_view>{"names", "types"});
        InterfaceVariable var;
        var.names = glsl_names(member(v[i], p, "names"), child(p, "names"));
        var.types = glsl_names(member(v[i], p, "types"), child(p, "types"));
        if (with_location) var.location = int(number(member(v[i], p, "location"), child(p, "location"), 0, 15));
        for (const InterfaceVariable& before : out)
            for (const std::string& n : var.names)
                if (std::find(before.names.begin(), before.names.end(), n) != before.names.end())
                    fail(child(p, "names"), "\"" + n + "\" is given twice");
        out.push_back(std::move(var));
    }
    return out;
}

ExerciseInterface read_interface(const json& v, const std::string& path) {
    expect_object(v, path);
    known_keys(v, path, {"inputs", "varyings", "uniforms", "output", "light_dir"});
    ExerciseInterface out;
    if (auto it = v.find("inputs"); it != v.end()) out.inputs = read_variables(*it, child(path, "inputs"), true);
    if (auto it = v.find("varyings"); it != v.end()) out.varyings = read_variables(*it, child(path, "varyings"), false);
    if (auto it = v.find("uniforms"); it != v.end()) out.uniforms = read_variables(*it, child(path, "uniforms"), false);
    if (auto it = v.find("output"); it != v.end()) out.output = glsl_names(json::array({*it}), child(path, "output"))[0];
    if (auto it = v.find("light_dir"); it != v.end()) {
        const std::string way = non_empty_string(*it, child(path, "light_dir"));
        if (way != "towards_light" && way != "from_light")
            fail(child(path, "light_dir"), "expected \"towards_light\" or \"from_light\", got \"" + way + "\"");
        out.light_dir_towards_light = way == "towards_light";
    }
    return out;
}

}  // namespace

namespace {

void set_pitfall_or_fail(Pitfalls& pitfalls, const json& v, const std::string& path) {
    const std::string pit = non_empty_string(v, path);
    if (set_pitfall(pitfalls, pit)) return;
    std::string known;
    for (const NamedPitfall& n : pitfall_names()) known += (known.empty() ? "" : ", ") + std::string(n.name);
    fail(path, "unknown pitfall \"" + pit + "\" (known: " + known + ")");
}

// The exercise from its parsed JSON; throws Problem.
Exercise read_exercise(const json& root, const std::string& name, const std::string& base_dir) {
    expect_object(root, "");
    known_keys(root, "", {"exercise", "title", "files", "interface", "solution", "image_size", "tolerance", "scenes", "steps",
                          "mistakes"});
    Exercise ex;
    ex.path = name;
    ex.name = identifier(member(root, "", "exercise"), "exercise");
    ex.title = text(member(root, "", "title"), "title");
    if (auto it = root.find("files"); it != root.end()) {
        expect_object(*it, "files");
        known_keys(*it, "files", {"vertex", "fragment"});
        ex.vertex_file = non_empty_string(member(*it, "files", "vertex"), "files.vertex");
        ex.fragment_file = non_empty_string(member(*it, "files", "fragment"), "files.fragment");
        for (const auto* f : {&ex.vertex_file, &ex.fragment_file})
            if (f->find('/') != std::string::npos || f->find('\\') != std::string::npos || *f == "." || *f == "..")
                fail(f == &ex.vertex_file ? "files.vertex" : "files.fragment", "expected a file name without a folder");
    }
    if (auto it = root.find("interface"); it != root.end()) ex.interface = read_interface(*it, "interface");
    if (auto it = root.find("solution"); it != root.end()) {
        namespace fs = std::filesystem;
        const std::string folder = non_empty_string(*it, "solution");
        ex.solution_dir = (fs::path(base_dir) / folder).string();
        std::error_code ec;
        for (const std::string* f : {&ex.vertex_file, &ex.fragment_file})
            if (!fs::is_regular_file(fs::path(ex.solution_dir) / *f, ec))
                fail("solution", "the folder " + folder + " has no " + *f);
    }
    if (auto it = root.find("image_size"); it != root.end()) {
        if (!it->is_array() || it->size() != 2) fail("image_size", "expected [width, height], got " + got(*it));
        ex.width = int(number((*it)[0], "image_size[0]", 8, 1024));
        ex.height = int(number((*it)[1], "image_size[1]", 8, 1024));
        if (ex.width != (*it)[0].get<double>() || ex.height != (*it)[1].get<double>())
            fail("image_size", "expected whole numbers");
    }
    if (auto it = root.find("tolerance"); it != root.end()) {
        expect_object(*it, "tolerance");
        known_keys(*it, "tolerance", {"mean", "max"});
        ex.tolerance.mean = number(member(*it, "tolerance", "mean"), "tolerance.mean", 0.0, 255.0);
        ex.tolerance.max = int(number(member(*it, "tolerance", "max"), "tolerance.max", 0, 255));
    }

    // --- Mistakes: id -> pitfalls ---
    std::map<std::string, std::size_t> mistake_index;
    const json& mistakes = expect_array(member(root, "", "mistakes"), "mistakes");
    for (std::size_t i = 0; i < mistakes.size(); ++i) {
        const std::string p = "mistakes[" + std::to_string(i) + "]";
        const json& m = expect_object(mistakes[i], p);
        known_keys(m, p, {"id", "pitfalls", "terms", "specular_model", "shading", "or", "explain"});
        ExerciseMistake mistake;
        mistake.id = identifier(member(m, p, "id"), p + ".id");
        if (mistake_index.count(mistake.id)) fail(p + ".id", "\"" + mistake.id + "\" is given twice");
        read_reference_variant(m, p, mistake.reference);
        if (const json* alt = find(m, "or")) {
            expect_object(*alt, p + ".or");
            known_keys(*alt, p + ".or", {"pitfalls", "terms", "specular_model", "shading"});
            read_reference_variant(*alt, p + ".or", mistake.alternative.emplace());
        }
        mistake.explanation = text(member(m, p, "explain"), p + ".explain");
        mistake_index[mistake.id] = ex.mistakes.size();
        ex.mistakes.push_back(std::move(mistake));
    }

    // --- Scenes by name ---
    std::map<std::string, std::size_t> scene_index;
    const json& scenes = expect_object(member(root, "", "scenes"), "scenes");
    for (auto it = scenes.begin(); it != scenes.end(); ++it) {
        const std::string p = child("scenes", it.key());
        scene_index[it.key()] = ex.scenes.size();
        ex.scenes.push_back(read_scene(it.key(), it.value(), p, base_dir));
    }

    // --- Steps in the sheet's order ---
    std::set<std::string> step_ids;
    const json& steps = expect_array(member(root, "", "steps"), "steps");
    if (steps.empty()) fail("steps", "expected at least one step");
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const std::string p = "steps[" + std::to_string(i) + "]";
        const json& s = expect_object(steps[i], p);
        known_keys(s, p, {"id", "title", "hint", "stage", "output", "needs", "points", "scenes", "mistakes"});
        ExerciseStep step;
        step.id = identifier(member(s, p, "id"), p + ".id");
        if (!step_ids.insert(step.id).second) fail(p + ".id", "\"" + step.id + "\" is given twice");
        step.title = text(member(s, p, "title"), p + ".title");
        step.hint = text(member(s, p, "hint"), p + ".hint");
        if (auto it = s.find("stage"); it != s.end()) {
            const std::string stage = non_empty_string(*it, p + ".stage");
            if (stage == "vertex") step.stage = StepStage::Vertex;
            else if (stage == "fragment") step.stage = StepStage::Fragment;
            else if (stage == "together") step.stage = StepStage::Together;
            else fail(p + ".stage", "\"" + stage + "\" is not a stage (vertex, fragment, together)");
        }
        if (auto it = s.find("output"); it != s.end()) {
            const std::string output = non_empty_string(*it, p + ".output");
            if (step.stage != StepStage::Vertex) fail(p + ".output", "only a vertex step has an output to judge");
            if (output == "position") step.output = StageOutput::Position;
            else if (output == "normal") step.output = StageOutput::Normal;
            else fail(p + ".output", "\"" + output + "\" is not a vertex output (position, normal)");
        } else if (step.stage == StepStage::Vertex) {
            fail(p, "a vertex step needs \"output\": \"position\" or \"normal\"");
        }
        if (auto it = s.find("needs"); it != s.end()) {
            expect_array(*it, p + ".needs");
            for (std::size_t k = 0; k < it->size(); ++k) {
                const std::string np = p + ".needs[" + std::to_string(k) + "]";
                const std::string need = non_empty_string((*it)[k], np);
                std::size_t j = 0;
                while (j < ex.steps.size() && ex.steps[j].id != need) ++j;
                if (j == ex.steps.size())
                    fail(np, "\"" + need + "\" is not an earlier step (a step needs only steps before it)");
                step.needs.push_back(j);
            }
        }
        if (auto it = s.find("points"); it != s.end()) step.points = number(*it, p + ".points", 0.0, kMaxStepPoints);
        const json& sc = expect_array(member(s, p, "scenes"), p + ".scenes");
        if (sc.empty()) fail(p + ".scenes", "expected at least one scene");
        for (std::size_t k = 0; k < sc.size(); ++k) {
            const std::string sp = p + ".scenes[" + std::to_string(k) + "]";
            auto found = scene_index.find(non_empty_string(sc[k], sp));
            if (found == scene_index.end()) fail(sp, "no scene \"" + sc[k].get<std::string>() + "\" in \"scenes\"");
            step.scenes.push_back(found->second);
        }
        if (auto it = s.find("mistakes"); it != s.end()) {
            expect_array(*it, p + ".mistakes");
            for (std::size_t k = 0; k < it->size(); ++k) {
                const std::string mp = p + ".mistakes[" + std::to_string(k) + "]";
                auto found = mistake_index.find(non_empty_string((*it)[k], mp));
                if (found == mistake_index.end())
                    fail(mp, "no mistake \"" + (*it)[k].get<std::string>() + "\" in \"mistakes\"");
                step.mistakes.push_back(found->second);
            }
        }
        ex.steps.push_back(std::move(step));
    }
    return ex;
}

}  // namespace

Exercise parse_exercise(const std::string& json_text, const std::string& name, const std::string& base_dir) {
    std::string_view body = json_text;
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);  // UTF-8 BOM, as a scene file may have
    Warnings warnings(name);
    try {
        json root;
        try {
            root = parse_json(body, warnings);
        } catch (const Problem& p) {
            fail("", "not valid JSON (" + (p.where.empty() ? "" : p.where + ": ") + p.what + ")");
        }
        if (warnings.first()) fail_warning(*warnings.first(), "");  // a key given twice
        return read_exercise(root, name, base_dir);
    } catch (const Problem& p) {
        throw ExerciseError(name + ": " + (p.where.empty() ? "" : p.where + ": ") + p.what);
    }
}

double max_score(const Exercise& exercise) {
    double sum = 0.0;
    for (const ExerciseStep& step : exercise.steps) sum += step.points;
    return sum;
}

Exercise load_exercise_file(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw ExerciseError(path + ": not a readable file");
    if (fs::file_size(path, ec) > kMaxExerciseBytes) throw ExerciseError(path + ": larger than 4 MiB");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ExerciseError(path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_exercise(text.str(), path, fs::path(path).parent_path().string());
}

}  // namespace lightlab
