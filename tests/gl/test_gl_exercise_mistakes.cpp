// The exercise checker's newer mistakes on real shaders
// (tests/data/exercise/mistake_*): each planted alone in the exercise's
// solution is named in every step whose scenes show it, in both languages;
// and the student's way through the sheet (the skeleton, then ambient only,
// then ambient and diffuse) gets the missing term's name on the steps that
// need it instead of "no known mistake gives this picture".
#include "gl_test_support.hpp"

#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "exercise/report.hpp"
#include "exercise/student_files.hpp"
#include "gpu/student_program.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

using namespace lightlab;
using namespace lightlab::test;

namespace {

std::string folder(const std::string& name) { return std::string(LIGHTLAB_TEST_DATA) + "/exercise/" + name; }
std::string solution_file(const std::string& name) {
    return std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/solutions/lights/" + name;
}
std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class GlExerciseMistakes : public GlTest {
protected:
    static const Exercise& exercise() {
        static const Exercise ex = load_exercise_file(std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/lights.json");
        return ex;
    }
    static ReferenceRenders& refs() {
        static ReferenceRenders r(exercise());
        return r;
    }
    static CheckReport check(const std::string& dir) {
        StudentProgram program(dir, "lights.vert", "lights.frag");
        EXPECT_TRUE(program.ok()) << dir << ": " << (program.log().empty() ? "" : program.log()[0].message);
        if (!program.ok()) return {};
        static const std::vector<Image> solution = render_exercise_solution(exercise());
        return judge_exercise(exercise(), render_exercise_scenes(program, exercise()), refs(), solution);
    }
    static std::size_t mistake_index(const std::string& id) {
        for (std::size_t m = 0; m < exercise().mistakes.size(); ++m)
            if (exercise().mistakes[m].id == id) return m;
        throw std::runtime_error("no mistake " + id);
    }
    static std::vector<std::string> named(const StepResult& s) {
        std::vector<std::string> ids;
        for (std::size_t m : s.mistakes) ids.push_back(exercise().mistakes[m].id);
        return ids;
    }
    // The steps that list `mistake` and have a scene where its CPU reference
    // differs from the right one: there the checker must name it.
    static std::vector<std::string> steps_showing(std::size_t mistake) {
        std::vector<std::string> ids;
        for (const ExerciseStep& step : exercise().steps) {
            if (std::find(step.mistakes.begin(), step.mistakes.end(), mistake) == step.mistakes.end()) continue;
            for (std::size_t s : step.scenes) {
                const ReferenceImage& right = refs().correct(s);
                if (!within(compare_images(refs().with(s, mistake).to_image(), right.to_image(), judged_pixels(right)),
                            exercise().tolerance)) {
                    ids.push_back(step.id);
                    break;
                }
            }
        }
        return ids;
    }
    static const StepResult& step(const CheckReport& r, const std::string& id) {
        for (const StepResult& s : r.steps)
            if (s.id == id) return s;
        throw std::runtime_error("no step " + id);
    }
};

}  // namespace

// Each planted mistake: every step that lists it and whose scenes show it
// fails and names it (with its twin, where two mistakes give one picture),
// in English and in Hungarian; no other step names anything for it. `home`
// is the step made for it, which must be among them.
TEST_F(GlExerciseMistakes, EachNewMistakeIsNamedWhereItsScenesShowIt) {
    const std::map<std::string, std::string> home{
        {"no_ambient", "diffuse"},
        {"no_diffuse", "diffuse"},
        {"no_specular", "specular"},
        {"position_w0", "world_position"},
        {"normal_in_model_space", "world_normal"},
        {"light_w_ignored", "directional_light"},
        {"light_always_directional", "point_light"},
        {"blinn_half_vector", "specular"},
        {"lit_per_vertex", "diffuse"},
        {"specular_without_clamp", "specular"},
    };
    for (const auto& [id, home_step] : home) {
        const std::size_t m = mistake_index(id);
        const std::vector<std::string> showing = steps_showing(m);
        EXPECT_NE(std::find(showing.begin(), showing.end(), home_step), showing.end()) << id << " in " << home_step;
        const CheckReport r = check(folder("mistake_" + id));
        const std::string report = report_text(exercise(), r, Language::English);
        for (const StepResult& s : r.steps) {
            const bool shown = std::find(showing.begin(), showing.end(), s.id) != showing.end();
            const std::vector<std::string> names = named(s);
            if (!shown) {
                // A step that does not list it may still see the change
                // (no_ambient on a step made for another term), but names
                // no other mistake for it.
                EXPECT_TRUE(s.passed || names.empty()) << id << ", step " << s.id << ":\n" << report;
                continue;
            }
            EXPECT_FALSE(s.passed) << id << ", step " << s.id << ":\n" << report;
            EXPECT_NE(std::find(names.begin(), names.end(), id), names.end()) << id << ", step " << s.id << ":\n"
                                                                              << report;
            const ExerciseMistake& mistake = exercise().mistakes[m];
            const std::string en = step_message(exercise(), s, Language::English);
            const std::string hu = step_message(exercise(), s, Language::Hungarian);
            EXPECT_NE(en.find("it looks like"), std::string::npos) << en;
            EXPECT_NE(en.find(id), std::string::npos) << en;
            EXPECT_NE(en.find(mistake.explanation.en), std::string::npos) << en;
            EXPECT_NE(hu.find("olyan, mint"), std::string::npos) << hu;
            EXPECT_NE(hu.find(id), std::string::npos) << hu;
            EXPECT_NE(hu.find(mistake.explanation.hu), std::string::npos) << hu;
        }
    }
}

// The sheet's way: the skeleton, then the ambient term alone, then ambient
// and diffuse, each with the solution's vertex shader. A step that needs a
// term not written yet names it (the diffuse step, drawn with Ks = 0, is
// "no_diffuse" for ambient alone); a step that needs two missing terms is a
// picture no single mistake gives.
TEST_F(GlExerciseMistakes, ATermNotWrittenYetIsNamedAsSuch) {
    const std::string skeleton = skeleton_fragment_shader();
    const std::string last = "\tfs_out_col = texture(texImage, vs_out_tex);";
    ASSERT_NE(skeleton.find(last), std::string::npos);
    const std::string ambient = "\tvec4 ambient = La * Ka;\n";
    const std::string diffuse = "\tvec3 normal = normalize(vs_out_norm);\n"
                                "\tvec3 toLight;\n"
                                "\tif (light_pos.w == 0.0)\n"
                                "\t\ttoLight = normalize(light_pos.xyz);\n"
                                "\telse\n"
                                "\t\ttoLight = normalize(light_pos.xyz - vs_out_pos);\n"
                                "\tfloat di = clamp(dot(toLight, normal), 0.0, 1.0);\n"
                                "\tvec4 diffuse = Ld * Kd * di;\n";
    struct Stage {
        const char* name;
        std::string fragment;
        std::vector<std::string> passing;
        // step -> what it names: the missing term, and on the ellipsoid lit
        // from the eye also the light used the wrong way, whose picture is
        // the same ambient colour alone there.
        std::map<std::string, std::vector<std::string>> names;
    };
    auto with = [&](const std::string& code, const std::string& sum) {
        std::string f = skeleton;
        return f.replace(f.find(last), last.size(), code + "\tfs_out_col = " + sum + " * texture(texImage, vs_out_tex);");
    };
    const std::vector<Stage> stages{
        {"skeleton", skeleton, {}, {}},
        // The sphere lit from behind shows nothing but its ambient light
        // (its lit rim is not seen): specular_gate passes from the start.
        {"ambient", with(ambient, "ambient"), {"ambient", "specular_gate"},
         {{"diffuse", {"no_diffuse"}}, {"world_normal", {"to_light_reversed", "no_diffuse"}}}},
        {"ambient_diffuse",
         with(ambient + diffuse, "(ambient + diffuse)"),
         {"world_normal", "ambient", "diffuse", "specular_gate"},
         {{"world_position", {"no_specular"}},
          {"specular", {"no_specular"}},
          {"texture", {"no_specular"}},
          {"point_light", {"no_specular"}},
          {"directional_light", {"no_specular"}}}},
    };
    const std::string vertex = read_text(solution_file("lights.vert"));
    ASSERT_FALSE(vertex.empty());
    for (const Stage& stage : stages) {
        const auto dir = std::filesystem::path(LIGHTLAB_TEST_OUT) / (std::string("exercise-partial-") + stage.name);
        std::filesystem::create_directories(dir);
        std::ofstream(dir / "lights.vert") << vertex;
        std::ofstream(dir / "lights.frag") << stage.fragment;
        const CheckReport r = check(dir.string());
        const std::string report = report_text(exercise(), r, Language::English);
        for (const StepResult& s : r.steps) {
            const bool passes =
                std::find(stage.passing.begin(), stage.passing.end(), s.id) != stage.passing.end();
            EXPECT_EQ(s.passed, passes) << stage.name << ", step " << s.id << ":\n" << report;
            const auto want = stage.names.find(s.id);
            if (want != stage.names.end()) {
                EXPECT_EQ(named(s), want->second) << stage.name << ", step " << s.id << ":\n" << report;
                for (const std::string& id : want->second) {
                    EXPECT_NE(step_message(exercise(), s, Language::English).find(id), std::string::npos);
                    EXPECT_NE(step_message(exercise(), s, Language::Hungarian).find(id), std::string::npos);
                }
            } else if (!s.passed) {
                // Two terms missing, or none written: no single mistake's picture.
                EXPECT_EQ(named(s), std::vector<std::string>{}) << stage.name << ", step " << s.id << ":\n" << report;
                EXPECT_NE(step_message(exercise(), s, Language::English).find("no known mistake gives this picture"),
                          std::string::npos);
            }
        }
    }
}
