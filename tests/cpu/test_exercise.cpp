// The exercise checker's pure parts: the exercise file (exercises/lights.json
// and its errors), the student's files as text, the compile log, image
// comparison, mistake matching on CPU-made images, the report's JSON, and
// the CPU reference's exercise pitfalls.
#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "exercise/student_files.hpp"
#include "lighting/lighting.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace lightlab;

namespace {

std::string lights_json() { return std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/lights.json"; }

std::string error_of(const std::string& text) {
    try {
        parse_exercise(text, "x.json", "");
    } catch (const ExerciseError& e) {
        return e.what();
    }
    return "(no error)";
}

// A small valid exercise around one scene; `scene` replaces the scene's JSON.
std::string small_exercise(const std::string& scene = R"({"camera": {"eye": [0, 0, 4]},
    "lights": [{"type": "point", "position": [0, 0, 4]}],
    "objects": [{"shape": "sphere", "slices": 24, "stacks": 12,
                 "material": {"diffuse": [0.3, 0.3, 0.3], "specular": [1, 1, 1], "shininess": 8}}]})",
                           const std::string& extra_mistake = "") {
    return R"({"exercise": "small", "title": {"en": "Small", "hu": "Kicsi"}, "image_size": [48, 48],
      "scenes": {"ball": {"scene": )" + scene + R"(}},
      "steps": [{"id": "specular", "title": {"en": "S", "hu": "S"}, "hint": {"en": "h", "hu": "h"},
                 "scenes": ["ball"], "mistakes": ["reflect_sign", "eye_reversed", "no_texture"]}],
      "mistakes": [
        {"id": "reflect_sign", "pitfalls": ["reflect_sign"], "explain": {"en": "r", "hu": "r"}},
        {"id": "eye_reversed", "pitfalls": ["eye_reversed"], "explain": {"en": "e", "hu": "e"}},
        {"id": "no_texture", "pitfalls": ["no_texture"], "explain": {"en": "t", "hu": "t"}})" +
           extra_mistake + "]}";
}

Light point_at(glm::vec3 p) {
    Light l;
    l.position = p;
    return l;
}

}  // namespace

// --- The exercise file ---

TEST(ExerciseFile, LightsHasTheSheetsStepsAndMistakes) {
    const Exercise ex = load_exercise_file(lights_json());
    std::vector<std::string> steps;
    for (const ExerciseStep& s : ex.steps) steps.push_back(s.id);
    EXPECT_EQ(steps, (std::vector<std::string>{"world_position", "world_normal", "ambient", "diffuse", "specular",
                                                "specular_gate", "texture", "point_light", "directional_light",
                                                "together"}));
    // Each stage judged alone: the two vertex steps on the vertex shader's
    // outputs, the light steps on the fragment shader, then both together.
    EXPECT_EQ(ex.steps[0].stage, StepStage::Vertex);
    EXPECT_EQ(ex.steps[0].output, StageOutput::Position);
    EXPECT_EQ(ex.steps[1].output, StageOutput::Normal);
    for (std::size_t i = 2; i + 1 < ex.steps.size(); ++i) EXPECT_EQ(ex.steps[i].stage, StepStage::Fragment) << ex.steps[i].id;
    EXPECT_EQ(ex.steps.back().stage, StepStage::Together);
    // A step waits for the steps whose part it needs.
    auto needs = [&](const std::string& id) {
        std::vector<std::string> out;
        for (const ExerciseStep& s : ex.steps)
            if (s.id == id)
                for (std::size_t n : s.needs) out.push_back(ex.steps[n].id);
        return out;
    };
    EXPECT_EQ(needs("specular_gate"), std::vector<std::string>{"specular"});
    EXPECT_EQ(needs("texture"), (std::vector<std::string>{"ambient", "diffuse", "specular"}));
    EXPECT_EQ(needs("point_light"), std::vector<std::string>{"texture"});
    EXPECT_EQ(needs("directional_light"), std::vector<std::string>{"texture"});
    EXPECT_TRUE(needs("ambient").empty());
    std::vector<std::string> mistakes;
    for (const ExerciseMistake& m : ex.mistakes) mistakes.push_back(m.id);
    EXPECT_EQ(mistakes, (std::vector<std::string>{"normal_with_world", "normal_w1", "no_renormalize",
                                                   "specular_without_gate", "reflect_sign", "to_light_reversed",
                                                   "eye_reversed", "diffuse_without_clamp", "no_texture",
                                                   "texture_added", "no_ambient", "no_diffuse", "no_specular",
                                                   "position_w0", "normal_in_model_space", "light_w_ignored",
                                                   "light_always_directional", "blinn_half_vector",
                                                   "lit_per_vertex", "specular_without_clamp"}));
    for (const ExerciseMistake& m : ex.mistakes) {
        EXPECT_FALSE(m.explanation.en.empty());
        EXPECT_FALSE(m.explanation.hu.empty());
    }
    for (const ExerciseStep& s : ex.steps) {
        EXPECT_FALSE(s.scenes.empty()) << s.id;
        EXPECT_FALSE(s.title.hu.empty()) << s.id;
    }
    EXPECT_EQ(ex.tolerance.mean, 0.5);
    EXPECT_EQ(ex.tolerance.max, 2);
    // normal_w1 is only visible through a worldIT whose fourth column is not (0, 0, 0, 1).
    const ExerciseStep& normal = ex.steps[1];
    EXPECT_NE(ex.scenes[normal.scenes[0]].normal_matrix_column3, glm::vec3(0.0f));
}

