// The checklist's texts (exercise/report.hpp) on reports built by hand: every
// step state (passed, failed, waiting for a step, not applicable) and the
// checker's reasons for not judging, in English and Hungarian; the hint
// under a cross, the summary's counts, the warnings, the line about --out's
// pictures; the JSON in either language and its round trip through
// read_report_json. The judge's own tests are in test_exercise.cpp.
#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "exercise/report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <string>

using namespace lightlab;

namespace {

// Four steps on one scene; "normal"'s Hungarian title starts with a vowel
// ("az" before it), the scene's and the mistakes' ids show both articles.
Exercise four_steps() {
    return parse_exercise(R"({"exercise": "four", "title": {"en": "Four steps", "hu": "Négy lépés"}, "image_size": [48, 48],
      "scenes": {"ball": {"scene": {"camera": {"eye": [0, 0, 4]}, "lights": [{"type": "point", "position": [0, 0, 4]}],
                 "objects": [{"shape": "sphere", "slices": 12, "stacks": 6}]}}},
      "steps": [
        {"id": "position", "title": {"en": "Position", "hu": "Pozíció"},
         "hint": {"en": "hint-position", "hu": "tipp-pozíció"}, "scenes": ["ball"], "mistakes": []},
        {"id": "normal", "title": {"en": "Unit normal", "hu": "Egységnyi normálvektor"},
         "hint": {"en": "Normalize it again.", "hu": "Normalizáld újra."}, "scenes": ["ball"],
         "mistakes": ["reflect_sign", "eye_reversed"]},
        {"id": "specular", "title": {"en": "Specular", "hu": "Spekuláris"},
         "hint": {"en": "hint-specular", "hu": "tipp-spekuláris"}, "scenes": ["ball"], "mistakes": []},
        {"id": "directional", "title": {"en": "Directional light", "hu": "Irány fényforrás"},
         "hint": {"en": "hint-directional", "hu": "tipp-irány"}, "scenes": ["ball"], "mistakes": []}],
      "mistakes": [
        {"id": "reflect_sign", "pitfalls": ["reflect_sign"], "explain": {"en": "r was reflected wrongly", "hu": "rossz r"}},
        {"id": "eye_reversed", "pitfalls": ["eye_reversed"], "explain": {"en": "e points away", "hu": "e fordítva"}}]})",
                          "four.json", "");
}

StepResult result(const std::string& id, bool passed) {
    StepResult s;
    s.id = id;
    s.passed = passed;
    return s;
}

