// `lightlab exercise new DIR` (the lab sheet's starting point) and
// `lightlab check DIR` (the exercise's checks, headless): the student's
// shaders run in a child process with a time limit, so an endless loop is
// reported, not waited for. docs/exercise.md; the checker is src/exercise/.
#pragma once

#include "exercise/exercise.hpp"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace lightlab {

struct ExerciseConfig {
    std::string dir;            // the student's folder
    std::string exercise_path;  // empty: data_dir()/exercises/lights.json
    bool json = false;          // check: print the JSON object instead of the checklist
    std::string out_dir;        // check: per failed step, student | reference | difference PNGs here
    double timeout_seconds = 10.0;  // check: the child's limit for building and drawing
    Language language = Language::English;
    // `exercise DIR`, the window:
    int window_width = 1280, window_height = 800;
    int frames = 0;               // quit after N frames (scripts); 0: until closed
    std::string screenshot_path;  // the last frame as a PNG when the window quits
    bool timing = false;          // frame times as one JSON line on stdout at exit (make bench)
    bool vsync = true;
    bool auto_orbit = false;      // the camera turns by itself: every frame draws the three views again
};

struct ExerciseCommands {
    CLI::App* exercise = nullptr;      // `exercise DIR`: the window (its `new` subcommand below)
    CLI::App* exercise_new = nullptr;
    CLI::App* check = nullptr;
};

// Adds `exercise new DIR` and `check DIR` to `app`, parsing into `cfg`.
ExerciseCommands add_exercise_commands(CLI::App& app, ExerciseConfig& cfg);

std::string default_exercise_path();  // data_dir()/exercises/lights.json

// cfg.exercise_path (or the default) loaded; nothing after its one-line
// message on stderr.
std::optional<Exercise> load_exercise(const ExerciseConfig& cfg);
// Why cfg.dir cannot be checked (not a folder, a file missing); nothing when it can.
std::optional<std::string> missing_student_file(const ExerciseConfig& cfg, const Exercise& exercise);

// Write the skeleton into DIR (made if missing); refuses to overwrite.
// Returns the exit code: 0, or 2 with a message on stderr.
int run_exercise_new(const ExerciseConfig& cfg);

// Check DIR: 0 every step passes, 1 a step fails or the shaders do not
// build or finish, 2 bad input (no such folder, a missing file, a bad
// exercise file, an --out that cannot be written).
int run_check(const ExerciseConfig& cfg);

}  // namespace lightlab