TEST(ExerciseFile, ErrorsNameTheFileAndThePath) {
    EXPECT_EQ(error_of("{").rfind("x.json: not valid JSON", 0), 0u) << error_of("{");
    EXPECT_EQ(error_of("[]"), "x.json: expected an object, got []");
    std::string bad_pitfall = small_exercise().replace(small_exercise().find("\"pitfalls\": [\"no_texture\"]"),
                                                        std::string("\"pitfalls\": [\"no_texture\"]").size(),
                                                        "\"pitfalls\": [\"no_textur\"]");
    EXPECT_EQ(error_of(bad_pitfall).rfind("x.json: mistakes[2].pitfalls[0]: unknown pitfall \"no_textur\"", 0), 0u)
        << error_of(bad_pitfall);
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [], "objects": [{"shape": "plane"}]})")),
              "x.json: scenes.ball.scene.lights: expected exactly one light (the student's light_pos)");
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{"type": "spot"}], "objects": [{"shape": "plane"}]})")),
              "x.json: scenes.ball.scene.lights[0].type: expected \"point\" or \"directional\" (light_pos.w 1 or 0)");
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{"attenuation": [1, 0.1, 0]}], "objects": [{"shape": "plane"}]})")),
              "x.json: scenes.ball.scene.lights[0].attenuation: the sheet has no attenuation: [1, 0, 0]");
    // The scene-file reader's own paths, behind ours.
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{}], "objects": [{"shape": "plane", "material": {"shininess": "high"}}]})")),
              "x.json: scenes.ball.scene.objects[0].material.shininess: expected a number >= 0, got \"high\"");
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{}], "objects": [{"shape": "plane", "colour": 1}]})")),
              "x.json: scenes.ball.scene.objects[0].colour: unknown key");
    std::string bad_scene = small_exercise();
    const std::string ball = "\"scenes\": [\"ball\"]";
    bad_scene.replace(bad_scene.find(ball), ball.size(), "\"scenes\": [\"bal\"]");
    EXPECT_EQ(error_of(bad_scene), "x.json: steps[0].scenes[0]: no scene \"bal\" in \"scenes\"");
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{}], "objects": [{"shape": "plane"}]})",
                                      R"(, {"id": "no_texture", "pitfalls": ["no_texture"], "explain": {"en": "t", "hu": "t"}})")),
              "x.json: mistakes[3].id: \"no_texture\" is given twice");
}

