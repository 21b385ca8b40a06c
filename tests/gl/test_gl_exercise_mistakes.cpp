// The exercise checker's newer mistakes on real shaders
// (tests/data/exercise/mistake_*): each planted alone in the exercise's
// solution is named in every step whose scenes show it, in both languages.
// The student's way through the sheet (the missing term named at each
// partial solution): tests/gl/test_gl_exercise.cpp.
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
        StudentProgram program(dir, "lights.vert", "lights.frag", false, exercise().interface);
        EXPECT_TRUE(program.ok()) << dir << ": " << (program.log().empty() ? "" : program.log()[0].message);
        if (!program.ok()) return {};
        static const Pictures solution = render_exercise_solution(exercise());
        return judge_exercise(exercise(), render_exercise_pictures(program, exercise(), dir).student, refs(), solution);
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
            const PictureKind kind = picture_kind(step);
            for (std::size_t s : step.scenes) {
                const ReferenceImage& right = refs().correct({kind, s});
                if (!within(compare_images(refs().with({kind, s}, mistake).to_image(), right.to_image(), judged_pixels(right)),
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

// Each planted mistake: every step that lists it, whose scenes show it and
// that is judged (not waiting for an earlier step that the mistake already
// fails) fails and names it (with its twin, where two mistakes give one
// picture), in English and in Hungarian; no other step names anything for
// it. `home` is the first step that shows it, which must be judged.
TEST_F(GlExerciseMistakes, EachNewMistakeIsNamedWhereItsScenesShowIt) {
    const std::map<std::string, std::string> home{
        {"no_ambient", "ambient"},
        {"no_diffuse", "diffuse"},
        {"no_specular", "specular"},
        {"position_w0", "world_position"},
        {"normal_in_model_space", "world_normal"},
        {"light_w_ignored", "directional_light"},
        {"light_always_directional", "diffuse"},
        {"blinn_half_vector", "specular"},
        {"lit_per_vertex", "diffuse"},
        {"specular_without_clamp", "ambient"},
    };
    for (const auto& [id, home_step] : home) {
        const std::size_t m = mistake_index(id);
        const std::vector<std::string> showing = steps_showing(m);
        EXPECT_NE(std::find(showing.begin(), showing.end(), home_step), showing.end()) << id << " in " << home_step;
        const CheckReport r = check(folder("mistake_" + id));
        const std::string report = report_text(exercise(), r, Language::English);
        EXPECT_EQ(step(r, home_step).state(), StepResult::State::Failed) << id << ":\n" << report;
        for (const StepResult& s : r.steps) {
            if (s.state() == StepResult::State::Waiting) continue;  // not judged: never a tick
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
