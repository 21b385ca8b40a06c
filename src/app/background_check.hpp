// `lightlab check DIR --json` in a child process, for the exercise window
// (app/exercise_window.cpp): the window goes on drawing while it runs,
// whatever the student's shaders do (an endless loop ends with the check's
// own time limit, never the window's). Also the two files' stamp that says
// a save happened.
#pragma once

#include "app/exercise_command.hpp"
#include "exercise/exercise.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <sys/types.h>

namespace lightlab {

class BackgroundCheck {
public:
    BackgroundCheck() = default;
    ~BackgroundCheck() { stop(); }
    BackgroundCheck(const BackgroundCheck&) = delete;
    BackgroundCheck& operator=(const BackgroundCheck&) = delete;

    // Starts a check of cfg.dir (this binary, --timeout 5), ending one still
    // running. False when the child could not be started.
    bool start(const ExerciseConfig& cfg);
    bool running() const { return pid_ > 0; }
    // Never blocks: nothing until the child has finished; then its report,
    // or a null json when it printed none.
    std::optional<nlohmann::json> poll();

private:
    void stop();
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string output_;
};

// The student's two files' modification times and sizes: a save changes it.
std::string student_files_stamp(const ExerciseConfig& cfg, const Exercise& exercise);

}  // namespace lightlab
