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
#include <map>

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
    // Build and draw every scene, then judge; the folder must build.
    static CheckReport check(const std::string& dir) {
        StudentProgram program(dir, "lights.vert", "lights.frag");
        EXPECT_TRUE(program.ok()) << dir << ": " << (program.log().empty() ? "" : program.log()[0].message);
        if (!program.ok()) return {};
        static const std::vector<Image> solution = render_exercise_solution(exercise());
        EXPECT_EQ(solution.size(), exercise().scenes.size()) << "the exercise's solution did not draw";
        return judge_exercise(exercise(), render_exercise_scenes(program, exercise()), refs(), solution);
    }
    static std::vector<std::string> failed(const CheckReport& r) {
        std::vector<std::string> ids;
        for (const StepResult& s : r.steps)
            if (!s.passed) ids.push_back(s.id);
        return ids;
    }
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
        ASSERT_EQ(r.steps.size(), 9u);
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
        {"no_renormalize", {"world_normal", {"no_renormalize"}}},
        {"diffuse_without_clamp", {"diffuse", {"diffuse_without_clamp"}}},
        {"to_light_reversed", {"diffuse", {"to_light_reversed"}}},
        {"reflect_sign", {"specular", {"reflect_sign", "eye_reversed"}}},
        {"eye_reversed", {"specular", {"reflect_sign", "eye_reversed"}}},
        {"specular_without_gate", {"specular_gate", {"specular_without_gate"}}},
        {"no_texture", {"texture", {"no_texture"}}},
        {"texture_added", {"texture", {"texture_added"}}},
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

// The normal's transformation and the gate touch only their own step (the
// other scenes have no non-uniform scale, and no light behind a surface).
// A normal not normalized again also fails the steps drawn on curved
// meshes, whose interpolated normals are shorter than 1: rightly so.
TEST_F(GlExercise, NormalAndGateMistakesFailOnlyTheirStep) {
    EXPECT_EQ(failed(check(folder("mistake_normal_with_world"))), std::vector<std::string>{"world_normal"});
    EXPECT_EQ(failed(check(folder("mistake_normal_w1"))), std::vector<std::string>{"world_normal"});
    EXPECT_EQ(failed(check(folder("mistake_specular_without_gate"))), std::vector<std::string>{"specular_gate"});
    EXPECT_EQ(failed(check(folder("mistake_no_renormalize"))),
              (std::vector<std::string>{"world_normal", "specular", "texture", "point_light", "directional_light"}));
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

TEST_F(GlExercise, TheSkeletonFailsEveryStep) {
    // `exercise new` writes only gl_Position, the texture coordinates and
    // the texture lookup: every step's scenes need the lighting sum, which
    // it does not have yet, so all nine fail and no mistake is named.
    const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / "exercise-skeleton";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "lights.vert") << skeleton_vertex_shader();
    std::ofstream(dir / "lights.frag") << skeleton_fragment_shader();
    CheckReport r = check(dir.string());
    EXPECT_EQ(failed(r).size(), 9u) << report_text(exercise(), r, Language::English);
    for (const StepResult& s : r.steps) EXPECT_TRUE(s.mistakes.empty()) << s.id;
}

TEST_F(GlExercise, BadShadersGiveAClearLog) {
    struct Case {
        const char* folder;
        const char* file;
        int line;  // 0: any
        const char* message_part;
    };
    for (const Case& c : {Case{"compile_error", "lights.frag", 0, "error"},
                          Case{"wrong_type", "lights.frag", 10, "uniform light_pos is declared vec3"},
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
    std::ofstream(dir / "lights.vert") << "#version 330 core\nin vec3 vs_in_pos;\nin vec2 vs_in_tex;\nout vec2 t;\n"
                                          "void main() { t = vs_in_tex; gl_Position = vec4(vs_in_pos, 1); }\n";
    std::ofstream(dir / "lights.frag") << "#version 330 core\nin vec2 t;\nout vec4 colour;\nvoid main() { colour = vec4(t, 0, 1); }\n";
    StudentProgram p(dir.string(), "lights.vert", "lights.frag");
    EXPECT_FALSE(p.ok());
    std::string all;
    for (const ShaderMessage& m : p.log()) all += m.file + ":" + std::to_string(m.line) + ": " + m.message + "\n";
    EXPECT_NE(all.find("lights.frag:0: no output fs_out_col"), std::string::npos) << all;
    EXPECT_NE(all.find("input vs_in_tex must be at layout(location = 2)"), std::string::npos) << all;
}
