// The exercise's check in the page (see background_check.hpp): a browser
// runs no processes, so the student's program is built and drawn here, in
// the window's own GL context, and judged as `lightlab check` judges it
// (exercise/judge). What the desktop's child process guards against, a
// shader that never finishes, is guarded against in the shaders: their
// loops stop after kLoopGuardLimit iterations (exercise/loop_guard.hpp).
#include "app/background_check.hpp"

#include "exercise/judge.hpp"
#include "exercise/loop_guard.hpp"
#include "gpu/student_program.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace lightlab {

bool BackgroundCheck::start(const ExerciseConfig& cfg) {
    stop();
    if (!exercise_) {
        std::optional<Exercise> loaded = load_exercise(cfg);  // its message on stderr
        if (!loaded) return false;
        exercise_ = std::make_unique<Exercise>(std::move(*loaded));
        refs_ = std::make_unique<ReferenceRenders>(*exercise_);  // each scene drawn once, at its first use
    }
    const Exercise* exercise = exercise_.get();
    CheckReport report;
    if (std::optional<std::string> missing = missing_student_file(cfg, *exercise)) {
        report = unfinished_report(*exercise, *missing);
    } else {
        // Loops guarded: a shader that never ends would hang the page (exercise/loop_guard.hpp).
        StudentProgram program(cfg.dir, exercise->vertex_file, exercise->fragment_file, /*guard_loops=*/true);
        if (!program.ok()) {
            report = compile_failure_report(*exercise, program.log());
        } else {
            std::vector<Image> images = render_exercise_scenes(program, *exercise);
            if (std::any_of(images.begin(), images.end(), shows_capped_loop)) {
                report = unfinished_report(*exercise, "the shaders did not finish: a loop ran over " +
                                                          std::to_string(kLoopGuardLimit) +
                                                          " times for one pixel (an endless loop?), and was stopped");
            } else {
                if (solution_.empty()) solution_ = render_exercise_solution(*exercise);  // the same every check
                report = judge_exercise(*exercise, images, *refs_, solution_);
            }
        }
    }
    report_ = nlohmann::json::parse(report_json(*exercise, report));
    return true;
}

std::optional<nlohmann::json> BackgroundCheck::poll() { return std::exchange(report_, std::nullopt); }

void BackgroundCheck::stop() { report_.reset(); }

}  // namespace lightlab