TEST(ExerciseFile, StagesAndPrerequisitesAreChecked) {
    const std::string step = "{\"id\": \"specular\", ";
    auto with = [&](const std::string& fields) {
        std::string text = small_exercise();
        text.replace(text.find(step), step.size(), step + fields + ", ");
        return error_of(text);
    };
    EXPECT_EQ(with(R"("stage": "geometry")"),
              "x.json: steps[0].stage: \"geometry\" is not a stage (vertex, fragment, together)");
    EXPECT_EQ(with(R"("stage": "vertex")"), "x.json: steps[0]: a vertex step needs \"output\": \"position\" or \"normal\"");
    EXPECT_EQ(with(R"("stage": "vertex", "output": "colour")"),
              "x.json: steps[0].output: \"colour\" is not a vertex output (position, normal)");
    EXPECT_EQ(with(R"("output": "normal")"), "x.json: steps[0].output: only a vertex step has an output to judge");
    // A step may need only steps before it: no cycle, no forward reference.
    EXPECT_EQ(with(R"("needs": ["specular"])"),
              "x.json: steps[0].needs[0]: \"specular\" is not an earlier step (a step needs only steps before it)");
    EXPECT_EQ(with(R"("needs": "ambient")"), "x.json: steps[0].needs: expected an array, got \"ambient\"");
    EXPECT_EQ(with(R"("stage": "together", "needs": [])"), "(no error)");
}

// Read by the scene's JSON reader: a syntax error has its line and column,
// and a key given twice is an error with its path, in the scenes as elsewhere.
TEST(ExerciseFile, TheScenesJsonReaderReadsIt) {
    EXPECT_EQ(error_of("{\n  \"exercise\": }").rfind("x.json: not valid JSON (line 2, column 15: ", 0), 0u)
        << error_of("{\n  \"exercise\": }");
    std::string twice = small_exercise();
    twice.insert(twice.find("\"image_size\""), "\"image_size\": [8, 8], ");
    EXPECT_EQ(error_of(twice), "x.json: image_size: duplicate key");
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{}], "objects": [{"shape": "plane", "size": 1, "size": 2}]})")),
              "x.json: scenes.ball.scene.objects[0].size: duplicate key");
    EXPECT_EQ(error_of(small_exercise(R"({"lights": [{}], "objects": [{"shape": "plane", "size": -1}]})")),
              "x.json: scenes.ball.scene.objects[0].size: expected a number > 0, got -1");
    EXPECT_NO_THROW(parse_exercise("\xEF\xBB\xBF" + small_exercise(), "x.json", ""));  // a UTF-8 BOM
}

TEST(ExerciseFile, PitfallNamesSetTheirFields) {
    Pitfalls p;
    EXPECT_TRUE(set_pitfall(p, "eye_reversed"));
    EXPECT_TRUE(p.eye_reversed);
    EXPECT_FALSE(p.reflect_sign);
    EXPECT_FALSE(set_pitfall(p, "eye"));
    EXPECT_EQ(pitfall_names().size(), 15u);
}

// --- The student's files as text ---

TEST(StudentFiles, TextProblemsAreNamed) {
    const std::string ok = "#version 330 core\nvoid main() {}\n";
    EXPECT_FALSE(check_shader_text("a.frag", ok));
    EXPECT_EQ(check_shader_text("a.frag", "")->message, "the file is empty");
    EXPECT_EQ(check_shader_text("a.frag", "  \n\t\n")->message, "the file is empty");
    auto nul = check_shader_text("a.frag", std::string("#version 330 core\n\nvoid main() {}\0", 34));
    ASSERT_TRUE(nul);
    EXPECT_EQ(nul->message, "not a text file (a control byte 0 at offset 33)");
    EXPECT_EQ(nul->line, 3);
    EXPECT_EQ(check_shader_text("a.frag", "void main() {} \xff\xfe")->message, "not a text file (not UTF-8 at offset 15)");
    EXPECT_FALSE(check_shader_text("a.frag", "// f\xc3\xa9ny\nvoid main() {}"));  // UTF-8 comments are fine
    EXPECT_EQ(check_shader_text("a.frag", "void shade() {}")->message, "no main function (void main() { ... })");
    EXPECT_EQ(check_shader_text("a.frag", "// void main() {}\n/* void main() */")->message,
              "no main function (void main() { ... })");
    std::string huge = ok + std::string(kMaxShaderBytes, ' ');
    EXPECT_EQ(check_shader_text("a.frag", huge)->message,
              std::to_string(huge.size()) + " bytes: longer than a shader may be here (256 KiB)");
}

