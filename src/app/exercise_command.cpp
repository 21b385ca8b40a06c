// The exercise commands (see exercise_command.hpp).
#include "app/exercise_command.hpp"

#include "app/cli.hpp"          // parse_size
#include "app/size_option.hpp"  // size_validator
#include "app/data_dir.hpp"
#include "exercise/judge.hpp"
#include "exercise/student_files.hpp"
#include "gpu/student_program.hpp"
#include "platform/egl_context.hpp"
#include "scene/geometry.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

namespace lightlab {

namespace {

namespace fs = std::filesystem;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

// --- The child: build the student's program and draw every scene ---

bool write_all(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= std::size_t(n);
    }
    return true;
}

// Writes: 4 bytes of header length, the header (JSON: ok, the log, the
// warnings, the pictures that follow as [kind, scene, "student" or
// "solution"], the kinds that could not be drawn and the scenes whose
// light the shaders cannot take, with why), then if ok
// width * height * 3 bytes per picture in the header's order: the student's
// stages (exercise/stage_pictures.hpp), then the exercise's solution drawn
// by the same GPU (exercise/judge.hpp says why).
[[noreturn]] void run_child(const Exercise& exercise, const std::string& dir, Language language, int fd) {
    int code = 0;
    try {
        HeadlessContext context;
        StudentProgram program(dir, exercise.vertex_file, exercise.fragment_file, false, exercise.interface);
        auto messages = [](const std::vector<ShaderMessage>& list) {
            nlohmann::json out = nlohmann::json::array();
            for (const ShaderMessage& m : list) out.push_back({m.file, m.line, m.message});
            return out;
        };
        nlohmann::json pictures = nlohmann::json::array(), missing = nlohmann::json::object(),
                       inexpressible = nlohmann::json::object();
        std::vector<const Image*> images;
        StagePictures student;
        Pictures solution;
        if (program.ok()) {
            student = render_exercise_pictures(program, exercise, dir, false, language);
            solution = render_exercise_solution(exercise);
            for (const auto& [owner, set] : {std::pair<const char*, const Pictures*>{"student", &student.student},
                                             std::pair<const char*, const Pictures*>{"solution", &solution}})
                for (const auto& [key, image] : set->images) {
                    pictures.push_back({picture_kind_name(key.first), key.second, owner});
                    images.push_back(&image);
                }
            for (const auto& [kind, why] : student.student.missing) missing[picture_kind_name(kind)] = why;
            for (const auto& [scene, why] : student.student.inexpressible) inexpressible[std::to_string(scene)] = why;
        }
        // Built other than written (no #version, ...), then names LightLab never sets.
        std::vector<ShaderMessage> warnings = program.warnings();
        warnings.insert(warnings.end(), student.warnings.begin(), student.warnings.end());
        const std::string header = nlohmann::json{{"ok", program.ok()},
                                                  {"log", messages(program.log())},
                                                  {"warnings", messages(warnings)},
                                                  {"pictures", pictures},
                                                  {"missing", missing},
                                                  {"inexpressible", inexpressible}}
                                       .dump();
        const std::uint32_t size = std::uint32_t(header.size());
        if (!write_all(fd, &size, sizeof size) || !write_all(fd, header.data(), header.size())) _exit(3);
        for (const Image* image : images)
            if (!write_all(fd, image->pixels.data(), image->pixels.size())) _exit(3);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lightlab: %s\n", e.what());
        code = 4;
    }
    ::close(fd);
    _exit(code);
}

struct ChildResult {
    bool finished = false;
    std::string failure;  // when not finished: why
    bool ok = false;
    std::vector<ShaderMessage> log, warnings;
    Pictures student;
    Pictures solution;  // the exercise's solution, same GPU; empty when it has none
};

// The parent's side: the references are made while the child draws.
ChildResult run_student_shaders(const Exercise& exercise, const std::string& dir, double timeout_seconds,
                                Language language, ReferenceRenders& refs) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::fflush(stdout);
    std::fflush(stderr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::close(fds[0]);
        ::signal(SIGPIPE, SIG_IGN);
        run_child(exercise, dir, language, fds[1]);
    }
    ::close(fds[1]);
    for (const PictureKey& key : pictures_needed(exercise)) refs.correct(key);

