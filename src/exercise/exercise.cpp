// Exercise files: JSON -> Exercise, every problem one line naming the key path.
#include "exercise/exercise.hpp"

#include "scene/enum_names.hpp"

#include "scene/scene_file.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace lightlab {

namespace {

using nlohmann::json;

constexpr std::uintmax_t kMaxExerciseBytes = 4u << 20;


// Reads one file's JSON; every failure names the file and the key path.
class Reader {
public:
    explicit Reader(std::string name) : name_(std::move(name)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw ExerciseError(name_ + ": " + (path.empty() ? "" : path + ": ") + what);
    }

    const json& member(const json& object, const std::string& path, const char* key) const {
        auto it = object.find(key);
        if (it == object.end()) fail(path, std::string("missing \"") + key + "\"");
        return *it;
    }
    const json& object(const json& v, const std::string& path) const {
        if (!v.is_object()) fail(path, "expected an object, got " + kind(v));
        return v;
    }
    const json& array(const json& v, const std::string& path) const {
        if (!v.is_array()) fail(path, "expected an array, got " + kind(v));
        return v;
    }
    std::string string(const json& v, const std::string& path) const {
        if (!v.is_string() || v.get_ref<const std::string&>().empty())
            fail(path, "expected a non-empty string, got " + kind(v));
        return v.get<std::string>();
    }
    std::string identifier(const json& v, const std::string& path) const {
        std::string s = string(v, path);
        for (char c : s)
            if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
                fail(path, "expected an id of a-z, 0-9 and _, got \"" + s + "\"");
        return s;
    }
    double number(const json& v, const std::string& path, double min, double max) const {
        if (!v.is_number() || !(v.get<double>() >= min) || !(v.get<double>() <= max))
            fail(path, "expected a number from " + format(min) + " to " + format(max) + ", got " + kind(v));
        return v.get<double>();
    }
    BilingualText text(const json& v, const std::string& path) const {
        object(v, path);
        return {string(member(v, path, "en"), path + ".en"), string(member(v, path, "hu"), path + ".hu")};
    }
    glm::vec3 vec3(const json& v, const std::string& path) const {
        if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers, got " + kind(v));
        glm::vec3 r;
        for (int i = 0; i < 3; ++i) r[i] = float(number(v[i], path + "[" + std::to_string(i) + "]", -1e6, 1e6));
        return r;
    }
    void known_keys(const json& v, const std::string& path, std::initializer_list<const char*> keys) const {
        for (auto it = v.begin(); it != v.end(); ++it) {
            bool known = false;
            for (const char* k : keys) known = known || it.key() == k;
            if (!known) fail(path.empty() ? it.key() : path + "." + it.key(), "unknown key");
        }
    }

    static std::string kind(const json& v) {
        std::string s = v.dump();
        if (s.size() > 40) s = s.substr(0, 37) + "...";
        return s;
    }
    static std::string format(double d) {
        std::ostringstream s;
        s << d;
        return s.str();
    }
    const std::string& name() const { return name_; }

private:
    std::string name_;
};

// The sheet's set-up: one light, point or directional, no attenuation, the
// Phong equation as the sheet writes it. Anything else the student's
// interface could not express.
void check_scene(const Reader& r, const Scene& s, const std::string& path) {
    if (s.lights.size() != 1) r.fail(path + ".lights", "expected exactly one light (the student's light_pos)");
    const Light& l = s.lights[0];
    const std::string lp = path + ".lights[0]";
    if (l.type == LightType::Spot) r.fail(lp + ".type", "expected \"point\" or \"directional\" (light_pos.w 1 or 0)");
    if (!l.enabled) r.fail(lp + ".enabled", "the exercise's light must be enabled");
    if (l.attenuation != glm::vec3(1, 0, 0)) r.fail(lp + ".attenuation", "the sheet has no attenuation: [1, 0, 0]");
    if (l.range > 0.0f) r.fail(lp + ".range", "the sheet's lights have no range");
    if (!l.follow.empty()) r.fail(lp + ".follow", "the sheet's light follows nothing");
    if (l.cast_shadows) r.fail(lp + ".shadows", "the sheet has no shadows");
    if (!s.light_animations.empty() && s.light_animations[0].enabled) r.fail(lp + ".animation", "the checker's light stands still");
    if (s.shading != ShadingMode::Phong) r.fail(path + ".shading", "the exercise is Phong shading");
    if (s.terms != TermSet::ADS) r.fail(path + ".terms", "the exercise sums all three terms");
    if (s.specular_model != SpecularModel::Phong) r.fail(path + ".specular_model", "the sheet's specular is Phong's");
    if (s.gamma != Gamma::Linear) r.fail(path + ".gamma", "the sheet writes colours linearly");
    if (s.objects.empty()) r.fail(path + ".objects", "expected at least one object");
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const Object& o = s.objects[i];
        const std::string op = path + ".objects[" + std::to_string(i) + "]";
        if (o.spin.degrees_per_second != 0.0f) r.fail(op + ".spin", "the checker's objects stand still");
        if (o.material.maps.any()) r.fail(op + ".material", "the student's shader has no lighting maps");
        if (o.material.lighting.unlit || o.material.lighting.emission != glm::vec3(0.0f) ||
            o.material.lighting.opacity != 1.0f)
            r.fail(op + ".material", "the student's shader has no emission, unlit surfaces or opacity");
    }
}

