// The checklist as text and as JSON, and the JSON read back (see report.hpp).
#include "exercise/report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace lightlab {

namespace {

// Numbers as each language writes them: 3.25 / 3,25.
std::string fixed(double v, int digits, Language language) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    std::string out = buf;
    if (language == Language::Hungarian) std::replace(out.begin(), out.end(), '.', ',');
    return out;
}

bool hungarian(Language l) { return l == Language::Hungarian; }

// The Hungarian article before a word: "az" before a vowel, else "a".
// Quotes and brackets in front are skipped; a number is read aloud: "az
// 5", "az 1", "az 1000" (egy, öt, ezer) but "a 10", "a 100" (tíz, száz).
std::string hu_article(const std::string& word) {
    std::size_t at = 0;
    for (;;) {
        if (word.compare(at, 3, "„") == 0) at += 3;
        else if (at < word.size() && (word[at] == '"' || word[at] == '(' || word[at] == ' ')) ++at;
        else break;
    }
    static const char* const vowels[] = {"a", "e", "i", "o", "u", "A", "E", "I", "O", "U", "á", "é", "í", "ó", "ö",
                                         "ő", "ú", "ü", "ű", "Á", "É", "Í", "Ó", "Ö", "Ő", "Ú", "Ü", "Ű", "5"};
    for (const char* v : vowels)
        if (word.compare(at, std::strlen(v), v) == 0) return "az";
    if (word.compare(at, 1, "1") == 0) {
        const std::size_t end = std::min(word.size(), word.find_first_not_of("0123456789", at));
        return (end - at) % 3 == 1 ? "az" : "a";
    }
    return "a";
}

// A quoted name as each language quotes: "name" / „név”.
std::string quoted(const std::string& text, Language language) {
    return hungarian(language) ? "„" + text + "”" : "\"" + text + "\"";
}

// A step's title by its id, quoted as each language quotes: "Title" /
// „Cím”; the id alone when the exercise has no such step.
std::string quoted_title(const Exercise& exercise, const std::string& id, Language language) {
    for (const ExerciseStep& s : exercise.steps)
        if (s.id == id)
            return quoted(s.title.in(language), language) + " (" + id + ")";
    return id;
}

// The checker's reasons for not judging a step (exercise/judge.cpp,
// app/exercise_command.cpp write them in English, which the JSON keeps
// in "failure"), said in `language`. Another reason (a missing file)
// stays as it is, in brackets.
std::string failure_text(const std::string& failure, Language language) {
    if (!hungarian(language)) return failure;
    if (failure == "the shaders did not build") return "a shaderek nem fordultak le";
    const std::string within = "the shaders did not finish within ";
    if (failure.rfind(within, 0) == 0) {
        const std::size_t s = failure.find(" s", within.size());
        std::string seconds = s == std::string::npos ? "" : failure.substr(within.size(), s - within.size());
        std::replace(seconds.begin(), seconds.end(), '.', ',');  // 2,5 s
        return seconds.empty() ? "a shaderek nem futottak le időben (végtelen ciklus?)"
                               : "a shaderek nem futottak le " + seconds + " s alatt (végtelen ciklus?)";
    }
    const std::string looped = "the shaders did not finish: a loop ran over ";  // the page's loop guard
    if (failure.rfind(looped, 0) == 0) {
        const std::size_t n = failure.find(' ', looped.size());
        return "a shaderek nem futottak le: egy pixelnél egy ciklust " + failure.substr(looped.size(), n - looped.size()) +
               " ismétlés után leállítottunk (végtelen ciklus?)";
    }
    // A vertex step's output the checker could not read (gpu/student_program.cpp).
    const std::string no_output = "the vertex shader gives no output the checker can read: ";
    if (failure.rfind(no_output, 0) == 0)
        return "a vertex shadernek nincs olyan kimenete, amelyet az ellenőrző olvasni tud: " + failure.substr(no_output.size());
    const std::string no_pair = "the vertex shader does not build with the checker's output shader (";
    if (failure.rfind(no_pair, 0) == 0)
        return "a vertex shader nem fordul le az ellenőrző kimeneti shaderével (" + failure.substr(no_pair.size());
    const std::string signal = "the shader check stopped on signal ", exited = "the shader check failed (exit ";
    if (failure.rfind(signal, 0) == 0) return "a shaderek ellenőrzése leállt (szignál: " + failure.substr(signal.size()) + ")";
    if (failure.rfind(exited, 0) == 0 && failure.back() == ')')
        return "a shaderek ellenőrzése hibával leállt (kilépési kód: " +
               failure.substr(exited.size(), failure.size() - exited.size() - 1) + ")";
    return "a shaderek ellenőrzése hibával leállt (" + failure + ")";
}

