// The checker (see judge.hpp).
#include "exercise/judge.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lightlab {

namespace {

std::string fixed(double v, int digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

bool hungarian(Language l) { return l == Language::Hungarian; }

// Every judged pixel within the tolerance's max of the first one.
bool flat(const Image& image, const std::vector<std::uint8_t>& mask, const ImageTolerance& tolerance) {
    const std::uint8_t* first = nullptr;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        const std::uint8_t* p = &image.pixels[i * std::size_t(image.channels)];
        if (!first) first = p;
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(p[c]) - int(first[c])) > tolerance.max) return false;
    }
    return true;
}

}  // namespace

bool within(const ImageDifference& d, const ImageTolerance& t) { return d.mean < t.mean && d.max <= t.max; }

std::vector<std::uint8_t> judged_pixels(const ReferenceImage& ref) {
    std::vector<std::uint8_t> mask(ref.covered.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = ref.covered[i] && !ref.ambiguous[i];
    return mask;
}

Image difference_heat_map(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    Image out(a.width, a.height, 3);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const std::size_t i = std::size_t(y) * a.width + x;
            std::uint8_t* o = out.at(x, y);
            if ((!mask.empty() && !mask[i]) || b.width != a.width || b.height != a.height) {
                o[0] = 16, o[1] = 16, o[2] = 48;  // not judged
                continue;
            }
            const int worst = pixel_difference(a.at(x, y), b.at(x, y));
            const float t = std::min(1.0f, worst / 64.0f);  // 64 levels and more: white
            o[0] = std::uint8_t(std::lround(255 * std::min(1.0f, t * 3.0f)));
            o[1] = std::uint8_t(std::lround(255 * std::clamp(t * 3.0f - 1.0f, 0.0f, 1.0f)));
            o[2] = std::uint8_t(std::lround(255 * std::clamp(t * 3.0f - 2.0f, 0.0f, 1.0f)));
        }
    return out;
}

// --- References ---

ReferenceRenders::ReferenceRenders(const Exercise& exercise) : exercise_(exercise), geometry_(exercise.scenes.size()) {}

ReferenceImage render_exercise_reference(const ExerciseScene& es, const std::vector<ObjectGeometry>& geometry,
                                         const Pitfalls& pitfalls, int width, int height, TextureCache& textures) {
    ViewSettings view = ViewSettings::from_scene(es.scene);
    view.pitfalls = pitfalls;
    ReferenceOptions options;
    options.width = width;
    options.height = height;
    options.textures = &textures;
    options.normal_matrix_column3 = es.normal_matrix_column3;
    return render_reference(es.scene, geometry, view, options);
}

ReferenceImage ReferenceRenders::render(std::size_t scene, const Pitfalls& pitfalls) {
    const ExerciseScene& es = exercise_.scenes[scene];
    if (geometry_[scene].empty())
        for (const Object& o : es.scene.objects) geometry_[scene].push_back(build_geometry(es.scene, o));
    return render_exercise_reference(es, geometry_[scene], pitfalls, exercise_.width, exercise_.height, textures_);
}

const ReferenceImage& ReferenceRenders::correct(std::size_t scene) {
    auto key = std::make_pair(scene, std::ptrdiff_t(-1));
    auto it = images_.find(key);
    if (it == images_.end()) it = images_.emplace(key, render(scene, {})).first;
    return it->second;
}

const ReferenceImage& ReferenceRenders::with(std::size_t scene, std::size_t mistake) {
    auto key = std::make_pair(scene, std::ptrdiff_t(mistake));
    auto it = images_.find(key);
    if (it == images_.end()) it = images_.emplace(key, render(scene, exercise_.mistakes[mistake].pitfalls)).first;
    return it->second;
}

// --- Judging ---

bool CheckReport::passed() const {
    if (!compiled || !finished) return false;
    return std::all_of(steps.begin(), steps.end(), [](const StepResult& s) { return s.passed; });
}