ExerciseScene read_scene(const Reader& r, const std::string& scene_name, const json& v, const std::string& path,
                         const std::string& base_dir) {
    r.object(v, path);
    r.known_keys(v, path, {"scene", "worldIT_column3"});
    ExerciseScene out;
    out.name = scene_name;
    const std::string sp = path + ".scene";
    const json& scene_json = r.object(r.member(v, path, "scene"), sp);
    // The scene-file reader names its own key paths; put ours in front.
    const std::string marker = "\x01";
    auto rewrite = [&](const std::string& message) {
        std::string rest = message.rfind(marker + ": ", 0) == 0 ? message.substr(marker.size() + 2) : message;
        return r.name() + ": " + sp + "." + rest;
    };
    try {
        SceneLoadResult loaded = parse_scene(scene_json.dump(), marker, base_dir);
        if (!loaded.warnings.empty()) {  // a teacher's typo must not pass unseen: an error here
            std::string w = loaded.warnings.front();
            const std::string ignored = " (ignored)";
            if (w.size() > ignored.size() && w.compare(w.size() - ignored.size(), ignored.size(), ignored) == 0)
                w.resize(w.size() - ignored.size());
            throw ExerciseError(rewrite(w));
        }
        out.scene = std::move(loaded.scene);
    } catch (const SceneError& e) {
        throw ExerciseError(rewrite(e.what()));
    }
    check_scene(r, out.scene, sp);
    if (auto it = v.find("worldIT_column3"); it != v.end())
        out.normal_matrix_column3 = r.vec3(*it, path + ".worldIT_column3");
    return out;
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

Exercise parse_exercise(const std::string& json_text, const std::string& name, const std::string& base_dir) {
    Reader r(name);
    json root;
    try {
        root = json::parse(json_text);
    } catch (const json::parse_error& e) {
        r.fail("", std::string("not valid JSON (") + e.what() + ")");
    }
    r.object(root, "");
    r.known_keys(root, "", {"exercise", "title", "files", "solution", "image_size", "tolerance", "scenes", "steps", "mistakes"});
    Exercise ex;
    ex.path = name;
    ex.name = r.identifier(r.member(root, "", "exercise"), "exercise");
    ex.title = r.text(r.member(root, "", "title"), "title");
    if (auto it = root.find("files"); it != root.end()) {
        r.object(*it, "files");
        r.known_keys(*it, "files", {"vertex", "fragment"});
        ex.vertex_file = r.string(r.member(*it, "files", "vertex"), "files.vertex");
        ex.fragment_file = r.string(r.member(*it, "files", "fragment"), "files.fragment");
        for (const auto* f : {&ex.vertex_file, &ex.fragment_file})
            if (f->find('/') != std::string::npos || f->find('\\') != std::string::npos || *f == "." || *f == "..")
                r.fail(f == &ex.vertex_file ? "files.vertex" : "files.fragment", "expected a file name without a folder");
    }
    if (auto it = root.find("solution"); it != root.end()) {
        namespace fs = std::filesystem;
        const std::string folder = r.string(*it, "solution");
        ex.solution_dir = (fs::path(base_dir) / folder).string();
        std::error_code ec;
        for (const std::string* f : {&ex.vertex_file, &ex.fragment_file})
            if (!fs::is_regular_file(fs::path(ex.solution_dir) / *f, ec))
                r.fail("solution", "the folder " + folder + " has no " + *f);
    }
    if (auto it = root.find("image_size"); it != root.end()) {
        if (!it->is_array() || it->size() != 2) r.fail("image_size", "expected [width, height], got " + Reader::kind(*it));
        ex.width = int(r.number((*it)[0], "image_size[0]", 8, 1024));
        ex.height = int(r.number((*it)[1], "image_size[1]", 8, 1024));
        if (ex.width != (*it)[0].get<double>() || ex.height != (*it)[1].get<double>())
            r.fail("image_size", "expected whole numbers");
    }
    if (auto it = root.find("tolerance"); it != root.end()) {
        r.object(*it, "tolerance");
        r.known_keys(*it, "tolerance", {"mean", "max"});
        ex.tolerance.mean = r.number(r.member(*it, "tolerance", "mean"), "tolerance.mean", 0.0, 255.0);
        ex.tolerance.max = int(r.number(r.member(*it, "tolerance", "max"), "tolerance.max", 0, 255));
    }

    // --- Mistakes: id -> pitfalls ---
    std::map<std::string, std::size_t> mistake_index;
    const json& mistakes = r.array(r.member(root, "", "mistakes"), "mistakes");
    for (std::size_t i = 0; i < mistakes.size(); ++i) {
        const std::string p = "mistakes[" + std::to_string(i) + "]";
        const json& m = r.object(mistakes[i], p);
        r.known_keys(m, p, {"id", "pitfalls", "explain"});
        ExerciseMistake mistake;
        mistake.id = r.identifier(r.member(m, p, "id"), p + ".id");
        if (mistake_index.count(mistake.id)) r.fail(p + ".id", "\"" + mistake.id + "\" is given twice");
        const json& pits = r.array(r.member(m, p, "pitfalls"), p + ".pitfalls");
        if (pits.empty()) r.fail(p + ".pitfalls", "expected at least one pitfall");
        for (std::size_t k = 0; k < pits.size(); ++k) {
            const std::string pp = p + ".pitfalls[" + std::to_string(k) + "]";
            std::string pit = r.string(pits[k], pp);
            if (!set_pitfall(mistake.pitfalls, pit)) {
                std::string known;
                for (const NamedPitfall& n : pitfall_names()) known += (known.empty() ? "" : ", ") + std::string(n.name);
                r.fail(pp, "unknown pitfall \"" + pit + "\" (known: " + known + ")");
            }
        }
        mistake.explanation = r.text(r.member(m, p, "explain"), p + ".explain");
        mistake_index[mistake.id] = ex.mistakes.size();
        ex.mistakes.push_back(std::move(mistake));
    }

    // --- Scenes by name ---
    std::map<std::string, std::size_t> scene_index;
    const json& scenes = r.object(r.member(root, "", "scenes"), "scenes");
    for (auto it = scenes.begin(); it != scenes.end(); ++it) {
        const std::string p = "scenes." + it.key();
        scene_index[it.key()] = ex.scenes.size();
        ex.scenes.push_back(read_scene(r, it.key(), it.value(), p, base_dir));
    }

    // --- Steps in the sheet's order ---
    std::set<std::string> step_ids;
    const json& steps = r.array(r.member(root, "", "steps"), "steps");
    if (steps.empty()) r.fail("steps", "expected at least one step");
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const std::string p = "steps[" + std::to_string(i) + "]";
        const json& s = r.object(steps[i], p);
        r.known_keys(s, p, {"id", "title", "hint", "scenes", "mistakes"});
        ExerciseStep step;
        step.id = r.identifier(r.member(s, p, "id"), p + ".id");
        if (!step_ids.insert(step.id).second) r.fail(p + ".id", "\"" + step.id + "\" is given twice");
        step.title = r.text(r.member(s, p, "title"), p + ".title");
        step.hint = r.text(r.member(s, p, "hint"), p + ".hint");
        const json& sc = r.array(r.member(s, p, "scenes"), p + ".scenes");
        if (sc.empty()) r.fail(p + ".scenes", "expected at least one scene");
        for (std::size_t k = 0; k < sc.size(); ++k) {
            const std::string sp = p + ".scenes[" + std::to_string(k) + "]";
            auto found = scene_index.find(r.string(sc[k], sp));
            if (found == scene_index.end()) r.fail(sp, "no scene \"" + sc[k].get<std::string>() + "\" in \"scenes\"");
            step.scenes.push_back(found->second);
        }
        if (auto it = s.find("mistakes"); it != s.end()) {
            r.array(*it, p + ".mistakes");
            for (std::size_t k = 0; k < it->size(); ++k) {
                const std::string mp = p + ".mistakes[" + std::to_string(k) + "]";
                auto found = mistake_index.find(r.string((*it)[k], mp));
                if (found == mistake_index.end())
                    r.fail(mp, "no mistake \"" + (*it)[k].get<std::string>() + "\" in \"mistakes\"");
                step.mistakes.push_back(found->second);
            }
        }
        ex.steps.push_back(std::move(step));
    }
    return ex;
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
