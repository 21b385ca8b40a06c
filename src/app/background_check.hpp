// The exercise window's check of the student's files (app/exercise_window),
// started at each save and polled every frame, so the window goes on drawing
// while it runs. One interface, one implementation per build:
//   - the desktop's (app/background_check.cpp): `lightlab check DIR --json`
//     in a child process, whatever the student's shaders do (an endless
//     loop ends with the check's own time limit, never the window's); its
//     JSON read into a CheckReport once, when the child ends;
//   - the page's (app/background_check_web.cpp, docs/web.md): a browser runs
//     no processes, so the check runs in the window's GL context when
//     started, and its CheckReport is there at the next poll().
#pragma once

#include "app/exercise_files.hpp"
#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"

#include <memory>
#include <optional>
#include <string>

namespace lightlab {

// A finished check: its report, or why there is none.
struct CheckOutcome {
    std::optional<CheckReport> report;
    std::string error;  // one line, when there is no report
};

class BackgroundCheck {
public:
    virtual ~BackgroundCheck() = default;
    // Starts a check of cfg.dir, ending one still running. False when it
    // could not be started.
    virtual bool start(const ExerciseConfig& cfg) = 0;
    virtual bool running() const = 0;
    // Never blocks: nothing until the check has finished; then its outcome, once.
    virtual std::optional<CheckOutcome> poll() = 0;
};

// This build's check, of the student's files against `exercise` (which
// must outlive it).
std::unique_ptr<BackgroundCheck> make_background_check(const Exercise& exercise);

}  // namespace lightlab