// One step in each state: position passes, normal fails (two mistakes),
// specular waits for normal, directional does not apply.
CheckReport every_state() {
    CheckReport r;
    StepResult pass = result("position", true);
    pass.diff.mean = 0.125;
    pass.diff.max = 1;
    StepResult fail = result("normal", false);
    fail.diff.mean = 3.25;
    fail.diff.max = 88;
    fail.diff.x = 10;
    fail.diff.y = 20;
    fail.mistakes = {0, 1};
    StepResult wait = result("specular", false);
    wait.waiting_for = "normal";
    StepResult na = result("directional", false);
    na.not_applicable = "a vec3 light_pos";
    r.steps = {pass, fail, wait, na};
    r.warnings = {{"lights.frag", 3, "uniform foo is not one LightLab sets"}, {"lights.vert", 0, "no #version line"}};
    return r;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The line of `text` after the one that contains `part` ("" when none).
std::string line_after(const std::string& text, const std::string& part) {
    std::size_t at = text.find(part);
    if (at == std::string::npos || (at = text.find('\n', at)) == std::string::npos) return "";
    return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

}  // namespace

// --- The checklist as text ---

TEST(ReportText, EveryStateInEnglish) {
    const Exercise ex = four_steps();
    const std::string t = report_text(ex, every_state(), Language::English);
    EXPECT_TRUE(contains(t, "  [ok] position           Position\n")) << t;
    EXPECT_TRUE(contains(t, "  [XX] normal             Unit normal\n")) << t;
    // The message under the cross, then the hint.
    EXPECT_EQ(line_after(t, "[XX] normal"),
              "         differs from the reference in scene \"ball\": by 3.25 levels (of 255) on average, 88 at most; "
              "the largest difference is at pixel (10, 20) of the 48x48 picture (x from the left, y from the top); "
              "it looks like reflect_sign or eye_reversed (these give the same picture here): "
              "r was reflected wrongly / e points away")
        << t;
    EXPECT_EQ(line_after(t, "it looks like reflect_sign"), "         Hint: Normalize it again.") << t;
    // Waiting and not applicable: [--], their message, no hint.
    EXPECT_EQ(line_after(t, "  [--] specular"), "         not judged yet: step \"Unit normal\" (normal) must pass first") << t;
    EXPECT_EQ(line_after(t, "  [--] directional"),
              "         not judged: it does not apply to these shaders (a vec3 light_pos)")
        << t;
    EXPECT_FALSE(contains(t, "hint-")) << t;  // no hint but under the cross
    EXPECT_TRUE(contains(t, "\n1 of 4 steps pass, 1 fails, 1 waits for an earlier step, 1 does not apply to these shaders\n"))
        << t;
}

TEST(ReportText, EveryStateInHungarian) {
    const Exercise ex = four_steps();
    const std::string t = report_text(ex, every_state(), Language::Hungarian);
    EXPECT_EQ(t.rfind("Négy lépés\n", 0), 0u) << t;
    EXPECT_TRUE(contains(t, "  [XX] normal             Egységnyi normálvektor\n")) << t;
    EXPECT_EQ(line_after(t, "[XX] normal"),
              "         eltér a referenciától a „ball” jelenetben: átlagosan 3,25, legfeljebb 88 szinttel (a 255-ből); "
              "a legnagyobb eltérés a 48x48-as kép (10, 20) pixelén van (x balról, y felülről); "
              "olyan, mint a reflect_sign vagy az eye_reversed hiba (ezek itt ugyanazt a képet adják): rossz r / e fordítva")
        << t;
    EXPECT_EQ(line_after(t, "e fordítva"), "         Tipp: Normalizáld újra.") << t;
    EXPECT_EQ(line_after(t, "  [--] specular"),
              "         még nincs értékelve: előbb az „Egységnyi normálvektor” (normal) lépésnek kell teljesülnie")
        << t;
    EXPECT_EQ(line_after(t, "  [--] directional"),
              "         nem értékelhető, ezekre a shaderekre nem vonatkozik (a vec3 light_pos)")
        << t;
    EXPECT_FALSE(contains(t, "tipp-")) << t;
    EXPECT_TRUE(contains(t, "\n1 / 4 lépés kész, 1 hibás, 1 egy korábbi lépésre vár, 1 nem vonatkozik ezekre a shaderekre\n"))
        << t;
}

TEST(ReportText, TheSummaryCountsOnlyWhatIsThere) {
    const Exercise ex = four_steps();
    CheckReport r = every_state();
    for (StepResult& s : r.steps) s = result(s.id, true);
    EXPECT_TRUE(contains(report_text(ex, r, Language::English), "\n4 of 4 steps pass\n"));
    EXPECT_TRUE(contains(report_text(ex, r, Language::Hungarian), "\n4 / 4 lépés kész\n"));
    r.steps[0].passed = r.steps[1].passed = false;
    r.steps[2].waiting_for = r.steps[3].waiting_for = "position";
    EXPECT_TRUE(contains(report_text(ex, r, Language::English), "\n0 of 4 steps pass, 2 fail, 2 wait for an earlier step\n"))
        << report_text(ex, r, Language::English);
}

TEST(ReportText, WarningsComeBeforeTheChecklistInBothLanguages) {
    const Exercise ex = four_steps();
    const std::string en = report_text(ex, every_state(), Language::English);
    const std::string hu = report_text(ex, every_state(), Language::Hungarian);
    EXPECT_TRUE(contains(en, "\n  lights.frag:3: warning: uniform foo is not one LightLab sets\n"
                             "  lights.vert: warning: no #version line\n  [ok] position")) << en;
    EXPECT_TRUE(contains(hu, "\n  lights.frag:3: figyelmeztetés: uniform foo is not one LightLab sets\n"
                             "  lights.vert: figyelmeztetés: no #version line\n  [ok] position")) << hu;
}

// The checker's reasons for not judging: its own words in English, said in Hungarian.
TEST(ReportText, TheCheckersReasonsInBothLanguages) {
    const Exercise ex = four_steps();
    auto hu = [&](const std::string& failure) {
        StepResult s = result("position", false);
        s.failure = failure;
        return step_message(ex, s, Language::Hungarian);
    };
    EXPECT_EQ(hu("the shaders did not build"), "a shaderek nem fordultak le");
    EXPECT_EQ(hu("the shaders did not finish within 2.5 s (an endless loop?)"),
              "a shaderek nem futottak le 2,5 s alatt (végtelen ciklus?)");
    EXPECT_EQ(hu("the shader check stopped on signal 9"), "a shaderek ellenőrzése leállt (szignál: 9)");
    EXPECT_EQ(hu("the shader check failed (exit 4)"), "a shaderek ellenőrzése hibával leállt (kilépési kód: 4)");
    EXPECT_EQ(hu("the shaders did not finish: a loop ran over 4096 times for one pixel (an endless loop?), and was stopped"),
              "a shaderek nem futottak le: egy pixelnél egy ciklust 4096 ismétlés után leállítottunk (végtelen ciklus?)");
    EXPECT_EQ(hu("lights.frag: no such file"), "a shaderek ellenőrzése hibával leállt (lights.frag: no such file)");
    const CheckReport broken = compile_failure_report(ex, {{"lights.frag", 7, "error: 'x' undeclared"}});
    const std::string en = report_text(ex, broken, Language::English);
    EXPECT_EQ(line_after(en, "[XX] position"), "         the shaders did not build") << en;
    EXPECT_EQ(line_after(en, "the shaders did not build"), "         Hint: hint-position") << en;
    EXPECT_TRUE(contains(en, "  lights.frag:7: error: 'x' undeclared\n")) << en;
    EXPECT_TRUE(contains(en, "\n0 of 4 steps pass, 4 fail\n")) << en;
}

// --- The pictures of --out ---

TEST(ReportText, ThePicturesLineSaysWhereAndWhatTheyShow) {
    CheckReport r = every_state();
    const std::string ask = report_pictures_line(r, "", Language::English);
    EXPECT_EQ(ask.rfind("To see the failed steps as pictures, add --out FOLDER (STEP-SCENE-student.png: what your shaders drew; "
                        "-reference.png: what they should draw; -difference.png: where they differ",
                        0),
              0u)
        << ask;
    EXPECT_EQ(std::count(ask.begin(), ask.end(), '\n'), 1) << ask;
    EXPECT_TRUE(contains(report_pictures_line(r, "pics/out", Language::English), "The failed steps' pictures are in pics/out ("));
    const std::string hu = report_pictures_line(r, "", Language::Hungarian);
    EXPECT_TRUE(contains(hu, "--out MAPPA") && contains(hu, "amit a shaderjeid rajzoltak")) << hu;
    EXPECT_TRUE(contains(report_pictures_line(r, "kepek", Language::Hungarian), "A hibás lépések képei itt vannak: kepek ("));
    // Only a judged failure has pictures: not a waiting step, nor shaders that did not build.
    EXPECT_FALSE(has_pictures(r.steps[2]));
    EXPECT_FALSE(has_pictures(r.steps[3]));
    r.steps[1].passed = true;
    EXPECT_EQ(report_pictures_line(r, "", Language::English), "");
    EXPECT_EQ(report_pictures_line(compile_failure_report(four_steps(), {}), "out", Language::English), "");
}

// --- The JSON ---

TEST(ReportJson, EveryStateInTheReportsLanguage) {
    const Exercise ex = four_steps();
    CheckReport r = every_state();
    for (Language language : {Language::English, Language::Hungarian}) {
        r.language = language;
        const bool hu = language == Language::Hungarian;
        const nlohmann::json j = nlohmann::json::parse(report_json(ex, r));
        EXPECT_EQ(j["language"], hu ? "hu" : "en");
        EXPECT_EQ(j["passed"], false);
        ASSERT_EQ(j["steps"].size(), 4u);
        const auto& s = j["steps"];
        // Ids stay as they are; titles, hints and messages are in the language.
        EXPECT_EQ(s[1]["id"], "normal");
        EXPECT_EQ(s[1]["title"], hu ? "Egységnyi normálvektor" : "Unit normal");
        EXPECT_EQ(s[1]["hint"], hu ? "Normalizáld újra." : "Normalize it again.");
        EXPECT_EQ(s[1]["scene"], "ball");
        EXPECT_EQ(s[1]["mistakes"], (nlohmann::json{"reflect_sign", "eye_reversed"}));
        EXPECT_EQ(s[1]["message"], step_message(ex, r.steps[1], language));
        EXPECT_TRUE(contains(s[1]["message"].get<std::string>(), hu ? "olyan, mint" : "it looks like"));
        EXPECT_EQ(s[1]["pixel"], (nlohmann::json{10, 20}));
        std::vector<std::string> states;
        for (const auto& step : s) states.push_back(step["state"]);
        EXPECT_EQ(states, (std::vector<std::string>{"passed", "failed", "waiting", "not_applicable"}));
        EXPECT_EQ(s[2]["waiting_for"], "normal");
        EXPECT_TRUE(s[2]["mean"].is_null() && s[2]["scene"].is_null() && s[2]["not_applicable"].is_null());
        EXPECT_EQ(s[2]["message"], hu ? "még nincs értékelve: előbb az „Egységnyi normálvektor” (normal) lépésnek kell teljesülnie"
                                      : "not judged yet: step \"Unit normal\" (normal) must pass first");
        EXPECT_EQ(s[3]["not_applicable"], "a vec3 light_pos");
        EXPECT_TRUE(s[3]["waiting_for"].is_null() && s[3]["failure"].is_null());
        EXPECT_EQ(j["warnings"][0], (nlohmann::json{{"file", "lights.frag"}, {"line", 3},
                                                     {"message", "uniform foo is not one LightLab sets"}}));
        EXPECT_TRUE(j["warnings"][1]["line"].is_null());
    }
}

// The window reads its child's JSON back: the same report, whichever
// language the child wrote, and its messages said again in the other.
TEST(ReportJson, ReadsBackInEitherLanguage) {
    const Exercise ex = four_steps();
    const CheckReport unbuilt = compile_failure_report(ex, {{"lights.frag", 7, "error: x"}});
    const CheckReport late = unfinished_report(ex, "the shaders did not finish within 5 s (an endless loop?)");
    for (CheckReport r : {every_state(), unbuilt, late}) {
        for (Language language : {Language::English, Language::Hungarian}) {
            r.language = language;
            const std::string text = report_json(ex, r);
            const CheckReport back = read_report_json(ex, nlohmann::json::parse(text));
            EXPECT_EQ(back.language, language);
            EXPECT_EQ(report_json(ex, back), text);
            ASSERT_EQ(back.steps.size(), r.steps.size());
            EXPECT_EQ(back.warnings.size(), r.warnings.size());
            for (std::size_t i = 0; i < r.steps.size(); ++i) {
                EXPECT_EQ(back.steps[i].state(), r.steps[i].state()) << i;
                EXPECT_EQ(back.steps[i].failure, r.steps[i].failure) << i;  // the checker's words, not the message
                for (Language other : {Language::English, Language::Hungarian})
                    EXPECT_EQ(step_message(ex, back.steps[i], other), step_message(ex, r.steps[i], other)) << i;
            }
        }
    }
    CheckReport hu = unbuilt;
    hu.language = Language::Hungarian;
    const nlohmann::json j = nlohmann::json::parse(report_json(ex, hu));
    EXPECT_EQ(j["steps"][0]["message"], "a shaderek nem fordultak le");
    EXPECT_EQ(j["steps"][0]["failure"], "the shaders did not build");
    EXPECT_EQ(j["compile"]["log"][0]["message"], "error: x");  // the driver's words stay
}

TEST(ReportJson, AReportThatDoesNotFitIsOneLine) {
    const Exercise ex = four_steps();
    CheckReport r = every_state();
    auto error_of = [&](const std::function<void(nlohmann::json&)>& change) -> std::string {
        nlohmann::json j = nlohmann::json::parse(report_json(ex, r));
        change(j);
        try {
            read_report_json(ex, j);
        } catch (const ExerciseError& e) {
            return e.what();
        }
        return "(no error)";
    };
    EXPECT_EQ(error_of([](nlohmann::json&) {}), "(no error)");
    EXPECT_EQ(error_of([](nlohmann::json& j) { j["language"] = "de"; }), "the check's report is in an unknown language \"de\"");
    EXPECT_EQ(error_of([](nlohmann::json& j) { j["steps"][2]["state"] = "passed"; }),
              "the check's report says step \"specular\" is passed but it is waiting");
    EXPECT_EQ(error_of([](nlohmann::json& j) { std::swap(j["steps"][0], j["steps"][1]); }),
              "the check's report has step \"normal\" where the exercise has \"position\"");
    EXPECT_EQ(error_of([](nlohmann::json& j) { j["steps"].push_back(j["steps"][0]); }),
              "the check's report has step \"position\" where the exercise has none");
    EXPECT_NE(error_of([](nlohmann::json& j) { j["steps"][1]["title"] = 3; }).find("could not be read"), std::string::npos);
}

// The checker's own log and warning messages follow the language; the
// driver's, and every name and number in them, stay as written.
TEST(ReportText, TheCheckersOwnLogMessagesFollowTheLanguage) {
    EXPECT_EQ(log_message_text("the file is empty", Language::Hungarian), "a fájl üres");
    EXPECT_EQ(log_message_text("no #version line: compiled as #version 330 core", Language::Hungarian),
              "nincs #version sor: #version 330 core-ként fordítjuk");
    EXPECT_EQ(log_message_text("uniform Kd is declared vec3; the exercise's interface has uniform vec4 Kd",
                               Language::Hungarian),
              "uniform Kd típusa itt vec3; a feladat interfészében: uniform vec4 Kd");
    EXPECT_EQ(log_message_text("300000 bytes: longer than a shader may be here (256 KiB)", Language::Hungarian),
              "300000 bájt: hosszabb, mint amekkora egy shader itt lehet (256 KiB)");
    const std::string driver = "0:12(5): error: syntax error, unexpected IDENTIFIER";
    EXPECT_EQ(log_message_text(driver, Language::Hungarian), driver);
    EXPECT_EQ(log_message_text("the file is empty", Language::English), "the file is empty");
}