TEST(StudentFiles, CompileLogBecomesFileLineMessages) {
    auto log = parse_shader_log("shaders/lights.frag:24: error: syntax error, unexpected VEC3_TOK\n"
                                "shaders/lights.frag:30: error: `x' undeclared",
                                "lights.vert", "lights.frag");
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].file, "lights.frag");
    EXPECT_EQ(log[0].line, 24);
    EXPECT_EQ(log[0].message, "error: syntax error, unexpected VEC3_TOK");
    EXPECT_EQ(log[1].line, 30);
    auto link = parse_shader_log("shaders/lights.vert + shaders/lights.frag: link error: error: vertex shader lacks `main'\n",
                                 "lights.vert", "lights.frag");
    ASSERT_EQ(link.size(), 1u);
    EXPECT_EQ(link[0].file, "lights.vert");
    EXPECT_EQ(link[0].line, 0);
    EXPECT_EQ(link[0].message, "error: vertex shader lacks `main'");
    auto both = parse_shader_log("a + b: link error: error: fragment shader input `vs_out_norm' has no matching output",
                                 "lights.vert", "lights.frag");
    EXPECT_EQ(both[0].file, "lights.frag");
}

TEST(StudentFiles, NameLineSkipsComments) {
    const std::string text = "// light_pos here is a comment\n/* light_pos\n */\nuniform vec3 light_pos;\nvec3 light_position;";
    EXPECT_EQ(find_name_line(text, "light_pos"), 4);
    EXPECT_EQ(find_name_line(text, "eye_pos"), 0);
}

TEST(StudentFiles, SkeletonDeclaresTheInterfaceAndOnlyTheStart) {
    const std::string vs = skeleton_vertex_shader(), fs = skeleton_fragment_shader();
    EXPECT_FALSE(check_shader_text("lights.vert", vs));
    EXPECT_FALSE(check_shader_text("lights.frag", fs));
    // The interface's names as the sheet writes them (the first of each);
    // light_dir is the course's other way to a directional light, not the sheet's.
    const ExerciseInterface interface = load_exercise_file(lights_json()).interface;
    for (const InterfaceVariable& u : interface.uniforms) {
        if (u.names[0] == "light_dir") continue;
        const std::string decl = "uniform " + u.types[0] + " " + u.names[0] + ";";
        EXPECT_TRUE(vs.find(decl) != std::string::npos || fs.find(decl) != std::string::npos) << decl;
    }
    for (const InterfaceVariable& a : interface.inputs)
        EXPECT_NE(vs.find("layout(location = " + std::to_string(a.location) + ") in " + a.types[0] + " " + a.names[0] + ";"),
                  std::string::npos);
    EXPECT_NE(vs.find("gl_Position = MVP * vec4(vs_in_pos, 1);"), std::string::npos);
    EXPECT_NE(fs.find("fs_out_col = texture(texImage, vs_out_tex);"), std::string::npos);
    // Only the start: no world position or normal assigned, no lighting.
    EXPECT_EQ(vs.find("vs_out_pos ="), std::string::npos);
    EXPECT_EQ(fs.find("ambient ="), fs.find("ambient = La * Ka."));  // only in the comments
    EXPECT_NE(fs.find("ambiens"), std::string::npos);  // the Hungarian comments
}

// --- Image comparison ---

TEST(ExerciseJudge, DiffImagesOverTheMask) {
    Image a(4, 2, 3), b(4, 2, 3);
    b.at(1, 0)[0] = 3;   // inside the mask
    b.at(3, 1)[2] = 90;  // outside
    std::vector<std::uint8_t> mask{1, 1, 1, 1, 1, 1, 1, 0};
    ImageDifference d = compare_images(a, b, mask);
    EXPECT_EQ(d.compared, 7);
    EXPECT_EQ(d.max, 3);
    EXPECT_EQ(d.x, 1);
    EXPECT_EQ(d.y, 0);
    EXPECT_NEAR(d.mean, 3.0 / 7.0, 1e-12);
    EXPECT_FALSE(within(d, {0.5, 2}));
    EXPECT_TRUE(within(d, {0.5, 3}));
    EXPECT_FALSE(within(d, {0.4, 3}));
    EXPECT_EQ(compare_images(a, Image(3, 2, 3), {}).max, 255);  // sizes differ: as different as can be
}