const char* language_code(Language l) { return hungarian(l) ? "hu" : "en"; }

}  // namespace

double report_score(const Exercise& exercise, const CheckReport& report) {
    double score = 0.0;
    for (std::size_t i = 0; i < report.steps.size() && i < exercise.steps.size(); ++i)
        if (const StepResult::State state = report.steps[i].state();
            state == StepResult::State::Passed || state == StepResult::State::NotApplicable)
            score += exercise.steps[i].points;
    return score;
}

std::string log_message_text(const std::string& message, Language language) {
    if (!hungarian(language)) return message;
    // The English parts of the checker's messages (exercise/student_files.cpp,
    // gpu/student_program.cpp), longest first where one holds another.
    static const std::pair<const char*, const char*> parts[] = {
        {" bytes: longer than a shader may be here (", " bájt: hosszabb, mint amekkora egy shader itt lehet ("},
        {"the file is empty", "a fájl üres"},
        {"not a text file (a control byte ", "nem szövegfájl (vezérlőbájt: "},
        {"not a text file (not UTF-8 at offset ", "nem szövegfájl (nem UTF-8, eltolás: "},
        {" at offset ", ", eltolás: "},
        {"no main function", "nincs main függvény"},
        {"not a regular file", "nem közönséges fájl"},
        {"no such file", "nincs ilyen fájl"},
        {"cannot be read", "nem olvasható"},
        {"#include is not allowed: each of the exercise's shaders is one file, compiled from its own text (write the code here)",
         "az #include nem megengedett: a feladat minden shadere egyetlen fájl, a saját szövegéből fordítjuk (ide írd a kódot)"},
        {" is not allowed: the exercise's shaders may not include other files",
         " nem megengedett: a feladat shaderei nem hívhatnak be más fájlt"},
        {"#line is not allowed: it would name another file or other lines than this file's own",
         "a #line nem megengedett: más fájlt vagy más sorokat nevezne meg, mint ennek a fájlnak a sajátjait"},
        {"no #version line: compiled as #version 330 core", "nincs #version sor: #version 330 core-ként fordítjuk"},
        {" is compiled as #version 330 core, the exercise's version",
         " helyett #version 330 core-ként fordítjuk, a feladat verziójaként"},
        {"; the exercise's interface has ", "; a feladat interfészében: "},
        {" is declared ", " típusa itt "},
        {" must be at layout(location = ", " helye layout(location = "},
        {"), where the mesh's data is", ") kell legyen, ott van a mesh adata"},
        {"no output ", "nincs kimenet: "},
        {" cannot be drawn with the exercise's own vertex shader (", " nem rajzolható a feladat saját vertex shaderével ("},
        {"): its steps are judged with your ", "): a lépéseit a te fájloddal értékeljük: "},
    };
    std::string out = message;
    for (const auto& [en, hu] : parts)
        for (std::size_t at = out.find(en); at != std::string::npos; at = out.find(en, at + std::strlen(hu)))
            out.replace(at, std::strlen(en), hu);
    return out;
}