CheckReport judge_exercise(const Exercise& exercise, const std::vector<Image>& student, ReferenceRenders& refs,
                           const std::vector<Image>& solution) {
    CheckReport report;
    for (const ExerciseStep& step : exercise.steps) {
        StepResult r;
        r.id = step.id;
        r.passed = true;
        bool first = true;
        for (std::size_t s : step.scenes) {
            const ReferenceImage& ref = refs.correct(s);
            const std::vector<std::uint8_t> mask = judged_pixels(ref);
            ImageDifference d = compare_images(student.at(s), ref.to_image(), mask);
            if (!within(d, exercise.tolerance) && s < solution.size()) {
                const ImageDifference same_gpu = compare_images(student.at(s), solution[s], mask);
                if (within(same_gpu, exercise.tolerance)) d = same_gpu;
            }
            r.passed = r.passed && within(d, exercise.tolerance);
            if (first || d.max > r.diff.max || (d.max == r.diff.max && d.mean > r.diff.mean)) {
                r.diff = d;
                r.scene = s;
            }
            first = false;
        }
        if (!r.passed) {
            // A mistake names the picture when its reference matches the
            // student's in every scene of the step, and some scene shows it:
            // differs from the right reference, and is not one flat colour
            // (a flat picture, such as a texture added to a white surface,
            // is what many unfinished shaders give: it tells nothing).
            for (std::size_t m : step.mistakes) {
                bool shown = false, matches = true;
                for (std::size_t s : step.scenes) {
                    const ReferenceImage& ref = refs.correct(s);
                    const std::vector<std::uint8_t> mask = judged_pixels(ref);
                    const Image wrong = refs.with(s, m).to_image();
                    shown = shown || (!within(compare_images(wrong, ref.to_image(), mask), exercise.tolerance) &&
                                      !flat(wrong, mask, exercise.tolerance));
                    matches = matches && within(compare_images(student.at(s), wrong, mask), exercise.tolerance);
                    if (!matches) break;
                }
                if (shown && matches) r.mistakes.push_back(m);
            }
            std::sort(r.mistakes.begin(), r.mistakes.end());  // the file's order, whatever the step's
        }
        report.steps.push_back(std::move(r));
    }
    return report;
}

CheckReport compile_failure_report(const Exercise& exercise, std::vector<ShaderMessage> log) {
    CheckReport report;
    report.compiled = false;
    report.log = std::move(log);
    for (const ExerciseStep& step : exercise.steps) {
        StepResult r;
        r.id = step.id;
        r.failure = "the shaders did not build";
        report.steps.push_back(std::move(r));
    }
    return report;
}

CheckReport unfinished_report(const Exercise& exercise, const std::string& reason) {
    CheckReport report;
    report.finished = false;
    for (const ExerciseStep& step : exercise.steps) {
        StepResult r;
        r.id = step.id;
        r.failure = reason;
        report.steps.push_back(std::move(r));
    }
    return report;
}

// --- Reporting ---

std::string step_message(const Exercise& exercise, const StepResult& step, Language language) {
    const bool hu = hungarian(language);
    if (!step.failure.empty()) {
        if (!hu) return step.failure;
        if (step.failure == "the shaders did not build") return "a shaderek nem fordultak le";
        if (step.failure.rfind("the shaders did not finish", 0) == 0)
            return "a shaderek nem futottak le időben (végtelen ciklus?)";
        return "a shaderek ellenőrzése hibával leállt (" + step.failure + ")";
    }
    const std::string stats = fixed(step.diff.mean, 2) + (hu ? ", legfeljebb " : ", max ") + std::to_string(step.diff.max);
    if (step.passed)
        return hu ? "egyezik a referenciával (átlag " + stats + " szint)"
                  : "matches the reference (mean " + stats + " levels)";
    const std::string& scene = exercise.scenes[step.scene].name;
    std::string where = "(" + std::to_string(step.diff.x) + ", " + std::to_string(step.diff.y) + ")";
    std::string msg = hu ? "eltér a referenciától a(z) \"" + scene + "\" jelenetben (átlag " + stats +
                               " szint, a legnagyobb eltérés a " + where + " pixelen)"
                         : "differs from the reference in scene \"" + scene + "\" (mean " + stats +
                               " levels, most at pixel " + where + ")";
    if (step.mistakes.empty())
        return msg + (hu ? "; egyik ismert hiba sem ad ilyen képet" : "; no known mistake gives this picture");
    std::string names;
    for (std::size_t i = 0; i < step.mistakes.size(); ++i)
        names += (i ? (i + 1 == step.mistakes.size() ? (hu ? " vagy " : " or ") : ", ") : "") +
                 exercise.mistakes[step.mistakes[i]].id;
    msg += hu ? "; olyan, mint a(z) " + names + " hiba" : "; it looks like " + names;
    if (step.mistakes.size() > 1)
        msg += hu ? " (ezek itt ugyanazt a képet adják)" : " (these give the same picture here)";
    msg += ": ";
    for (std::size_t i = 0; i < step.mistakes.size(); ++i)
        msg += (i ? " / " : "") + exercise.mistakes[step.mistakes[i]].explanation.in(language);
    return msg;
}