// --- Judging on CPU-made images (the GL tests judge the real shaders) ---

TEST(ExerciseJudge, EqualPicturesPassAMistakesPictureIsNamedAndTwinsTogether) {
    const Exercise ex = parse_exercise(small_exercise(), "small.json", "");
    ReferenceRenders refs(ex);
    // The reference itself passes.
    CheckReport right = judge_exercise(ex, colour_pictures(ex, {refs.correct(0).to_image()}), refs);
    ASSERT_EQ(right.steps.size(), 1u);
    EXPECT_TRUE(right.passed());
    EXPECT_TRUE(right.steps[0].mistakes.empty());
    // reflect(l, n) and a reversed eye negate the same dot product: both named.
    CheckReport wrong = judge_exercise(ex, colour_pictures(ex, {refs.with(0, 0).to_image()}), refs);
    EXPECT_FALSE(wrong.passed());
    EXPECT_EQ(wrong.steps[0].mistakes, (std::vector<std::size_t>{0, 1}));
    const std::string message = step_message(ex, wrong.steps[0], Language::English);
    EXPECT_NE(message.find("it looks like reflect_sign or eye_reversed (these give the same picture here)"),
              std::string::npos)
        << message;
    // A picture no mistake gives: said so; no_texture (white surface) never shows here.
    Image other = refs.correct(0).to_image();
    for (auto& p : other.pixels) p = std::uint8_t(255 - p);
    CheckReport unknown = judge_exercise(ex, colour_pictures(ex, {other}), refs);
    EXPECT_TRUE(unknown.steps[0].mistakes.empty());
    EXPECT_NE(step_message(ex, unknown.steps[0], Language::English).find("no known mistake gives this picture"),
              std::string::npos);
    EXPECT_GE(unknown.steps[0].diff.x, 0);
}

// Another GPU's correct picture, a few levels off the CPU reference (its
// rounding), passes where the exercise's solution drawn by that same GPU
// matches it; without that second reference it fails, and a mistake's
// picture fails whatever the solution looks like.
TEST(ExerciseJudge, TheSolutionOnTheSameGpuIsTheSecondReference) {
    const Exercise ex = parse_exercise(small_exercise(), "small.json", "");
    ReferenceRenders refs(ex);
    Image other_gpu = refs.correct(0).to_image();
    for (auto& p : other_gpu.pixels) p = std::uint8_t(std::min(255, p + 4));  // 4 levels: over the tolerance's max 2
    EXPECT_FALSE(judge_exercise(ex, colour_pictures(ex, {other_gpu}), refs).passed());
    CheckReport both = judge_exercise(ex, colour_pictures(ex, {other_gpu}), refs, colour_pictures(ex, {other_gpu}));
    EXPECT_TRUE(both.passed());
    EXPECT_EQ(both.steps[0].diff.max, 0);  // reported against the reference it matched
    EXPECT_FALSE(judge_exercise(ex, colour_pictures(ex, {other_gpu}), refs, colour_pictures(ex, {refs.correct(0).to_image()})).passed());
    CheckReport mistake = judge_exercise(ex, colour_pictures(ex, {refs.with(0, 0).to_image()}), refs, colour_pictures(ex, {other_gpu}));
    EXPECT_FALSE(mistake.passed());
    EXPECT_EQ(mistake.steps[0].mistakes, (std::vector<std::size_t>{0, 1}));
}

// The exercise file's "solution": a folder beside it with both files.
TEST(ExerciseFile, TheSolutionFolderMustHoldBothFiles) {
    const Exercise ex = load_exercise_file(lights_json());
    EXPECT_TRUE(std::filesystem::is_regular_file(ex.solution_dir + "/lights.frag")) << ex.solution_dir;
    std::string text = small_exercise();
    const std::string key = "\"exercise\":";
    ASSERT_NE(text.find(key), std::string::npos);
    text.insert(text.find(key), "\"solution\": \"no-such-folder\", ");
    EXPECT_EQ(error_of(text), "x.json: solution: the folder no-such-folder has no lights.vert");
    text.replace(text.find("\"no-such-folder\""), std::string("\"no-such-folder\"").size(), "3");
    EXPECT_EQ(error_of(text), "x.json: solution: expected a non-empty string, got 3");
}

