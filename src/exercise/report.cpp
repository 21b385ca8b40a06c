// The checklist as text and as JSON, and the JSON read back (see report.hpp).
#include "exercise/report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lightlab {

namespace {

std::string fixed(double v, int digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

bool hungarian(Language l) { return l == Language::Hungarian; }

}  // namespace

StepResult::State StepResult::state() const {
    if (!waiting_for.empty()) return State::Waiting;
    if (!not_applicable.empty()) return State::NotApplicable;
    return passed ? State::Passed : State::Failed;
}

const char* state_name(StepResult::State state) {
    switch (state) {
        case StepResult::State::Passed: return "passed";
        case StepResult::State::Failed: return "failed";
        case StepResult::State::Waiting: return "waiting";
        case StepResult::State::NotApplicable: return "not_applicable";
    }
    return "failed";
}

bool CheckReport::passed() const {
    if (!compiled || !finished) return false;
    return std::all_of(steps.begin(), steps.end(), [](const StepResult& s) {
        return s.state() == StepResult::State::Passed || s.state() == StepResult::State::NotApplicable;
    });
}


std::string step_message(const Exercise& exercise, const StepResult& step, Language language) {
    const bool hu = hungarian(language);
    if (!step.failure.empty()) {
        if (!hu) return step.failure;
        if (step.failure == "the shaders did not build") return "a shaderek nem fordultak le";
        if (step.failure.rfind("the shaders did not finish", 0) == 0)
            return "a shaderek nem futottak le időben (végtelen ciklus?)";
        return "a shaderek ellenőrzése hibával leállt (" + step.failure + ")";
    }
    if (!step.waiting_for.empty())
        return hu ? "még nincs értékelve: előbb a(z) " + step.waiting_for + " lépésnek kell teljesülnie"
                  : "not judged yet: it needs step " + step.waiting_for + " first";
    if (!step.not_applicable.empty())
        return hu ? "ezekkel a shaderekkel nem értékelhető (" + step.not_applicable + ")"
                  : "cannot be judged with these shaders (" + step.not_applicable + ")";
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
    json warnings = json::array();
    for (const ShaderMessage& m : report.warnings)
        warnings.push_back({{"file", m.file}, {"line", m.line > 0 ? json(m.line) : json(nullptr)}, {"message", m.message}});
    json steps = json::array();
    for (const StepResult& s : report.steps) {
        const bool judged = s.judged();
        json mistakes = json::array();
        for (std::size_t m : s.mistakes) mistakes.push_back(exercise.mistakes[m].id);
        json step{{"id", s.id},
                  {"passed", s.passed},
                  {"state", state_name(s.state())},
                  {"waiting_for", s.waiting_for.empty() ? json(nullptr) : json(s.waiting_for)},
                  {"not_applicable", s.not_applicable.empty() ? json(nullptr) : json(s.not_applicable)},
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
             {"warnings", warnings},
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
        for (const json& m : r.value("warnings", json::array()))
            out.warnings.push_back({m.at("file").get<std::string>(),
                                    m.contains("line") && m["line"].is_number() ? m["line"].get<int>() : 0,
                                    m.at("message").get<std::string>()});
        out.finished = r.value("finished", true);
        for (const json& s : r.at("steps")) {
            StepResult step;
            step.id = s.at("id").get<std::string>();
            step.passed = s.at("passed").get<bool>();
            if (s.contains("waiting_for") && s["waiting_for"].is_string()) step.waiting_for = s["waiting_for"].get<std::string>();
            if (s.contains("not_applicable") && s["not_applicable"].is_string())
                step.not_applicable = s["not_applicable"].get<std::string>();
            if (!step.waiting_for.empty() || !step.not_applicable.empty()) {
                out.steps.push_back(std::move(step));
                continue;
            }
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
    for (const ShaderMessage& m : report.warnings)
        out += "  " + m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + (hu ? ": figyelmeztetés: " : ": warning: ") +
               m.message + "\n";
    int passed = 0;
    for (std::size_t i = 0; i < report.steps.size(); ++i) {
        const StepResult& s = report.steps[i];
        const ExerciseStep& step = exercise.steps[i];
        passed += s.passed;
        char line[256];
        const StepResult::State state = s.state();
        const char* mark = state == StepResult::State::Passed ? "ok"
                           : state == StepResult::State::Failed ? "XX"
                                                                : "--";
        std::snprintf(line, sizeof line, "  [%s] %-18s %s\n", mark, s.id.c_str(), step.title.in(language).c_str());
        out += line;
        if (!s.passed) out += "         " + step_message(exercise, s, language) + "\n";
    }
    out += hu ? std::to_string(passed) + " / " + std::to_string(report.steps.size()) + " lépés kész\n"
              : std::to_string(passed) + " of " + std::to_string(report.steps.size()) + " steps pass\n";
    return out;
}

}  // namespace lightlab
