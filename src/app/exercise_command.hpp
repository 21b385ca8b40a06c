// `lightlab exercise new DIR` (the lab sheet's starting point) and
// `lightlab check DIR` (the exercise's checks, headless): the student's
// shaders run in a child process with a time limit, so an endless loop is
// reported, not waited for. docs/exercise.md; the checker is src/exercise/.
#pragma once

#include "app/exercise_files.hpp"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace lightlab {


struct ExerciseCommands {
    CLI::App* exercise = nullptr;      // `exercise DIR`: the window (its `new` subcommand below)
    CLI::App* exercise_new = nullptr;
    CLI::App* check = nullptr;
};

// Adds `exercise new DIR` and `check DIR` to `app`, parsing into `cfg`.
ExerciseCommands add_exercise_commands(CLI::App& app, ExerciseConfig& cfg);

// Write the skeleton into DIR (made if missing); refuses to overwrite.
// Returns the exit code: 0, or 2 with a message on stderr.
int run_exercise_new(const ExerciseConfig& cfg);

// Check DIR: 0 every step passes, 1 a step fails or the shaders do not
// build or finish, 2 bad input (no such folder, a missing file, a bad
// exercise file, an --out that cannot be written).
int run_check(const ExerciseConfig& cfg);

}  // namespace lightlab
