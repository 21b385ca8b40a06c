// The exercise checker on the real shaders (tests/data/exercise/): three
// correct solutions written differently pass every step; each known mistake
// fails its step and is named there; the skeleton of `exercise new` fails
// every step; compile errors, wrong types and bad files give a clear log.
// The endless loop needs the child process of `lightlab check`:
// tests/cli/exercise.sh.
#include "gl_test_support.hpp"

#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "exercise/loop_guard.hpp"
#include "gpu/student_program.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <tuple>

using namespace lightlab;
using namespace lightlab::test;

namespace {

std::string folder(const std::string& name) { return std::string(LIGHTLAB_TEST_DATA) + "/exercise/" + name; }
// The exercise's own solution, as the sheet writes it (exercises/lights.json's "solution").
std::string solution_folder() { return std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/solutions/lights"; }

class GlExercise : public GlTest {
protected:
    static const Exercise& exercise() {
        static const Exercise ex = load_exercise_file(std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/lights.json");
        return ex;
    }
    static ReferenceRenders& refs() {
        static ReferenceRenders r(exercise());
        return r;
    }
    // Build and draw every stage's pictures, then judge; the folder must build.
    static CheckReport check(const std::string& dir) {
        StudentProgram program(dir, "lights.vert", "lights.frag");
        EXPECT_TRUE(program.ok()) << dir << ": " << (program.log().empty() ? "" : program.log()[0].message);
        if (!program.ok()) return {};
        static const Pictures solution = render_exercise_solution(exercise());
        EXPECT_EQ(solution.images.size(), pictures_needed(exercise()).size()) << "the exercise's solution did not draw";
        StagePictures pictures = render_exercise_pictures(program, exercise(), dir);
        CheckReport report = judge_exercise(exercise(), pictures.student, refs(), solution);
        report.warnings = pictures.warnings;
        return report;
    }
    static std::vector<std::string> in_state(const CheckReport& r, StepResult::State state) {
        std::vector<std::string> ids;
        for (const StepResult& s : r.steps)
            if (s.state() == state) ids.push_back(s.id);
        return ids;
    }
    static std::vector<std::string> failed(const CheckReport& r) { return in_state(r, StepResult::State::Failed); }
    static std::vector<std::string> ticked(const CheckReport& r) { return in_state(r, StepResult::State::Passed); }
    static std::vector<std::string> waiting(const CheckReport& r) { return in_state(r, StepResult::State::Waiting); }
    static std::vector<std::string> named(const StepResult& s) {
        std::vector<std::string> ids;
        for (std::size_t m : s.mistakes) ids.push_back(exercise().mistakes[m].id);
        return ids;
    }
    static const StepResult& step(const CheckReport& r, const std::string& id) {
        for (const StepResult& s : r.steps)
            if (s.id == id) return s;
        throw std::runtime_error("no step " + id);
    }
};

}  // namespace

TEST_F(GlExercise, ThreeCorrectSolutionsPassEveryStep) {
    for (const std::string& name : {solution_folder(), folder("correct_max"), folder("correct_vec3")}) {
        CheckReport r = check(name);
        ASSERT_EQ(r.steps.size(), 10u);
        EXPECT_TRUE(r.passed()) << name << ":\n" << report_text(exercise(), r, Language::English);
    }
}

// Each mistake fails the step it belongs to, and that step names it (the
// two that negate the same dot product name each other too). Other steps
// may fail as well where their scenes show the mistake: there they name it
// (with another that gives the same picture there: a light used the wrong
// way leaves the lit-from-the-eye ellipsoid in its ambient light alone, as
// no_diffuse does) or nothing, never another mistake alone.
TEST_F(GlExercise, EachMistakeFailsItsStepWithItsId) {
    const std::map<std::string, std::pair<std::string, std::vector<std::string>>> expected{
        {"normal_with_world", {"world_normal", {"normal_with_world"}}},
        {"normal_w1", {"world_normal", {"normal_w1"}}},
        {"no_renormalize", {"specular", {"no_renormalize"}}},
        {"diffuse_without_clamp", {"diffuse", {"diffuse_without_clamp"}}},
        {"to_light_reversed", {"diffuse", {"to_light_reversed"}}},
        {"reflect_sign", {"specular", {"reflect_sign", "eye_reversed"}}},
        {"eye_reversed", {"specular", {"reflect_sign", "eye_reversed"}}},
        {"specular_without_gate", {"specular_gate", {"specular_without_gate"}}},
        {"no_texture", {"texture", {"no_texture"}}},
        // Added to a white surface the texture saturates it: the ambient
        // step fails first, and names what the texture step's pictures show.
        {"texture_added", {"ambient", {"texture_added", "no_ambient"}}},
    };
    for (const auto& [mistake, want] : expected) {
        CheckReport r = check(folder("mistake_" + mistake));
        const std::string report = report_text(exercise(), r, Language::English);
        const StepResult& s = step(r, want.first);
        EXPECT_FALSE(s.passed) << mistake << ":\n" << report;
        EXPECT_EQ(named(s), want.second) << mistake << ":\n" << report;
        for (const StepResult& other : r.steps) {
            if (!other.passed && !other.mistakes.empty()) {
                const std::vector<std::string> names = named(other);
                EXPECT_NE(std::find(names.begin(), names.end(), mistake), names.end())
                    << mistake << ", step " << other.id << ":\n" << report;
            }
        }
    }
}

// Each stage is judged alone: a vertex mistake fails only its vertex step
// (the light steps draw the student's fragment shader with the solution's
// vertex shader), and the final check of both together waits for it. A
// fragment mistake never fails a vertex step. The gate touches only its
// own step (no other scene has the light behind a surface); a normal not
// normalized again fails specular, whose highlight on the sphere shows the
// interpolated normals' shorter length, and the steps that need it wait.
TEST_F(GlExercise, EachStageIsJudgedAlone) {
    for (const char* vertex_mistake : {"mistake_normal_with_world", "mistake_normal_w1"}) {
        const CheckReport r = check(folder(vertex_mistake));
        EXPECT_EQ(failed(r), std::vector<std::string>{"world_normal"}) << vertex_mistake;
        EXPECT_EQ(waiting(r), std::vector<std::string>{"together"}) << vertex_mistake;
    }
    for (const char* fragment_mistake :
         {"mistake_diffuse_without_clamp", "mistake_to_light_reversed", "mistake_reflect_sign", "mistake_eye_reversed",
          "mistake_specular_without_gate", "mistake_no_texture", "mistake_texture_added", "mistake_no_renormalize"}) {
        const CheckReport r = check(folder(fragment_mistake));
        EXPECT_EQ(step(r, "world_position").state(), StepResult::State::Passed) << fragment_mistake;
        EXPECT_EQ(step(r, "world_normal").state(), StepResult::State::Passed) << fragment_mistake;
        EXPECT_FALSE(failed(r).empty()) << fragment_mistake;
    }
    EXPECT_EQ(failed(check(folder("mistake_specular_without_gate"))), std::vector<std::string>{"specular_gate"});
    const CheckReport unnormalized = check(folder("mistake_no_renormalize"));
    EXPECT_EQ(failed(unnormalized), std::vector<std::string>{"specular"});
    EXPECT_EQ(waiting(unnormalized),
              (std::vector<std::string>{"specular_gate", "texture", "point_light", "directional_light", "together"}));
}

// A student working in the sheet's order sees exactly the steps done as
// ticks: after the vertex shader, after each term, after the gate and after
// the texture. A step not done yet is a cross or waits for the step it
// needs; never a tick for a part not written.
TEST_F(GlExercise, PartialSolutionsInTheSheetsOrderTickTheirSteps) {
    const auto vertex_only = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-partial-1";
    std::filesystem::create_directories(vertex_only);
    std::filesystem::copy_file(solution_folder() + "/lights.vert", vertex_only / "lights.vert",
                               std::filesystem::copy_options::overwrite_existing);
    std::ofstream(vertex_only / "lights.frag") << skeleton_fragment_shader();
    struct Partial {
        std::string dir;
        std::vector<std::string> ticks, crosses;
        // What each cross names: the term not written yet, or the next
        // part's mistake (the skeleton's texture alone is also what a
        // texture added to the white ambient plane gives).
        std::map<std::string, std::vector<std::string>> names;
    };
    const std::vector<Partial> partials{
        {vertex_only.string(), {"world_position", "world_normal"}, {"ambient"}, {{"ambient", {"texture_added", "no_ambient"}}}},
        {folder("partial_2_ambient"), {"world_position", "world_normal", "ambient"}, {"diffuse"}, {{"diffuse", {"no_diffuse"}}}},
        {folder("partial_3_diffuse"),
         {"world_position", "world_normal", "ambient", "diffuse"},
         {"specular"},
         {{"specular", {"no_specular"}}}},
        {folder("partial_4_specular"),
         {"world_position", "world_normal", "ambient", "diffuse", "specular"},
         {"specular_gate", "texture"},
         {{"specular_gate", {"specular_without_gate"}}, {"texture", {"no_texture"}}}},
        {folder("partial_5_gate"),
         {"world_position", "world_normal", "ambient", "diffuse", "specular", "specular_gate"},
         {"texture"},
         {{"texture", {"no_texture"}}}},
        {solution_folder(),
         {"world_position", "world_normal", "ambient", "diffuse", "specular", "specular_gate", "texture", "point_light",
          "directional_light", "together"},
         {},
         {}},
    };
    for (const Partial& p : partials) {
        const CheckReport r = check(p.dir);
        const std::string report = report_text(exercise(), r, Language::English);
        EXPECT_EQ(ticked(r), p.ticks) << p.dir << ":\n" << report;
        EXPECT_EQ(failed(r), p.crosses) << p.dir << ":\n" << report;
        for (const auto& [id, names] : p.names) {
            EXPECT_EQ(named(step(r, id)), names) << p.dir << ", " << id << ":\n" << report;
            for (const std::string& name : names)
                EXPECT_NE(step_message(exercise(), step(r, id), Language::Hungarian).find(name), std::string::npos);
        }
        // Everything after: waiting, for a step that does not pass.
        EXPECT_EQ(ticked(r).size() + failed(r).size() + waiting(r).size(), r.steps.size()) << p.dir << ":\n" << report;
        for (const StepResult& s : r.steps)
            if (s.state() == StepResult::State::Waiting) {
                EXPECT_NE(step(r, s.waiting_for).state(), StepResult::State::Passed) << p.dir << ", " << s.id;
            }
    }
}

// With the true inverse transpose, w = 1 gives the same picture as w = 0:
// the translation is in worldIT's bottom row, not its fourth column. Only
// the exercise's altered fourth column makes the mistake visible.
TEST_F(GlExercise, NormalW1IsInvisibleWithTheTrueInverseTranspose) {
    StudentProgram wrong(folder("mistake_normal_w1"), "lights.vert", "lights.frag");
    ASSERT_TRUE(wrong.ok());
    std::size_t ellipsoid = 0;
    while (exercise().scenes[ellipsoid].name != "ellipsoid") ++ellipsoid;
    ExerciseScene exact = exercise().scenes[ellipsoid];
    ASSERT_NE(exact.normal_matrix_column3, glm::vec3(0.0f));
    const ImageTolerance& tol = exercise().tolerance;
    exact.normal_matrix_column3 = glm::vec3(0.0f);
    const ReferenceImage& truth = refs().correct(ellipsoid);  // w = 0: the column changes nothing
    const std::vector<std::uint8_t> mask = judged_pixels(truth);
    EXPECT_TRUE(within(compare_images(wrong.render(exact, exercise().width, exercise().height), truth.to_image(), mask), tol));
    EXPECT_FALSE(within(
        compare_images(wrong.render(exercise().scenes[ellipsoid], exercise().width, exercise().height), truth.to_image(), mask),
        tol));
}

// In a browser the check draws in the page (exercise/loop_guard.hpp): the
// endless loop, guarded, finishes, and its pixels show the marker colour;
// the correct solution guarded draws what it draws unguarded.
TEST_F(GlExercise, GuardedLoopsFinishAndShowTheMarker) {
    StudentProgram endless(folder("endless_loop"), "lights.vert", "lights.frag", /*guard_loops=*/true);
    ASSERT_TRUE(endless.ok());
    const ExerciseScene& scene = exercise().scenes.at(0);
    EXPECT_TRUE(shows_capped_loop(endless.render(scene, exercise().width, exercise().height)));
    StudentProgram plain(solution_folder(), "lights.vert", "lights.frag");
    StudentProgram guarded(solution_folder(), "lights.vert", "lights.frag", /*guard_loops=*/true);
    ASSERT_TRUE(guarded.ok());
    const Image a = plain.render(scene, exercise().width, exercise().height);
    const Image b = guarded.render(scene, exercise().width, exercise().height);
    EXPECT_FALSE(shows_capped_loop(b));
    EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(GlExercise, TheSkeletonTicksNothing) {
    // `exercise new` writes only gl_Position, the texture coordinates and
    // the texture lookup: the two vertex steps and ambient fail (nothing of
    // theirs is written), every later step waits for one of them.
    const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-skeleton";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "lights.vert") << skeleton_vertex_shader();
    std::ofstream(dir / "lights.frag") << skeleton_fragment_shader();
    CheckReport r = check(dir.string());
    const std::string report = report_text(exercise(), r, Language::English);
    EXPECT_TRUE(ticked(r).empty()) << report;
    EXPECT_EQ(failed(r), (std::vector<std::string>{"world_position", "world_normal", "ambient"})) << report;
    EXPECT_EQ(waiting(r).size(), r.steps.size() - 3) << report;
}

TEST_F(GlExercise, BadShadersGiveAClearLog) {
    struct Case {
        const char* folder;
        const char* file;
        int line;  // 0: any
        const char* message_part;
    };
    for (const Case& c : {Case{"compile_error", "lights.frag", 0, "error"},
                          Case{"wrong_type", "lights.frag", 15, "uniform Kd is declared vec3"},
                          Case{"missing_main", "lights.frag", 0, "no main function"},
                          Case{"empty", "lights.frag", 0, "the file is empty"},
                          Case{"binary", "lights.frag", 0, "not a text file"}}) {
        StudentProgram p(folder(c.folder), "lights.vert", "lights.frag");
        EXPECT_FALSE(p.ok()) << c.folder;
        ASSERT_FALSE(p.log().empty()) << c.folder;
        EXPECT_EQ(p.log()[0].file, c.file) << c.folder;
        if (c.line) {
            EXPECT_EQ(p.log()[0].line, c.line) << c.folder;
        }
        EXPECT_NE(p.log()[0].message.find(c.message_part), std::string::npos) << c.folder << ": " << p.log()[0].message;
    }
    StudentProgram e(folder("compile_error"), "lights.vert", "lights.frag");
    ASSERT_FALSE(e.log().empty());
    EXPECT_GE(e.log()[0].line, 22);  // the missing semicolon's line, or the next statement's
    EXPECT_LE(e.log()[0].line, 24);
}

TEST_F(GlExercise, MissingOutputAndLocationsAreNamed) {
    const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-interface";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "lights.vert") << "#version 330 core\nin vec3 vs_in_pos;\nlayout(location = 1) in vec2 vs_in_tex;\n"
                                          "out vec2 t;\nvoid main() { t = vs_in_tex; gl_Position = vec4(vs_in_pos, 1); }\n";
    std::ofstream(dir / "lights.frag") << "#version 330 core\nin vec2 t;\nout vec4 colour;\nvoid main() { colour = vec4(t, 0, 1); }\n";
    StudentProgram p(dir.string(), "lights.vert", "lights.frag");
    EXPECT_FALSE(p.ok());
    std::string all;
    for (const ShaderMessage& m : p.log()) all += m.file + ":" + std::to_string(m.line) + ": " + m.message + "\n";
    EXPECT_NE(all.find("lights.frag:0: no output fs_out_col"), std::string::npos) << all;
    EXPECT_NE(all.find("input vs_in_tex must be at layout(location = 2)"), std::string::npos) << all;
}

// A correct solution in the course's own conventions (no layout, the
// inputs bound by name, vs_in_normal, vs_out_tex0, uniforms with defaults,
// 0.0f, no #version in the fragment shader): every step its light allows
// passes, the steps it cannot express say so and are not failed.
TEST_F(GlExercise, TheCoursesOwnConventionsPass) {
    const CheckReport point = check(folder("course_conventions"));
    const std::string point_text = report_text(exercise(), point, Language::English);
    EXPECT_TRUE(point.passed()) << point_text;
    EXPECT_TRUE(failed(point).empty()) << point_text;
    EXPECT_EQ(step(point, "directional_light").state(), StepResult::State::NotApplicable) << point_text;
    EXPECT_EQ(step(point, "directional_light").not_applicable, kOnlyPointLight);
    EXPECT_NE(step_message(exercise(), step(point, "directional_light"), Language::English).find("uniform vec3 light_pos"),
              std::string::npos);
    EXPECT_EQ(ticked(point).size(), point.steps.size() - 1) << point_text;

    const CheckReport sun = check(folder("course_conventions_directional"));
    const std::string sun_text = report_text(exercise(), sun, Language::English);
    EXPECT_TRUE(sun.passed()) << sun_text;
    EXPECT_TRUE(failed(sun).empty()) << sun_text;
    EXPECT_EQ(ticked(sun), (std::vector<std::string>{"world_position", "world_normal", "directional_light"})) << sun_text;
}

// A name LightLab never sets is silently zero in a shader: the report says
// so, with its file, line and the nearest known name, and still judges.
TEST_F(GlExercise, NamesLightLabNeverSetsAreWarned) {
    const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-unknown-name";
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(solution_folder() + "/lights.vert", dir / "lights.vert",
                               std::filesystem::copy_options::overwrite_existing);
    std::ifstream in(solution_folder() + "/lights.frag");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string sp = "uniform float specular_power;";
    ASSERT_NE(text.find(sp), std::string::npos);
    text.replace(text.find(sp), sp.size(), "uniform float specular_pow;");
    for (std::size_t at = text.find("specular_power"); at != std::string::npos; at = text.find("specular_power", at))
        text.replace(at, 14, "specular_pow");
    std::ofstream(dir / "lights.frag") << text;
    const CheckReport r = check(dir.string());
    ASSERT_EQ(r.warnings.size(), 1u) << report_text(exercise(), r, Language::English);
    EXPECT_EQ(r.warnings[0].file, "lights.frag");
    EXPECT_GT(r.warnings[0].line, 0);
    EXPECT_EQ(r.warnings[0].message, "`specular_pow` is never set by LightLab: did you mean `specular_power`?");
    EXPECT_FALSE(r.passed());  // pow(x, 0) = 1: every highlight is wrong
}

// --- The files as students save them (issue 20) ---

namespace {

std::string all_messages(const std::vector<ShaderMessage>& log) {
    std::string all;
    for (const ShaderMessage& m : log) all += m.file + ":" + std::to_string(m.line) + ": " + m.message + "\n";
    return all;
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A folder of the solution's two files, each changed by `edit` (file name, text).
template <typename Edit>
std::string solution_variant(const std::string& name, Edit edit) {
    const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / ("exercise-" + name);
    std::filesystem::create_directories(dir);
    for (const char* file : {"lights.vert", "lights.frag"}) {
        std::string text = read_text(std::filesystem::path(solution_folder()) / file);
        edit(std::string(file), text);
        std::ofstream(dir / file, std::ios::binary) << text;
    }
    return dir.string();
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

}  // namespace

TEST_F(GlExercise, TheSolutionSavedWithAByteOrderMarkPasses) {
    ASSERT_EQ(read_text(std::filesystem::path(folder("solution_bom")) / "lights.vert").rfind("\xEF\xBB\xBF#version", 0), 0u);
    StudentProgram p(folder("solution_bom"), "lights.vert", "lights.frag");
    EXPECT_TRUE(p.warnings().empty()) << all_messages(p.warnings());
    CheckReport r = check(folder("solution_bom"));  // its vertex shader has CRLF line ends too
    EXPECT_TRUE(r.passed()) << report_text(exercise(), r, Language::English);
}

TEST_F(GlExercise, AnIncludeIsRefusedAndNoFileIsRead) {
    StudentProgram p(folder("include_passwd"), "lights.vert", "lights.frag");
    EXPECT_FALSE(p.ok());
    ASSERT_EQ(p.log().size(), 1u) << all_messages(p.log());
    EXPECT_EQ(p.log()[0].file, "lights.frag");
    EXPECT_EQ(p.log()[0].line, 3);
    EXPECT_EQ(p.log()[0].message.rfind("#include is not allowed", 0), 0u) << p.log()[0].message;
    // A file of our own with a word in it that nothing else says: the
    // include of its absolute path (and through a joined line) shows it nowhere.
    const auto secret = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-secret.glsl";
    std::ofstream(secret) << "vec4 teachers_secret_word_q7x() { return vec4(1); }\n";
    for (const std::string& directive : {"#include \"" + secret.string() + "\"", "#inc\\\nlude \"" + secret.string() + "\""}) {
        const std::string dir = solution_variant("include-secret", [&](const std::string& file, std::string& text) {
            if (file == "lights.frag") text.insert(text.find('\n') + 1, directive + "\n");
        });
        StudentProgram q(dir, "lights.vert", "lights.frag");
        EXPECT_FALSE(q.ok());
        const std::string all = all_messages(q.log());
        EXPECT_NE(all.find("lights.frag:2: #include is not allowed"), std::string::npos) << all;
        EXPECT_EQ(all.find("teachers_secret_word_q7x"), std::string::npos) << all;
    }
    const std::string passwd = read_text("/etc/passwd");
    std::istringstream lines(passwd);
    for (std::string line; std::getline(lines, line);) {
        if (line.size() > 4) {
            EXPECT_EQ(all_messages(p.log()).find(line), std::string::npos) << line;
        }
    }
}

TEST_F(GlExercise, AFragmentShaderWithoutVersionBuildsWithAWarning) {
    StudentProgram p(folder("no_version"), "lights.vert", "lights.frag");
    ASSERT_TRUE(p.ok()) << all_messages(p.log());
    ASSERT_EQ(p.warnings().size(), 1u) << all_messages(p.warnings());
    EXPECT_EQ(p.warnings()[0].file, "lights.frag");
    EXPECT_EQ(p.warnings()[0].message, "no #version line: compiled as #version 330 core");
    EXPECT_TRUE(check(folder("no_version")).passed());
}

TEST_F(GlExercise, SyntaxErrorsAreAtTheirFileAndLine) {
    for (const auto& [name, file, line] : {std::tuple<const char*, const char*, int>{"syntax_error_frag", "lights.frag", 30},
                                           std::tuple<const char*, const char*, int>{"syntax_error_vert", "lights.vert", 18}}) {
        StudentProgram p(folder(name), "lights.vert", "lights.frag");
        EXPECT_FALSE(p.ok()) << name;
        ASSERT_FALSE(p.log().empty()) << name;
        EXPECT_EQ(p.log()[0].file, file) << all_messages(p.log());
        EXPECT_EQ(p.log()[0].line, line) << all_messages(p.log());
        EXPECT_NE(p.log()[0].message.find("error"), std::string::npos) << all_messages(p.log());
    }
}

// The versions of OpenGL 3.3 core compile as written (Mesa's core profile
// takes 1.30 too), without layout(location = ...): the inputs are bound by
// name, the course's other names as well.
TEST_F(GlExercise, OlderVersionsAndNoLayoutsBuildAndPass) {
    for (const char* version : {"130", "140", "150", "150 core", "330"}) {
        const std::string dir = solution_variant("version", [&](const std::string&, std::string& text) {
            replace_all(text, "#version 330 core", std::string("#version ") + version);
            for (const char* layout : {"layout(location = 0) ", "layout(location = 1) ", "layout(location = 2) "})
                replace_all(text, layout, "");
            if (std::string(version) == "130") {  // and the course's other names
                replace_all(text, "vs_in_norm", "vs_in_normal");
                replace_all(text, "vs_in_tex", "vs_in_tex0");
            }
        });
        ASSERT_EQ(read_text(std::filesystem::path(dir) / "lights.vert").find("layout"), std::string::npos);
        StudentProgram p(dir, "lights.vert", "lights.frag");
        ASSERT_TRUE(p.ok()) << version << ": " << all_messages(p.log());
        EXPECT_TRUE(p.warnings().empty()) << version << ": " << all_messages(p.warnings());
        if (std::string(version) == "130" || std::string(version) == "150") {
            CheckReport r = check(dir);
            EXPECT_TRUE(r.passed()) << version << ":\n" << report_text(exercise(), r, Language::English);
        }
    }
}

// A vertex shader without the output a vertex step reads fails that step
// with the reason (not a black picture), in both languages; the fragment
// steps, drawn with the exercise's vertex shader, are not touched.
TEST_F(GlExercise, AMissingVertexOutputIsNamed) {
    const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-no-normal-output";
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(solution_folder() + "/lights.frag", dir / "lights.frag",
                               std::filesystem::copy_options::overwrite_existing);
    std::ifstream in(solution_folder() + "/lights.vert");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const std::string line : {"out vec3 vs_out_norm;", "vs_out_norm = (worldIT * vec4(vs_in_norm, 0)).xyz;"}) {
        ASSERT_NE(text.find(line), std::string::npos) << line;
        text.erase(text.find(line), line.size());
    }
    std::ofstream(dir / "lights.vert") << text;
    const CheckReport r = check(dir.string());
    const StepResult& normal = step(r, "world_normal");
    EXPECT_EQ(normal.state(), StepResult::State::Failed);
    EXPECT_EQ(step_message(exercise(), normal, Language::English),
              "the vertex shader gives no output the checker can read: out vec3 vs_out_norm;");
    EXPECT_EQ(step_message(exercise(), normal, Language::Hungarian).rfind("a vertex shadernek nincs olyan kimenete", 0), 0u);
    EXPECT_EQ(failed(r), std::vector<std::string>{"world_normal"});
}
