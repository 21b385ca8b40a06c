// The exercise commands (see exercise_command.hpp).
#include "app/exercise_command.hpp"

#include "app/cli.hpp"          // parse_size
#include "app/size_option.hpp"  // size_validator
#include "app/data_dir.hpp"
#include "app/student_draw.hpp"
#include "exercise/judge.hpp"
#include "grade/class_outputs.hpp"
#include "grade/submissions.hpp"
#include "scene/atomic_file.hpp"
#include "exercise/student_files.hpp"
#include "scene/geometry.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>


#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

namespace lightlab {

namespace {

namespace fs = std::filesystem;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

void write_step_images(const Exercise& exercise, const CheckReport& report, const Pictures& student,
                       ReferenceRenders& refs, const std::string& out_dir) {
    for (const FailedStepImages& f : failed_step_images(exercise, report, student, refs)) write_step_pictures(f, out_dir);
}

// One folder as a class of one (grade/class_results.hpp): the folder's
// name, its two files with their SHA-256, the checklist and its score.
StudentResult folder_result(const ExerciseConfig& cfg, const Exercise& exercise, const CheckReport& report) {
    StudentResult r;
    std::error_code ec;
    const fs::path dir = fs::weakly_canonical(cfg.dir, ec);
    r.name = (ec ? fs::path(cfg.dir) : dir).filename().string();
    r.folder = cfg.dir;
    r.graded = true;
    for (const std::string& file : {exercise.vertex_file, exercise.fragment_file}) {
        const ShaderFile f = read_shader_file(cfg.dir, file);
        r.files.push_back({file, sha256_hex(f.text)});
    }
    r.report = report;
    return r;
}

// --gradescope, --junit: each written whole or not at all; false (with the
// one-line reason on stderr) when one cannot be.
bool write_autograder_files(const ExerciseConfig& cfg, const Exercise& exercise, const CheckReport& report) {
    const StudentResult student = folder_result(cfg, exercise, report);
    try {
        if (!cfg.gradescope_path.empty()) write_file_atomically(cfg.gradescope_path, gradescope_json(exercise, student));
        if (!cfg.junit_path.empty()) write_file_atomically(cfg.junit_path, junit_xml(exercise, student));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return false;
    }
    return true;
}

// The same for a folder that could not be checked (a file missing): score 0, the reason.
void write_not_graded_files(const ExerciseConfig& cfg, const Exercise& exercise, const std::string& problem) {
    StudentResult r;
    r.name = fs::path(cfg.dir).filename().string();
    r.folder = cfg.dir;
    r.problem = problem;
    try {
        if (!cfg.gradescope_path.empty()) write_file_atomically(cfg.gradescope_path, gradescope_json(exercise, r));
        if (!cfg.junit_path.empty()) write_file_atomically(cfg.junit_path, junit_xml(exercise, r));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
    }
}

}  // namespace

ExerciseCommands add_exercise_commands(CLI::App& app, ExerciseConfig& cfg) {
    ExerciseCommands c;
    c.exercise = app.add_subcommand(
        "exercise", "The lab as an exercise: `exercise DIR` opens the window on the student's shaders in DIR, "
                    "`exercise new DIR` writes the starting point");
    c.exercise_new = c.exercise->add_subcommand(
        "new", "Write the sheet's starting point (lights.vert, lights.frag) into DIR; never overwrites");
    c.exercise_new->add_option("dir", cfg.dir, "The student's folder")->required();
    c.exercise->add_option("dir", cfg.dir, "The student's folder (lights.vert, lights.frag)");
    c.exercise->add_option_function<std::string>(
                  "--window-size",
                  [&cfg](const std::string& v) { std::tie(cfg.window_width, cfg.window_height) = parse_size(v); },
                  "Window size WxH (default 1280x800)")
        ->check(size_validator());
    c.exercise->add_option("--frames", cfg.frames, "Quit after N frames (for scripts)")->check(CLI::Range(1, 100000000));
    c.exercise->add_option("--screenshot", cfg.screenshot_path, "Write the last frame as a PNG when the window quits");
    c.exercise->add_flag("--timing", cfg.timing, "Print frame times as one JSON line on stdout at exit");
    c.exercise->add_flag_callback("--no-vsync", [&cfg] { cfg.vsync = false; }, "Start with vsync off");
    c.exercise->add_flag("--auto-orbit", cfg.auto_orbit,
                         "Turn the camera about its target by itself (every frame draws the three views again)");
    c.exercise->add_flag("--editor", cfg.editor,
                         "Edit the two shaders in the window, under the views (Ctrl+S saves and checks)");
    c.exercise->add_option("--exercise", cfg.exercise_path, "The exercise file (default: exercises/lights.json)")
        ->check(CLI::ExistingFile);
    c.exercise->require_subcommand(0, 1);

    c.check = app.add_subcommand("check", "Check the exercise's shaders in DIR headless; exit 0 when every step passes");
    c.check->add_option("dir", cfg.dir, "The student's folder (lights.vert, lights.frag)")->required();
    c.check->add_flag("--json", cfg.json, "Print one JSON object (docs/exercise.md) instead of the checklist");
    c.check->add_option("--out", cfg.out_dir, "Write student, reference and difference PNGs of each failed step here");
    c.check->add_option("--gradescope", cfg.gradescope_path,
                        "Also write Gradescope's autograder results.json (score, tests) to this file");
    c.check->add_option("--junit", cfg.junit_path, "Also write the steps as JUnit XML (GitLab and other CI) to this file");
    c.check->add_option("--timeout", cfg.timeout_seconds, "Seconds the shaders may take to build and draw (default 10)")
        ->check(CLI::Range(0.1, 600.0));
    c.check->add_option("--exercise", cfg.exercise_path, "The exercise file (default: exercises/lights.json)")
        ->check(CLI::ExistingFile);
    for (CLI::App* sub : {c.check, c.exercise})
        sub->add_option_function<std::string>(
               "--language", [&cfg](const std::string& v) { cfg.language = v == "hu" ? Language::Hungarian : Language::English; },
               "en or hu: the checklist's and the window's texts, and the JSON's messages, titles and hints")
            ->check(CLI::IsMember({"en", "hu"}));
    return c;
}

int run_exercise_new(const ExerciseConfig& cfg) {
    std::optional<Exercise> loaded = load_exercise(cfg);
    if (!loaded) return kExitBadInput;
    const StarterFiles files = write_starter_files(cfg, *loaded);  // app/exercise_files.cpp
    if (!files.error.empty()) {
        std::fprintf(stderr, "%s\n", files.error.c_str());
        return kExitBadInput;
    }
    for (const std::string& path : files.written) std::printf("%s\n", path.c_str());
    return 0;
}

int run_check(const ExerciseConfig& cfg) {
    std::optional<Exercise> loaded = load_exercise(cfg);
    if (!loaded) return kExitBadInput;
    const Exercise& exercise = *loaded;
    if (std::optional<std::string> missing = missing_student_file(cfg, exercise)) {
        std::fprintf(stderr, "%s\n", missing->c_str());
        // An autograder shows the reason with a score of 0, not a crash.
        write_not_graded_files(cfg, exercise, *missing);
        return kExitBadInput;
    }
    std::error_code ec;
    if (!cfg.out_dir.empty()) {
        fs::create_directories(cfg.out_dir, ec);
        if (!fs::is_directory(cfg.out_dir, ec)) {
            std::fprintf(stderr, "%s: cannot make the folder\n", cfg.out_dir.c_str());
            return kExitBadInput;
        }
    }

    // The references are drawn while the child draws the student's pictures.
    ReferenceRenders refs(exercise);
    const std::string exercise_path = cfg.exercise_path.empty() ? default_exercise_path() : cfg.exercise_path;
    const StudentDrawing child =
        draw_in_child(exercise, exercise_path, cfg.dir, cfg.language, DrawWhat::Both, cfg.timeout_seconds, [&] {
            for (const PictureKey& key : pictures_needed(exercise)) refs.correct(key);
        });
    CheckReport report = judge_drawing(exercise, child, refs, child.solution);
    if (!cfg.out_dir.empty() && child.finished && child.ok)
        write_step_images(exercise, report, child.student, refs, cfg.out_dir);
    report.language = cfg.language;
    if (!cfg.gradescope_path.empty() || !cfg.junit_path.empty()) {
        if (!write_autograder_files(cfg, exercise, report)) return kExitBadInput;
    }
    const std::string text =
        cfg.json ? report_json(exercise, report) + "\n"
                 : report_text(exercise, report, cfg.language) +
                       report_pictures_line(report, cfg.out_dir, cfg.language);
    std::fputs(text.c_str(), stdout);
    return report.passed() ? 0 : kExitFailed;
}

}  // namespace lightlab
