// `lightlab grade` (see grade_command.hpp).
#include "app/grade_command.hpp"

#include "app/data_dir.hpp"
#include "app/exercise_files.hpp"
#include "app/student_draw.hpp"
#include "grade/class_outputs.hpp"
#include "grade/class_results.hpp"
#include "grade/submissions.hpp"
#include "scene/atomic_file.hpp"

#include <CLI/CLI.hpp>

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <thread>

namespace lightlab {

namespace {

namespace fs = std::filesystem;
constexpr int kExitNotAllGraded = 1;
constexpr int kExitBadInput = 2;

// The folders of DIR that grade makes and makes again on every run.
constexpr const char* kShadersFolder = "shaders";    // each student's two files, as checked
constexpr const char* kPicturesFolder = "pictures";  // the failed steps' pictures
constexpr const char* kOutputs[] = {"grades.csv", "moodle_worksheet.csv", "report.html", "junit.xml", "results.json"};
// Marks DIR as grade's: a later run may make its folders and files again.
constexpr const char* kMarker = ".lightlab-grade";

// Whether `inner` is `outer` or inside it (both made absolute, lexically).
bool inside(const fs::path& inner, const fs::path& outer) {
    const fs::path a = fs::weakly_canonical(inner), b = fs::weakly_canonical(outer);
    auto [end, ignored] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
    return end == b.end();
}

// DIR is made, or is empty, or holds an earlier run of grade (its marker
// file says so, even of a run that was stopped): only then are its own folders made again, so that
// no teacher's file is ever removed. The reason otherwise.
std::string prepare_out_dir(const GradeConfig& cfg) {
    std::error_code ec;
    const fs::path out(cfg.out_dir);
    if (fs::exists(cfg.submissions, ec) && fs::is_directory(cfg.submissions, ec) && inside(out, cfg.submissions))
        return cfg.out_dir + ": inside SUBMISSIONS (" + cfg.submissions + "); choose a folder outside it";
    if (fs::exists(out, ec) && !fs::is_directory(out, ec)) return cfg.out_dir + ": not a folder";
    if (fs::is_directory(out, ec) && !fs::is_empty(out, ec)) {
        if (!fs::is_regular_file(out / kMarker, ec))
            return cfg.out_dir + ": not empty and not an earlier `lightlab grade` output; choose an empty or new folder";
        for (const char* folder : {kShadersFolder, kPicturesFolder}) fs::remove_all(out / folder, ec);
        for (const char* file : kOutputs) fs::remove(out / file, ec);
    }
    fs::create_directories(out, ec);
    try {
        write_file_atomically((out / kMarker).string(), "made by lightlab grade: its outputs are made again on every run\n");
    } catch (const std::exception& e) {
        return cfg.out_dir + ": cannot make the folder (" + e.what() + ")";
    }
    fs::create_directories(out / kShadersFolder, ec);
    fs::create_directories(out / kPicturesFolder, ec);
    if (!fs::is_directory(out / kShadersFolder, ec) || !fs::is_directory(out / kPicturesFolder, ec))
        return cfg.out_dir + ": cannot make the folder";
    return {};
}

// A submission as a row that is not graded (yet): who, what was refused,
// the files, and why it cannot be graded when it cannot.
StudentResult not_graded(const Submission& submission) {
    StudentResult r;
    r.name = submission.name;
    r.id = submission.id;
    r.folder = submission.folder;
    r.notes = submission.notes;
    r.files = submission.files;
    r.problem = submission.problem;
    return r;
}

// A student's result from the checklist of their drawing; the failed
// steps' pictures in memory (the report embeds them) and under
// DIR/pictures/<the student's shaders folder>/.
StudentResult grade_one(const Exercise& exercise, const Submission& submission, const StudentDrawing& drawing,
                        ReferenceRenders& refs, const Pictures& solution, const GradeConfig& cfg) {
    StudentResult r = not_graded(submission);
    r.graded = true;
    r.report = judge_drawing(exercise, drawing, refs, solution);
    r.report.language = cfg.language;
    r.seconds = drawing.seconds;
    if (drawing.finished && drawing.ok) {
        const fs::path folder = fs::path(cfg.out_dir) / kPicturesFolder / fs::path(submission.dir).filename();
        std::error_code ec;
        fs::create_directories(folder, ec);
        for (const FailedStepImages& f : failed_step_images(exercise, r.report, drawing.student, refs))
            r.pictures.push_back(write_step_pictures(f, folder.string()));
    }
    return r;
}

// The children, `jobs` at a time: each finished one is judged at once (the
// references it needs drawn then, once for the whole run) while the
// others draw.
void check_all(const Exercise& exercise, const std::string& exercise_path, const ClassSubmissions& subs,
               const GradeConfig& cfg, int jobs, ReferenceRenders& refs, const Pictures& solution,
               std::vector<StudentResult>& results, std::string& renderer) {
    struct Running {
        std::size_t index;
        std::unique_ptr<StudentDrawProcess> process;
    };
    std::deque<std::size_t> queue;
    for (std::size_t i = 0; i < subs.students.size(); ++i)
        if (subs.students[i].dir.empty()) results[i] = not_graded(subs.students[i]);
        else queue.push_back(i);
    std::vector<Running> running;
    while (!queue.empty() || !running.empty()) {
        while (!queue.empty() && int(running.size()) < jobs) {
            const std::size_t i = queue.front();
            queue.pop_front();
            try {
                running.push_back({i, std::make_unique<StudentDrawProcess>(exercise, exercise_path, subs.students[i].dir,
                                                                           cfg.language, DrawWhat::Student,
                                                                           cfg.timeout_seconds)});
            } catch (const std::exception& e) {
                results[i] = not_graded(subs.students[i]);
                results[i].problem = e.what();
            }
        }
        // --- Wait for output or the nearest deadline ---
        std::vector<pollfd> fds;
        auto nearest = std::chrono::steady_clock::time_point::max();
        for (const Running& r : running) {
            fds.push_back({r.process->fd(), POLLIN, 0});
            nearest = std::min(nearest, r.process->deadline());
        }
        if (!fds.empty()) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(nearest - std::chrono::steady_clock::now());
            ::poll(fds.data(), fds.size(), int(std::clamp<long long>(left.count(), 1, 1000)));
        }
        // --- Judge the children that are done or out of time ---
        for (auto it = running.begin(); it != running.end();) {
            it->process->read_available();
            if (!it->process->done() && !it->process->expired()) {
                ++it;
                continue;
            }
            const StudentDrawing drawing = it->process->finish();
            if (renderer.empty()) renderer = drawing.renderer;
            results[it->index] = grade_one(exercise, subs.students[it->index], drawing, refs, solution, cfg);
            it = running.erase(it);
        }
    }
}

void print_summary(const Exercise& exercise, const ClassResults& c, const GradeConfig& cfg) {
    int graded = 0;
    for (const StudentResult& s : c.students) {
        const std::string who = s.id.empty() ? s.name : s.name + " (" + s.id + ")";
        if (s.graded) {
            ++graded;
            std::printf("%s: %g/%g\n", who.c_str(), student_score(exercise, s), max_score(exercise));
        } else {
            std::printf("%s: not graded: %s\n", who.c_str(), s.problem.c_str());
        }
    }
    std::printf("graded %d of %zu submissions in %.1f s (%d at a time); %s\n", graded, c.students.size(), c.seconds,
                c.jobs, (fs::path(cfg.out_dir) / "report.html").string().c_str());
}

}  // namespace

