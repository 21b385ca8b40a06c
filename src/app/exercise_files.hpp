// The exercise's files as the commands and the exercise window use them
// (app/exercise_command, app/exercise_window; in a browser too, where
// there is no command line: web/web_main.cpp): the configuration, the
// exercise file, the student's folder and its two shader files.
#pragma once

#include "exercise/exercise.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

struct ExerciseConfig {
    std::string dir;            // the student's folder
    std::string exercise_path;  // empty: data_dir()/exercises/lights.json
    bool json = false;          // check: print the JSON object instead of the checklist
    std::string out_dir;        // check: per failed step, student | reference | difference PNGs here
    double timeout_seconds = 10.0;  // check: the child's limit for building and drawing
    std::string gradescope_path;    // check: Gradescope's results.json here (docs/grading.md)
    std::string junit_path;         // check: the JUnit XML of the steps here
    Language language = Language::English;
    // `exercise DIR`, the window:
    int window_width = 1280, window_height = 800;
    int frames = 0;               // quit after N frames (scripts); 0: until closed
    std::string screenshot_path;  // the last frame as a PNG when the window quits
    bool timing = false;          // frame times as one JSON line on stdout at exit (make bench)
    bool vsync = true;
    bool auto_orbit = false;      // the camera turns by itself: every frame draws the three views again
    bool editor = false;          // --editor: the shader editor under the views (always in a browser)
};

std::string default_exercise_path();  // data_dir()/exercises/lights.json

// cfg.exercise_path (or the default) loaded; nothing after its one-line
// message on stderr.
std::optional<Exercise> load_exercise(const ExerciseConfig& cfg);
// Why cfg.dir cannot be checked (not a folder, a file missing); nothing when it can.
std::optional<std::string> missing_student_file(const ExerciseConfig& cfg, const Exercise& exercise);

// The lab sheet's starting point (exercise/student_files: the skeleton
// shaders) written into cfg.dir, made if missing; never over an existing
// file. The paths written, or the one-line reason nothing was.
struct StarterFiles {
    std::vector<std::string> written;
    std::string error;
};
StarterFiles write_starter_files(const ExerciseConfig& cfg, const Exercise& exercise);

// The student's two files' modification times and sizes: a save changes it.
std::string student_files_stamp(const ExerciseConfig& cfg, const Exercise& exercise);

}  // namespace lightlab