namespace {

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

bool has_pictures(const StepResult& step) { return step.judged() && !step.passed; }

std::string step_message(const Exercise& exercise, const StepResult& step, Language language) {
    const bool hu = hungarian(language);
    if (!step.failure.empty()) return failure_text(step.failure, language);
    if (!step.waiting_for.empty()) {
        const std::string title = quoted_title(exercise, step.waiting_for, language);
        return hu ? "még nincs értékelve: előbb " + hu_article(title) + " " + title + " lépésnek kell teljesülnie"
                  : "not judged yet: step " + title + " must pass first";
    }
    if (!step.not_applicable.empty()) {
        const std::string scene = step.scene < exercise.scenes.size() ? exercise.scenes[step.scene].name : "";
        std::string why = step.not_applicable;
        if (why == kOnlyPointLight)
            why = hu ? "a(z) \"" + scene + "\" jelenetben irány fényforrás van, ezeknek a shadereknek csak pont fényforrásuk: uniform vec3 light_pos"
                     : "scene \"" + scene + "\" has a directional light, and these shaders only a point light: uniform vec3 light_pos";
        else if (why == kOnlyDirectionalLight)
            why = hu ? "a(z) \"" + scene + "\" jelenetben pont fényforrás van, ezeknek a shadereknek csak irány fényforrásuk: uniform vec3 light_dir"
                     : "scene \"" + scene + "\" has a point light, and these shaders only a directional light: uniform vec3 light_dir";
        return hu ? "nem értékelhető, ezekre a shaderekre nem vonatkozik (" + why + ")"
                  : "not judged: it does not apply to these shaders (" + why + ")";
    }
    const std::string mean = fixed(step.diff.mean, 2, language), max = std::to_string(step.diff.max);
    if (step.passed)
        return hu ? "egyezik a referenciával (átlagosan " + mean + ", legfeljebb " + max + " szint eltérés)"
                  : "matches the reference (" + mean + " levels off on average, " + max + " at most)";
    // Where: the pixel the window marks, counted as the pictures of --out are.
    const std::string& scene = exercise.scenes[step.scene].name;
    const std::string size = std::to_string(exercise.width) + "x" + std::to_string(exercise.height);
    const std::string where = "(" + std::to_string(step.diff.x) + ", " + std::to_string(step.diff.y) + ")";
    std::string msg = hu ? "eltér a referenciától " + hu_article(scene) + " " + quoted(scene, language) +
                               " jelenetben: átlagosan " + mean + ", legfeljebb " + max +
                               " szinttel (a 255-ből); a legnagyobb eltérés a " + size + "-as kép " + where +
                               " pixelén van (x balról, y felülről)"
                         : "differs from the reference in scene " + quoted(scene, language) + ": by " + mean +
                               " levels (of 255) on average, " + max + " at most; the largest difference is at pixel " +
                               where + " of the " + size + " picture (x from the left, y from the top)";
    if (step.mistakes.empty())
        return msg + (hu ? "; egyik ismert hiba sem ad ilyen képet" : "; no known mistake gives this picture");
    std::string names;
    for (std::size_t i = 0; i < step.mistakes.size(); ++i) {
        const std::string& id = exercise.mistakes[step.mistakes[i]].id;
        names += (i ? (i + 1 == step.mistakes.size() ? (hu ? " vagy " : " or ") : ", ") : "") +
                 (hu ? hu_article(id) + " " : std::string()) + id;
    }
    msg += hu ? "; olyan, mint " + names + " hiba" : "; it looks like " + names;
    if (step.mistakes.size() > 1)
        msg += hu ? " (ezek itt ugyanazt a képet adják)" : " (these give the same picture here)";
    msg += ": ";
    for (std::size_t i = 0; i < step.mistakes.size(); ++i)
        msg += (i ? " / " : "") + exercise.mistakes[step.mistakes[i]].explanation.in(language);
    return msg;
}

std::string report_json(const Exercise& exercise, const CheckReport& report) {
    using nlohmann::json;
    const Language language = report.language;
    auto messages = [language](const std::vector<ShaderMessage>& list) {
        json out = json::array();
        for (const ShaderMessage& m : list)  // the checker's own in the language, the driver's as written
            out.push_back({{"file", m.file},
                           {"line", m.line > 0 ? json(m.line) : json(nullptr)},
                           {"message", log_message_text(m.message, language)}});
        return out;
    };
    json steps = json::array();
    for (std::size_t i = 0; i < report.steps.size(); ++i) {
        const StepResult& s = report.steps[i];
        const ExerciseStep* step = i < exercise.steps.size() ? &exercise.steps[i] : nullptr;
        const bool judged = s.judged();
        json mistakes = json::array();
        for (std::size_t m : s.mistakes) mistakes.push_back(exercise.mistakes[m].id);
        auto text_or_null = [](const std::string& t) { return t.empty() ? json(nullptr) : json(t); };
        json entry{{"id", s.id},
                   {"title", step ? json(step->title.in(language)) : json(nullptr)},
                   {"hint", step ? json(step->hint.in(language)) : json(nullptr)},
                   {"passed", s.passed},
                   {"state", state_name(s.state())},
                   {"failure", text_or_null(s.failure)},
                   {"waiting_for", text_or_null(s.waiting_for)},
                   {"not_applicable", text_or_null(s.not_applicable)},
                   {"mean", judged ? json(std::round(s.diff.mean * 1000.0) / 1000.0) : json(nullptr)},
                   {"max", judged ? json(s.diff.max) : json(nullptr)},
                   {"mistake", s.mistakes.empty() ? json(nullptr) : json(exercise.mistakes[s.mistakes[0]].id)},
                   {"mistakes", mistakes},
                   {"message", step_message(exercise, s, language)},
                   {"pixel", judged && !s.passed && s.diff.x >= 0 ? json::array({s.diff.x, s.diff.y}) : json(nullptr)},
                   {"scene", judged || !s.not_applicable.empty() ? json(exercise.scenes[s.scene].name) : json(nullptr)}};
        steps.push_back(std::move(entry));
    }
    json out{{"passed", report.passed()},
             {"language", language_code(language)},
             {"compile", {{"ok", report.compiled}, {"log", messages(report.log)}}},
             {"finished", report.finished},
             {"warnings", messages(report.warnings)},
             {"steps", steps}};
    return out.dump(2);
}

CheckReport read_report_json(const Exercise& exercise, const nlohmann::json& r) {
    using nlohmann::json;
    if (!r.is_object() || !r.contains("steps") || !r["steps"].is_array() || !r.contains("compile"))
        throw ExerciseError("the check gave no report");
    auto messages = [](const json& list) {
        std::vector<ShaderMessage> out;
        for (const json& m : list)
            out.push_back({m.at("file").get<std::string>(), m.contains("line") && m["line"].is_number() ? m["line"].get<int>() : 0,
                           m.at("message").get<std::string>()});
        return out;
    };
    auto text = [](const json& s, const char* key) {  // "" for null or absent
        return s.contains(key) && !s[key].is_null() ? s[key].get<std::string>() : std::string();
    };
    try {
        CheckReport out;
        const std::string language = r.value("language", std::string("en"));
        if (language != "en" && language != "hu")
            throw ExerciseError("the check's report is in an unknown language \"" + language + "\"");
        out.language = language == "hu" ? Language::Hungarian : Language::English;
        out.compiled = r.at("compile").at("ok").get<bool>();
        out.log = messages(r.at("compile").value("log", json::array()));
        out.warnings = messages(r.value("warnings", json::array()));
        out.finished = r.value("finished", true);
        for (const json& s : r.at("steps")) {
            StepResult step;
            step.id = s.at("id").get<std::string>();
            const std::size_t index = out.steps.size();  // the checklist is the exercise's steps, in order
            if (index >= exercise.steps.size() || exercise.steps[index].id != step.id)
                throw ExerciseError("the check's report has step \"" + step.id + "\" where the exercise has " +
                                    (index < exercise.steps.size() ? "\"" + exercise.steps[index].id + "\"" : "none"));
            (void)text(s, "title");  // the exercise's, in `language`: read for their type only
            (void)text(s, "hint");
            step.passed = s.at("passed").get<bool>();
            step.waiting_for = text(s, "waiting_for");
            step.not_applicable = text(s, "not_applicable");
            step.failure = text(s, "failure");
            const bool judged = step.failure.empty() && step.waiting_for.empty() && step.not_applicable.empty();
            if (judged && (!out.compiled || !out.finished || s.at("mean").is_null()))
                step.failure = s.at("message").get<std::string>();  // a report without "failure": its message says why
            if (s.contains("state") && s["state"].get<std::string>() != state_name(step.state()))
                throw ExerciseError("the check's report says step \"" + step.id + "\" is " + s["state"].get<std::string>() +
                                    " but it is " + state_name(step.state()));
            auto read_scene = [&] {
                const std::string scene = s.at("scene").get<std::string>();
                bool found = false;
                for (std::size_t i = 0; i < exercise.scenes.size() && !found; ++i)
                    if (exercise.scenes[i].name == scene) step.scene = i, found = true;
                if (!found) throw ExerciseError("the check's report names an unknown scene \"" + scene + "\"");
            };
            if (!step.judged()) {
                if (!step.not_applicable.empty() && s.contains("scene") && s["scene"].is_string()) read_scene();
                out.steps.push_back(std::move(step));
                continue;
            }
            step.diff.mean = s.at("mean").get<double>();
            step.diff.max = s.at("max").get<int>();
            if (s.contains("pixel") && s["pixel"].is_array() && s["pixel"].size() == 2)
                step.diff.x = s["pixel"][0].get<int>(), step.diff.y = s["pixel"][1].get<int>();
            read_scene();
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
    // The log and warnings after file:line: the driver's as it wrote them,
    // the checker's own in the language.
    for (const ShaderMessage& m : report.log)
        out += "  " + m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + ": " + log_message_text(m.message, language) +
               "\n";
    for (const ShaderMessage& m : report.warnings)
        out += "  " + m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + (hu ? ": figyelmeztetés: " : ": warning: ") +
               log_message_text(m.message, language) + "\n";
    const std::string indent(9, ' ');  // under the title, past "  [XX] "
    int passed = 0, failed = 0, waiting = 0, not_applicable = 0;
    for (std::size_t i = 0; i < report.steps.size() && i < exercise.steps.size(); ++i) {
        const StepResult& s = report.steps[i];
        const ExerciseStep& step = exercise.steps[i];
        const StepResult::State state = s.state();
        passed += state == StepResult::State::Passed;
        failed += state == StepResult::State::Failed;
        waiting += state == StepResult::State::Waiting;
        not_applicable += state == StepResult::State::NotApplicable;
        const char* mark = state == StepResult::State::Passed ? "ok" : state == StepResult::State::Failed ? "XX" : "--";
        char line[512];
        std::snprintf(line, sizeof line, "  [%s] %-18s %s\n", mark, s.id.c_str(), step.title.in(language).c_str());
        out += line;
        if (state == StepResult::State::Passed) continue;
        out += indent + step_message(exercise, s, language) + "\n";
        if (state == StepResult::State::Failed && !step.hint.in(language).empty())
            out += indent + (hu ? "Tipp: " : "Hint: ") + step.hint.in(language) + "\n";
    }
    // "5 of 9 steps pass, 2 fail, 2 wait for an earlier step": the parts that are not 0.
    const std::string total = std::to_string(report.steps.size());
    out += hu ? std::to_string(passed) + " / " + total + " lépés kész" : std::to_string(passed) + " of " + total + " steps pass";
    if (failed > 0) out += ", " + std::to_string(failed) + (hu ? " hibás" : failed == 1 ? " fails" : " fail");
    if (waiting > 0)
        out += ", " + std::to_string(waiting) +
               (hu ? " egy korábbi lépésre vár" : waiting == 1 ? " waits for an earlier step" : " wait for an earlier step");
    if (not_applicable > 0)
        out += ", " + std::to_string(not_applicable) +
               (hu ? " nem vonatkozik ezekre a shaderekre"
                   : not_applicable == 1 ? " does not apply to these shaders" : " do not apply to these shaders");
    return out + "\n";
}

std::string report_pictures_line(const CheckReport& report, const std::string& out_dir, Language language) {
    if (std::none_of(report.steps.begin(), report.steps.end(), has_pictures)) return "";
    const bool hu = hungarian(language);
    // The names and colours as app/exercise_command.cpp writes them (write_step_images,
    // difference_heat_map in exercise/judge.hpp).
    const std::string what =
        hu ? "LÉPÉS-JELENET-student.png: amit a shaderjeid rajzoltak; -reference.png: amit rajzolniuk kellene; -difference.png: "
             "hol térnek el (fekete: egyezik, piros, sárga, fehér: egyre jobban eltér, sötétkék: nem értékeljük)"
           : "STEP-SCENE-student.png: what your shaders drew; -reference.png: what they should draw; -difference.png: "
             "where they differ (black: equal; red, yellow, white: more and more different; dark blue: not judged)";
    if (!out_dir.empty())
        return (hu ? "A hibás lépések képei itt vannak: " + out_dir + " (" : "The failed steps' pictures are in " + out_dir + " (") +
               what + ")\n";
    return (hu ? "A hibás lépések képeihez add a parancshoz: --out MAPPA (" : "To see the failed steps as pictures, add --out FOLDER (") +
           what + ")\n";
}

}  // namespace lightlab