TEST(ExerciseJudge, JsonHasTheIssuesFormat) {
    const Exercise ex = parse_exercise(small_exercise(), "small.json", "");
    ReferenceRenders refs(ex);
    auto j = nlohmann::json::parse(report_json(ex, judge_exercise(ex, colour_pictures(ex, {refs.with(0, 1).to_image()}), refs)));
    EXPECT_EQ(j["passed"], false);
    EXPECT_EQ(j["compile"]["ok"], true);
    EXPECT_TRUE(j["compile"]["log"].empty());
    ASSERT_EQ(j["steps"].size(), 1u);
    const auto& s = j["steps"][0];
    EXPECT_EQ(s["id"], "specular");
    EXPECT_EQ(s["passed"], false);
    EXPECT_TRUE(s["mean"].is_number());
    EXPECT_TRUE(s["max"].is_number_integer());
    EXPECT_EQ(s["mistake"], "reflect_sign");  // the first of `mistakes`
    EXPECT_EQ(s["mistakes"], (nlohmann::json{"reflect_sign", "eye_reversed"}));
    EXPECT_TRUE(s["message"].is_string());
    EXPECT_EQ(s["pixel"].size(), 2u);

    auto c = nlohmann::json::parse(report_json(ex, compile_failure_report(ex, {{"lights.frag", 12, "error: x"}})));
    EXPECT_EQ(c["passed"], false);
    EXPECT_EQ(c["compile"]["ok"], false);
    EXPECT_EQ(c["compile"]["log"][0], (nlohmann::json{{"file", "lights.frag"}, {"line", 12}, {"message", "error: x"}}));
    EXPECT_EQ(c["steps"][0]["passed"], false);
    EXPECT_TRUE(c["steps"][0]["mistake"].is_null());
    EXPECT_TRUE(c["steps"][0]["pixel"].is_null());
}

// The window reads its child's check back: the same report, in either
// language, and what changed from the report before.
TEST(ExerciseJudge, ReportJsonReadsBackAsTheSameReport) {
    const Exercise ex = parse_exercise(small_exercise(), "small.json", "");
    ReferenceRenders refs(ex);
    const CheckReport wrong = judge_exercise(ex, colour_pictures(ex, {refs.with(0, 1).to_image()}), refs);
    const CheckReport right = judge_exercise(ex, colour_pictures(ex, {refs.correct(0).to_image()}), refs);
    for (const CheckReport& r : {wrong, right, compile_failure_report(ex, {{"lights.frag", 12, "error: x"}}),
                                 unfinished_report(ex, "the shaders did not finish in 5 s")}) {
        const std::string text = report_json(ex, r);
        const CheckReport back = read_report_json(ex, nlohmann::json::parse(text));
        EXPECT_EQ(report_json(ex, back), text);
        ASSERT_EQ(back.steps.size(), r.steps.size());
        EXPECT_EQ(step_message(ex, back.steps[0], Language::Hungarian), step_message(ex, r.steps[0], Language::Hungarian));
    }
    EXPECT_EQ(report_changes(wrong, right), std::vector<std::string>{"specular now passes"});
    EXPECT_EQ(report_changes(right, wrong), std::vector<std::string>{"specular now fails"});
    EXPECT_TRUE(report_changes(right, right).empty());
}

TEST(ExerciseJudge, AReportThatIsNotTheChecksIsOneLine) {
    const Exercise ex = parse_exercise(small_exercise(), "small.json", "");
    auto error_of_report = [&](const std::string& text) -> std::string {
        try {
            read_report_json(ex, nlohmann::json::parse(text, nullptr, false));
        } catch (const ExerciseError& e) {
            return e.what();
        }
        return "(no error)";
    };
    EXPECT_EQ(error_of_report("garbage"), "the check gave no report");
    EXPECT_EQ(error_of_report("{}"), "the check gave no report");
    EXPECT_NE(error_of_report(R"({"compile": {"ok": "yes"}, "steps": []})").find("could not be read"), std::string::npos);
    EXPECT_EQ(error_of_report(R"({"compile": {"ok": true}, "steps": [{"id": "specular", "passed": false, "mean": 3,
        "max": 9, "scene": "nowhere", "message": "m"}]})"),
              "the check's report names an unknown scene \"nowhere\"");
}