std::string report_json(const Exercise& exercise, const CheckReport& report) {
    using nlohmann::json;
    json log = json::array();
    for (const ShaderMessage& m : report.log)
        log.push_back({{"file", m.file}, {"line", m.line > 0 ? json(m.line) : json(nullptr)}, {"message", m.message}});
    json steps = json::array();
    for (const StepResult& s : report.steps) {
        const bool judged = s.failure.empty();
        json mistakes = json::array();
        for (std::size_t m : s.mistakes) mistakes.push_back(exercise.mistakes[m].id);
        json step{{"id", s.id},
                  {"passed", s.passed},
                  {"mean", judged ? json(std::round(s.diff.mean * 1000.0) / 1000.0) : json(nullptr)},
                  {"max", judged ? json(s.diff.max) : json(nullptr)},
                  {"mistake", s.mistakes.empty() ? json(nullptr) : json(exercise.mistakes[s.mistakes[0]].id)},
                  {"mistakes", mistakes},
                  {"message", step_message(exercise, s, Language::English)},
                  {"pixel", judged && !s.passed && s.diff.x >= 0 ? json::array({s.diff.x, s.diff.y}) : json(nullptr)},
                  {"scene", judged ? json(exercise.scenes[s.scene].name) : json(nullptr)}};
        steps.push_back(std::move(step));
    }
    json out{{"passed", report.passed()},
             {"compile", {{"ok", report.compiled}, {"log", log}}},
             {"finished", report.finished},
             {"steps", steps}};
    return out.dump(2);
}

CheckReport read_report_json(const Exercise& exercise, const nlohmann::json& r) {
    using nlohmann::json;
    if (!r.is_object() || !r.contains("steps") || !r["steps"].is_array() || !r.contains("compile"))
        throw ExerciseError("the check gave no report");
    try {
        CheckReport out;
        out.compiled = r.at("compile").at("ok").get<bool>();
        for (const json& m : r.at("compile").value("log", json::array()))
            out.log.push_back({m.at("file").get<std::string>(), m.contains("line") && m["line"].is_number() ? m["line"].get<int>() : 0,
                               m.at("message").get<std::string>()});
        out.finished = r.value("finished", true);
        for (const json& s : r.at("steps")) {
            StepResult step;
            step.id = s.at("id").get<std::string>();
            step.passed = s.at("passed").get<bool>();
            if (!out.compiled || !out.finished || s.at("mean").is_null()) {  // not judged: the reason is the message
                step.failure = s.at("message").get<std::string>();
                out.steps.push_back(std::move(step));
                continue;
            }
            step.diff.mean = s.at("mean").get<double>();
            step.diff.max = s.at("max").get<int>();
            if (s.contains("pixel") && s["pixel"].is_array() && s["pixel"].size() == 2)
                step.diff.x = s["pixel"][0].get<int>(), step.diff.y = s["pixel"][1].get<int>();
            const std::string scene = s.at("scene").get<std::string>();
            bool found = false;
            for (std::size_t i = 0; i < exercise.scenes.size() && !found; ++i)
                if (exercise.scenes[i].name == scene) step.scene = i, found = true;
            if (!found) throw ExerciseError("the check's report names an unknown scene \"" + scene + "\"");
            for (const json& m : s.value("mistakes", json::array())) {
                const std::string id = m.get<std::string>();
                std::size_t k = 0;
                while (k < exercise.mistakes.size() && exercise.mistakes[k].id != id) ++k;
                if (k == exercise.mistakes.size()) throw ExerciseError("the check's report names an unknown mistake \"" + id + "\"");
                step.mistakes.push_back(k);
            }
            out.steps.push_back(std::move(step));
        }
        return out;
    } catch (const json::exception& e) {
        throw ExerciseError(std::string("the check's report could not be read (") + e.what() + ")");
    }
}

std::vector<std::string> report_changes(const CheckReport& before, const CheckReport& after) {
    std::vector<std::string> lines;
    for (const StepResult& now : after.steps)
        for (const StepResult& was : before.steps)
            if (was.id == now.id && was.passed != now.passed)
                lines.push_back(now.id + (now.passed ? " now passes" : " now fails"));
    return lines;
}

std::string report_text(const Exercise& exercise, const CheckReport& report, Language language) {
    const bool hu = hungarian(language);
    std::string out = exercise.title.in(language) + "\n";
    for (const ShaderMessage& m : report.log)
        out += "  " + m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + ": " + m.message + "\n";
    int passed = 0;
    for (std::size_t i = 0; i < report.steps.size(); ++i) {
        const StepResult& s = report.steps[i];
        const ExerciseStep& step = exercise.steps[i];
        passed += s.passed;
        char line[256];
        std::snprintf(line, sizeof line, "  [%s] %-18s %s\n", s.passed ? "ok" : "XX", s.id.c_str(),
                      step.title.in(language).c_str());
        out += line;
        if (!s.passed) out += "         " + step_message(exercise, s, language) + "\n";
    }
    out += hu ? std::to_string(passed) + " / " + std::to_string(report.steps.size()) + " lépés kész\n"
              : std::to_string(passed) + " of " + std::to_string(report.steps.size()) + " steps pass\n";
    return out;
}

}  // namespace lightlab