CLI::App* add_grade_command(CLI::App& app, GradeConfig& cfg) {
    CLI::App* grade = app.add_subcommand(
        "grade", "Grade a class: SUBMISSIONS (a folder of students' folders, or Moodle's zip) into DIR's grades.csv, "
                 "report.html, junit.xml and results.json (docs/grading.md)");
    grade->add_option("submissions", cfg.submissions, "A folder with one folder per student, or a .zip of it")->required();
    grade->add_option("--out", cfg.out_dir, "The folder for the outputs (new, empty, or an earlier grade's)")->required();
    grade->add_option("--jobs", cfg.jobs, "Students checked at once (default: the machine's cores)")->check(CLI::Range(1, 256));
    grade->add_option("--timeout", cfg.timeout_seconds, "Seconds one student's shaders may take (default 10)")
        ->check(CLI::Range(0.1, 600.0));
    grade->add_option("--exercise", cfg.exercise_path, "The exercise file, with its points (default: exercises/lights.json)")
        ->check(CLI::ExistingFile);
    grade->add_option_function<std::string>(
             "--language", [&cfg](const std::string& v) { cfg.language = v == "hu" ? Language::Hungarian : Language::English; },
             "en or hu: the report's and the outputs' texts")
        ->check(CLI::IsMember({"en", "hu"}));
    return grade;
}

