// The student's shaders drawn in a process of their own, with a time limit
// (`lightlab check` one folder, `lightlab grade` N at a time): LightLab
// started again by posix_spawn with the hidden subcommand
// kStudentDrawSubcommand, never a fork of the checker (whose threads and
// GL state a fork would copy half-way). The child builds the shaders and
// draws every picture the exercise judges (exercise/stage_pictures.hpp);
// the parent judges them against the CPU references, which it draws once
// however many children it runs. An endless loop stops its child only.
// The browser has no processes: the page checks in-process
// (app/background_check_web.cpp).
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "exercise/stage_pictures.hpp"
#include "exercise/student_files.hpp"
#include "grade/class_results.hpp"

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace lightlab {

inline constexpr const char* kStudentDrawSubcommand = "__draw-student";

// What the child draws: the student's pictures, the exercise's solution
// drawn by the same GPU (exercise/judge.hpp says why), or both.
enum class DrawWhat { Student, Solution, Both };

// What came back from one child.
struct StudentDrawing {
    bool finished = false;  // false: timed out or crashed (`failure` says which)
    std::string failure;
    bool ok = false;  // the student's shaders built (always true for a solution-only child)
    std::vector<ShaderMessage> log, warnings;
    Pictures student;
    Pictures solution;      // empty when not asked for, or the exercise has none
    std::string renderer;   // GL_RENDERER of the child's context
    double seconds = 0.0;   // from start to the end of its output
};

// The checklist of what a child drew: every step unfinished (timed out,
// crashed) or failed to build, else judged (judge_exercise) against `refs`
// and `solution` (the exercise's solution drawn by the same GPU); the
// child's warnings with it.
CheckReport judge_drawing(const Exercise& exercise, const StudentDrawing& drawing, ReferenceRenders& refs,
                          const Pictures& solution);

// The three pictures of each judged failed step in each of its scenes:
// what `lightlab check --out` writes and `lightlab grade`'s report shows.
struct FailedStepImages {
    std::string step, scene;  // ids
    Image student, reference, difference;
};
std::vector<FailedStepImages> failed_step_images(const Exercise& exercise, const CheckReport& report,
                                                 const Pictures& student, ReferenceRenders& refs);
// Writes them as DIR/STEP-SCENE-student.png, -reference.png and
// -difference.png (docs/exercise.md names them so), each whole or not at
// all; returns their PNG bytes (grade's report embeds them). Throws
// ImageError.
StepPictures write_step_pictures(const FailedStepImages& images, const std::string& dir);

// The hidden subcommand, parsed into `args`: `__draw-student DIR --exercise
// FILE --language en|hu --draw student|solution|both`.
struct StudentDrawArgs {
    std::string dir, exercise_path, language = "en", what = "both";
};
CLI::App* add_student_draw_command(CLI::App& app, StudentDrawArgs& args);
// The child's side: draws and writes the pictures to stdout, then exits.
[[noreturn]] void run_student_draw(const StudentDrawArgs& args);

// One child, started at once; its output read with read_available() when
// fd() is readable (poll), until it ends or its time is up.
class StudentDrawProcess {
public:
    // `exercise_path`: the file the child loads (the same as `exercise`).
    // Throws std::runtime_error when no process can be started.
    StudentDrawProcess(const Exercise& exercise, const std::string& exercise_path, const std::string& dir,
                       Language language, DrawWhat what, double timeout_seconds);
    ~StudentDrawProcess();  // a child still running is killed
    StudentDrawProcess(const StudentDrawProcess&) = delete;
    StudentDrawProcess& operator=(const StudentDrawProcess&) = delete;

    int fd() const { return fd_; }
    // Reads what the pipe holds without blocking; false once the child has
    // closed it (its output is complete).
    bool read_available();
    bool done() const { return fd_ < 0; }
    std::chrono::steady_clock::time_point deadline() const { return deadline_; }
    bool expired() const { return std::chrono::steady_clock::now() >= deadline_; }
    // Waits for the child (killed first when its time is up and it is not
    // done) and reads its output into a StudentDrawing.
    StudentDrawing finish();

private:
    const Exercise& exercise_;
    double timeout_seconds_;
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string data_;
    std::chrono::steady_clock::time_point start_, deadline_;
};

// One child from start to end, blocking; `meanwhile` runs while it draws
// (the references: `lightlab check` draws them at the same time).
template <class Meanwhile>
StudentDrawing draw_in_child(const Exercise& exercise, const std::string& exercise_path, const std::string& dir,
                             Language language, DrawWhat what, double timeout_seconds, Meanwhile&& meanwhile);

// Waits until `process`'s pipe is readable or its deadline passes, reading
// what comes; returns when it is done or expired.
void wait_for(StudentDrawProcess& process);

template <class Meanwhile>
StudentDrawing draw_in_child(const Exercise& exercise, const std::string& exercise_path, const std::string& dir,
                             Language language, DrawWhat what, double timeout_seconds, Meanwhile&& meanwhile) {
    StudentDrawProcess process(exercise, exercise_path, dir, language, what, timeout_seconds);
    meanwhile();
    wait_for(process);
    return process.finish();
}

}  // namespace lightlab
