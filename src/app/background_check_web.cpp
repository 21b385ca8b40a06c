// The page's check (see background_check.hpp): a browser runs no
// processes, so the student's program is built and drawn here, in the
// window's own GL context, and judged as `lightlab check` judges it
// (exercise/judge), its CheckReport kept for the next poll(). What the
// desktop's child process guards against, a shader that never finishes, is
// guarded against in the shaders: their loops stop after kLoopGuardLimit
// iterations (exercise/loop_guard.hpp).
#include "app/background_check.hpp"

#include "exercise/loop_guard.hpp"
#include "gpu/student_program.hpp"
#include "scene/image.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace lightlab {

namespace {

class PageCheck final : public BackgroundCheck {
public:
    explicit PageCheck(const Exercise& exercise) : exercise_(exercise) {}

    bool start(const ExerciseConfig& cfg) override;
    bool running() const override { return report_.has_value(); }
    std::optional<CheckOutcome> poll() override;

private:
    CheckReport check(const ExerciseConfig& cfg);
    CheckReport checked(StudentProgram& program, const ExerciseConfig& cfg);  // the built program's report
    const Exercise& exercise_;
    std::optional<CheckReport> report_;  // the finished check's, until polled
    // Made at the first check and kept: in a page the exercise's CPU
    // references and its solution drawn on this GPU stay the same.
    std::unique_ptr<ReferenceRenders> refs_;
    Pictures solution_;
};

bool PageCheck::start(const ExerciseConfig& cfg) {
    report_ = check(cfg);
    return true;
}

CheckReport PageCheck::check(const ExerciseConfig& cfg) {
    if (std::optional<std::string> missing = missing_student_file(cfg, exercise_))
        return unfinished_report(exercise_, *missing);
    // Loops guarded: a shader that never ends would hang the page (exercise/loop_guard.hpp).
    StudentProgram program(cfg.dir, exercise_.vertex_file, exercise_.fragment_file, /*guard_loops=*/true,
                           exercise_.interface);
    CheckReport report = checked(program, cfg);
    // Built other than written (no #version, ...), then names LightLab never
    // sets: as the desktop's check (app/exercise_command.cpp).
    report.warnings.insert(report.warnings.begin(), program.warnings().begin(), program.warnings().end());
    report.language = cfg.language;
    return report;
}

CheckReport PageCheck::checked(StudentProgram& program, const ExerciseConfig& cfg) {
    if (!program.ok()) return compile_failure_report(exercise_, program.log());
    StagePictures pictures = render_exercise_pictures(program, exercise_, cfg.dir, /*guard_loops=*/true, cfg.language);
    const auto& images = pictures.student.images;
    if (std::any_of(images.begin(), images.end(), [](const auto& p) { return shows_capped_loop(p.second); }))
        return unfinished_report(exercise_, "the shaders did not finish: a loop ran over " +
                                                std::to_string(kLoopGuardLimit) +
                                                " times for one pixel (an endless loop?), and was stopped");
    if (!refs_) refs_ = std::make_unique<ReferenceRenders>(exercise_);  // each scene drawn once, at its first use
    if (solution_.images.empty()) solution_ = render_exercise_solution(exercise_);  // the same every check
    CheckReport report = judge_exercise(exercise_, pictures.student, *refs_, solution_);
    report.warnings = std::move(pictures.warnings);
    return report;
}

std::optional<CheckOutcome> PageCheck::poll() {
    if (!report_) return std::nullopt;
    CheckOutcome outcome;
    outcome.report = std::exchange(report_, std::nullopt);
    return outcome;
}

}  // namespace

std::unique_ptr<BackgroundCheck> make_background_check(const Exercise& exercise) {
    return std::make_unique<PageCheck>(exercise);
}

}  // namespace lightlab