// --- The CPU reference's exercise pitfalls ---

TEST(ExercisePitfalls, ReflectSignAndEyeReversedNegateTheSameDotProduct) {
    Material m;
    m.shininess = 4.0f;
    const Light light = point_at({2, 3, 1});
    const glm::vec3 p{0.1f, 0.0f, 0.2f}, n{0, 1, 0};
    const glm::vec3 e = glm::normalize(glm::vec3(-2.5f, 1.0f, -0.8f) - p);  // near the mirror direction r
    Pitfalls reflect, eye;
    reflect.reflect_sign = true;
    eye.eye_reversed = true;
    LightContribution a = light_contribution(light, m, p, n, -e, TermSet::ADS, SpecularModel::Phong, reflect);
    LightContribution b = light_contribution(light, m, p, n, -e, TermSet::ADS, SpecularModel::Phong, eye);
    LightContribution right = light_contribution(light, m, p, n, e, TermSet::ADS, SpecularModel::Phong);
    EXPECT_GT(right.si, 0.0f);
    EXPECT_EQ(a.si, right.si);  // with the eye turned round, both mistakes see what the right one sees
    EXPECT_EQ(b.si, right.si);
}

TEST(ExercisePitfalls, ToLightReversedAndUnclampedDiffuse) {
    Material m;
    const Light light = point_at({0, 2, 0});
    Pitfalls reversed, unclamped;
    reversed.to_light_reversed = true;
    unclamped.diffuse_without_clamp = true;
    const glm::vec3 up{0, 1, 0}, down{0, -1, 0}, e{0, 1, 0};
    EXPECT_FLOAT_EQ(light_contribution(light, m, {}, up, e, TermSet::AD, SpecularModel::Phong).di, 1.0f);
    EXPECT_FLOAT_EQ(light_contribution(light, m, {}, up, e, TermSet::AD, SpecularModel::Phong, reversed).di, 0.0f);
    EXPECT_FLOAT_EQ(light_contribution(light, m, {}, down, e, TermSet::AD, SpecularModel::Phong, reversed).di, 1.0f);
    EXPECT_FLOAT_EQ(light_contribution(light, m, {}, down, e, TermSet::AD, SpecularModel::Phong, unclamped).di, -1.0f);
    EXPECT_FLOAT_EQ(light_contribution(light, m, {}, down, e, TermSet::ADS, SpecularModel::Phong, unclamped).si, 0.0f);
}

TEST(ExerciseJudge, UnfinishedAndFailedReportsInBothLanguages) {
    const Exercise ex = parse_exercise(small_exercise(), "small.json", "");
    CheckReport late = unfinished_report(ex, "the shaders did not finish within 2 s (an endless loop?)");
    EXPECT_FALSE(late.passed());
    auto j = nlohmann::json::parse(report_json(ex, late));
    EXPECT_EQ(j["finished"], false);
    EXPECT_EQ(j["compile"]["ok"], true);
    EXPECT_EQ(j["steps"][0]["message"], "the shaders did not finish within 2 s (an endless loop?)");
    EXPECT_TRUE(j["steps"][0]["mean"].is_null());
    EXPECT_EQ(step_message(ex, late.steps[0], Language::Hungarian), "a shaderek nem futottak le 2 s alatt (végtelen ciklus?)");
    CheckReport crashed = unfinished_report(ex, "the shader check stopped on signal 11");
    EXPECT_EQ(step_message(ex, crashed.steps[0], Language::Hungarian),
              "a shaderek ellenőrzése leállt (szignál: 11)");
    CheckReport broken = compile_failure_report(ex, {{"lights.frag", 3, "error: x"}});
    const std::string hu = report_text(ex, broken, Language::Hungarian);
    EXPECT_NE(hu.find("lights.frag:3: error: x"), std::string::npos) << hu;
    EXPECT_NE(hu.find("a shaderek nem fordultak le"), std::string::npos) << hu;
    EXPECT_NE(hu.find("0 / 1 lépés kész"), std::string::npos) << hu;
}
