// `lightlab exercise DIR`: the window in exercise mode. The student's
// shaders beside the CPU reference and their difference as a heat map, on
// the exercise's scenes (the sheet's textured plane first), with the camera
// (drag) and the light (panel) to move; the checklist of every step, run
// again after each save of the two files by `lightlab check` in a child
// process (a shader that never finishes cannot freeze the window; the last
// good program stays); a click on a cross shows the pixel where that step
// differs most, the reference's probe numbers there and the student's colour.
// See also app/exercise_command.hpp (the commands), docs/exercise.md.
#pragma once

#include "app/exercise_command.hpp"

namespace lightlab {

// Returns the exit code (0, or 2 for a folder without the two files or a
// bad exercise file).
int run_exercise_window(const ExerciseConfig& cfg);
// The same with the exercise already read (the page's, which falls back to
// the lab's when a course's file is refused: web/web_main.cpp).
int run_exercise_window(const ExerciseConfig& cfg, const Exercise& exercise);

}  // namespace lightlab
