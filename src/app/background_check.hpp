// `lightlab check DIR --json` in a child process, for the exercise window
// (app/exercise_window.cpp): the window goes on drawing while it runs,
// whatever the student's shaders do (an endless loop ends with the check's
// own time limit, never the window's).
// In a browser (docs/web.md) there are no processes: the same check runs
// in the page, in the window's GL context, when started
// (app/background_check_web.cpp); its report is there at the next poll().
#pragma once

#include "app/exercise_files.hpp"
#include "exercise/exercise.hpp"
#ifdef __EMSCRIPTEN__
#include "exercise/judge.hpp"
#endif
#include "scene/image.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace lightlab {

class BackgroundCheck {
public:
    BackgroundCheck() = default;
    ~BackgroundCheck() { stop(); }
    BackgroundCheck(const BackgroundCheck&) = delete;
    BackgroundCheck& operator=(const BackgroundCheck&) = delete;

    // Starts a check of cfg.dir (this binary, --timeout 5), ending one still
    // running. False when the child could not be started (in a browser:
    // when the exercise file cannot be read).
    bool start(const ExerciseConfig& cfg);
#ifdef __EMSCRIPTEN__
    bool running() const { return report_.has_value(); }
#else
    bool running() const { return pid_ > 0; }
#endif
    // Never blocks: nothing until the child has finished; then its report,
    // or a null json when it printed none.
    std::optional<nlohmann::json> poll();

private:
    void stop();
#ifdef __EMSCRIPTEN__
    std::optional<nlohmann::json> report_;  // the finished check's, until polled
    // Made at the first check and kept: in a page the exercise file, its
    // CPU references and its solution drawn on this GPU stay the same.
    std::unique_ptr<Exercise> exercise_;
    std::unique_ptr<ReferenceRenders> refs_;  // of *exercise_
    std::vector<Image> solution_;
#else
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string output_;
#endif
};

}  // namespace lightlab