    // --- Read until the child closes the pipe, or the time is up ---
    std::string data;
    bool timed_out = false;
    const auto deadline = start + std::chrono::duration<double>(timeout_seconds);
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        int r = ::poll(&p, 1, int(std::min<long long>(left.count(), 1000)));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) continue;
        char buf[65536];
        ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        data.append(buf, std::size_t(n));
    }
    ::close(fds[0]);
    if (timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }

    ChildResult out;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", timeout_seconds);
    if (timed_out) {
        out.failure = std::string("the shaders did not finish within ") + seconds + " s (an endless loop?)";
        return out;
    }
    auto crashed = [&] {
        out.failure = WIFSIGNALED(status) ? "the shader check stopped on signal " + std::to_string(WTERMSIG(status))
                                          : "the shader check failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
        return out;
    };
    std::uint32_t size = 0;
    if (data.size() < sizeof size) return crashed();
    std::memcpy(&size, data.data(), sizeof size);
    if (data.size() < sizeof size + size) return crashed();
    nlohmann::json header = nlohmann::json::parse(data.substr(sizeof size, size), nullptr, false);
    if (header.is_discarded()) return crashed();
    try {
        out.ok = header.at("ok").get<bool>();
        for (const auto& m : header.at("log")) out.log.push_back({m[0].get<std::string>(), m[1].get<int>(), m[2].get<std::string>()});
        for (const auto& m : header.at("warnings"))
            out.warnings.push_back({m[0].get<std::string>(), m[1].get<int>(), m[2].get<std::string>()});
        for (const auto& [name, why] : header.at("missing").items()) {
            PictureKind kind;
            if (!picture_kind_from_name(name, kind)) return crashed();
            out.student.missing[kind] = why.get<std::string>();
        }
        for (const auto& [scene, why] : header.at("inexpressible").items()) {
            const std::size_t s = std::stoul(scene);
            if (s >= exercise.scenes.size()) return crashed();
            out.student.inexpressible[s] = why.get<std::string>();
        }
        std::size_t at = sizeof size + size;
        const std::size_t bytes = std::size_t(exercise.width) * exercise.height * 3;
        for (const auto& p : header.at("pictures")) {
            PictureKind kind;
            const std::size_t scene = p.at(1).get<std::size_t>();
            if (!picture_kind_from_name(p.at(0).get<std::string>(), kind) || scene >= exercise.scenes.size() ||
                data.size() < at + bytes)
                return crashed();
            Image image(exercise.width, exercise.height, 3);
            std::memcpy(image.pixels.data(), data.data() + at, bytes);
            at += bytes;
            (p.at(2).get<std::string>() == "solution" ? out.solution : out.student).images[{kind, scene}] = std::move(image);
        }
    } catch (const std::exception&) {  // a header that is not ours: as a crash
        return crashed();
    }
    out.finished = true;
    return out;
}

void write_step_images(const Exercise& exercise, const CheckReport& report, const Pictures& student,
                       ReferenceRenders& refs, const std::string& out_dir) {
    for (std::size_t i = 0; i < report.steps.size(); ++i) {
        const StepResult& r = report.steps[i];
        if (!has_pictures(r)) continue;  // passed, or not judged: nothing to compare
        const PictureKind kind = picture_kind(exercise.steps[i]);
        for (std::size_t s : exercise.steps[i].scenes) {
            const Image* picture = student.find(kind, s);
            if (!picture) continue;
            const ReferenceImage& ref = refs.correct({kind, s});
            const Image expected = ref.to_image();
            const std::string base = (fs::path(out_dir) / (r.id + "-" + exercise.scenes[s].name)).string();
            write_png(*picture, base + "-student.png");
            write_png(expected, base + "-reference.png");
            write_png(difference_heat_map(*picture, expected, judged_pixels(ref)), base + "-difference.png");
        }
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

    ReferenceRenders refs(exercise);
    ChildResult child = run_student_shaders(exercise, cfg.dir, cfg.timeout_seconds, cfg.language, refs);
    CheckReport report = !child.finished ? unfinished_report(exercise, child.failure)
                         : !child.ok     ? compile_failure_report(exercise, child.log)
                                         : judge_exercise(exercise, child.student, refs, child.solution);
    report.warnings = child.warnings;
    if (!cfg.out_dir.empty() && child.finished && child.ok)
        write_step_images(exercise, report, child.student, refs, cfg.out_dir);
    report.language = cfg.language;
    const std::string text =
        cfg.json ? report_json(exercise, report) + "\n"
                 : report_text(exercise, report, cfg.language) +
                       report_pictures_line(report, cfg.out_dir, cfg.language);
    std::fputs(text.c_str(), stdout);
    return report.passed() ? 0 : kExitFailed;
}

}  // namespace lightlab