int run_grade(const GradeConfig& cfg) {
    const auto start = std::chrono::steady_clock::now();
    ExerciseConfig exercise_cfg;
    exercise_cfg.exercise_path = cfg.exercise_path;
    const std::optional<Exercise> loaded = load_exercise(exercise_cfg);
    if (!loaded) return kExitBadInput;
    const Exercise& exercise = *loaded;
    const std::string exercise_path = cfg.exercise_path.empty() ? default_exercise_path() : cfg.exercise_path;
    std::error_code ec;
    if (!fs::exists(cfg.submissions, ec)) {
        std::fprintf(stderr, "%s: no such file or folder\n", cfg.submissions.c_str());
        return kExitBadInput;
    }
    if (const std::string problem = prepare_out_dir(cfg); !problem.empty()) {
        std::fprintf(stderr, "%s\n", problem.c_str());
        return kExitBadInput;
    }

    // --- The submissions, each student's two files under DIR/shaders/ ---
    ClassSubmissions subs;
    try {
        subs = collect_submissions(cfg.submissions, (fs::path(cfg.out_dir) / kShadersFolder).string(),
                                   exercise.vertex_file, exercise.fragment_file);
    } catch (const SubmissionError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    }
    for (const std::string& note : subs.notes) std::fprintf(stderr, "%s\n", note.c_str());

    // --- The solution on this GPU, once, while the references are drawn ---
    ReferenceRenders refs(exercise);
    Pictures solution;
    std::string renderer;
    if (!exercise.solution_dir.empty()) {
        StudentDrawing drawn = draw_in_child(exercise, exercise_path, exercise.solution_dir, cfg.language,
                                             DrawWhat::Solution, std::max(cfg.timeout_seconds, 30.0), [&] {
                                                 for (const PictureKey& key : pictures_needed(exercise)) refs.correct(key);
                                             });
        if (!drawn.finished)
            std::fprintf(stderr, "%s: the solution in %s could not be drawn (%s); judged against the CPU reference only\n",
                         exercise.path.c_str(), exercise.solution_dir.c_str(), drawn.failure.c_str());
        solution = std::move(drawn.solution);
        renderer = drawn.renderer;
    }

    // --- Every student, N at a time ---
    const int jobs = cfg.jobs > 0 ? cfg.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
    ClassResults results;
    results.students.resize(subs.students.size());
    check_all(exercise, exercise_path, subs, cfg, jobs, refs, solution, results.students, renderer);

    results.exercise_id = exercise.name;
    results.exercise_file = exercise_path;
    results.lightlab_version = LIGHTLAB_VERSION;
    results.gl_renderer = renderer;
    results.submissions = cfg.submissions;
    results.language = cfg.language;
    results.identical = identical_groups(subs.students);
    results.notes = subs.notes;
    results.jobs = jobs;
    results.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // --- The outputs, each written whole or not at all ---
    try {
        const fs::path out(cfg.out_dir);
        write_file_atomically((out / "grades.csv").string(), grades_csv(exercise, results));
        write_file_atomically((out / "moodle_worksheet.csv").string(), moodle_worksheet_csv(exercise, results));
        write_file_atomically((out / "junit.xml").string(), junit_xml(exercise, results));
        write_file_atomically((out / "report.html").string(), report_html(exercise, results));
        write_file_atomically((out / "results.json").string(), results_json(exercise, results));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    }
    print_summary(exercise, results, cfg);
    const bool all = std::all_of(results.students.begin(), results.students.end(),
                                 [](const StudentResult& s) { return s.graded; });
    return all ? 0 : kExitNotAllGraded;
}

}  // namespace lightlab
