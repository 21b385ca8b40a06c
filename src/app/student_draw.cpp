// The student's shaders drawn in a child process (see student_draw.hpp).
#include "app/student_draw.hpp"

#include "app/self_spawn.hpp"
#include "gpu/student_program.hpp"
#include "platform/egl_context.hpp"
#include "scene/atomic_file.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace lightlab {

namespace {

const char* draw_name(DrawWhat what) {
    return what == DrawWhat::Student ? "student" : what == DrawWhat::Solution ? "solution" : "both";
}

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

nlohmann::json messages_json(const std::vector<ShaderMessage>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const ShaderMessage& m : list) out.push_back({m.file, m.line, m.message});
    return out;
}

std::vector<ShaderMessage> messages_from(const nlohmann::json& list) {
    std::vector<ShaderMessage> out;
    for (const auto& m : list) out.push_back({m.at(0).get<std::string>(), m.at(1).get<int>(), m.at(2).get<std::string>()});
    return out;
}

}  // namespace

CLI::App* add_student_draw_command(CLI::App& app, StudentDrawArgs& args) {
    CLI::App* draw = app.add_subcommand(kStudentDrawSubcommand, "")->group("");  // hidden from --help
    draw->add_option("dir", args.dir)->required();
    draw->add_option("--exercise", args.exercise_path)->required();
    draw->add_option("--language", args.language);
    draw->add_option("--draw", args.what);
    return draw;
}

// Writes to stdout: 4 bytes of header length, the header (JSON: ok, the
// log, the warnings, the renderer, the pictures that follow as [kind,
// scene, "student" or "solution"], the kinds that could not be drawn and
// the scenes whose light the shaders cannot take, with why), then
// width * height * 3 bytes per picture in the header's order.
void run_student_draw(const StudentDrawArgs& args) {
    // The parent may be killed (a teacher's Ctrl+C): this child goes with it.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() == 1) _exit(5);
    ::signal(SIGPIPE, SIG_IGN);
    const int fd = STDOUT_FILENO;
    int code = 0;
    try {
        const Exercise exercise = load_exercise_file(args.exercise_path);
        const Language language = args.language == "hu" ? Language::Hungarian : Language::English;
        const bool student_too = args.what != "solution", solution_too = args.what != "student";
        HeadlessContext context;
        nlohmann::json pictures = nlohmann::json::array(), missing = nlohmann::json::object(),
                       inexpressible = nlohmann::json::object();
        std::vector<const Image*> images;
        std::optional<StudentProgram> program;
        StagePictures student;
        Pictures solution;
        bool ok = true;
        if (student_too) {
            program.emplace(args.dir, exercise.vertex_file, exercise.fragment_file, false, exercise.interface);
            ok = program->ok();
            if (ok) student = render_exercise_pictures(*program, exercise, args.dir, false, language);
        }
        if (ok && solution_too) solution = render_exercise_solution(exercise);
        for (const auto& [owner, set] : {std::pair<const char*, const Pictures*>{"student", &student.student},
                                         std::pair<const char*, const Pictures*>{"solution", &solution}})
            for (const auto& [key, image] : set->images) {
                pictures.push_back({picture_kind_name(key.first), key.second, owner});
                images.push_back(&image);
            }
        for (const auto& [kind, why] : student.student.missing) missing[picture_kind_name(kind)] = why;
        for (const auto& [scene, why] : student.student.inexpressible) inexpressible[std::to_string(scene)] = why;
        // Built other than written (no #version, ...), then names LightLab never sets.
        std::vector<ShaderMessage> warnings = program ? program->warnings() : std::vector<ShaderMessage>{};
        warnings.insert(warnings.end(), student.warnings.begin(), student.warnings.end());
        const std::string header = nlohmann::json{{"ok", ok},
                                                  {"log", messages_json(program ? program->log() : std::vector<ShaderMessage>{})},
                                                  {"warnings", messages_json(warnings)},
                                                  {"renderer", context.renderer()},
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

StudentDrawProcess::StudentDrawProcess(const Exercise& exercise, const std::string& exercise_path,
                                       const std::string& dir, Language language, DrawWhat what,
                                       double timeout_seconds)
    : exercise_(exercise), timeout_seconds_(timeout_seconds) {
    start_ = std::chrono::steady_clock::now();
    deadline_ = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(timeout_seconds));
    const SelfChild child = spawn_self({kStudentDrawSubcommand, dir, "--exercise", exercise_path, "--language",
                                        language == Language::Hungarian ? "hu" : "en", "--draw", draw_name(what)});
    if (child.pid < 0) throw std::runtime_error(std::string("cannot start the shader check: ") + std::strerror(child.error));
    pid_ = child.pid;
    fd_ = child.fd;
}

StudentDrawProcess::~StudentDrawProcess() {
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
        }
    }
}

bool StudentDrawProcess::read_available() {
    if (fd_ < 0) return false;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n > 0) {
            data_.append(buf, std::size_t(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && errno == EAGAIN) return true;
        ::close(fd_);  // end of file (or an error: as the end)
        fd_ = -1;
        return false;
    }
}

void wait_for(StudentDrawProcess& process) {
    while (!process.done() && !process.expired()) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(process.deadline() -
                                                                                std::chrono::steady_clock::now());
        pollfd p{process.fd(), POLLIN, 0};
        const int r = ::poll(&p, 1, int(std::clamp<long long>(left.count(), 1, 1000)));
        if (r > 0) process.read_available();
    }
}

StudentDrawing StudentDrawProcess::finish() {
    if (!done()) read_available();  // what came last
    const bool timed_out = !done();   // the child still holds its pipe: its time is up
    StudentDrawing out;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (timed_out) ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;

    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", timeout_seconds_);
    if (timed_out) {
        out.failure = std::string("the shaders did not finish within ") + seconds + " s (an endless loop?)";
        return out;
    }
    auto crashed = [&] {
        out.failure = WIFSIGNALED(status) ? "the shader check stopped on signal " + std::to_string(WTERMSIG(status))
                                          : "the shader check failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
        return out;
    };
    const std::string& data = data_;
    std::uint32_t size = 0;
    if (data.size() < sizeof size) return crashed();
    std::memcpy(&size, data.data(), sizeof size);
    if (data.size() < sizeof size + size) return crashed();
    const nlohmann::json header = nlohmann::json::parse(data.substr(sizeof size, size), nullptr, false);
    if (header.is_discarded()) return crashed();
    const Exercise& exercise = exercise_;
    try {
        out.ok = header.at("ok").get<bool>();
        out.log = messages_from(header.at("log"));
        out.warnings = messages_from(header.at("warnings"));
        out.renderer = header.at("renderer").get<std::string>();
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

CheckReport judge_drawing(const Exercise& exercise, const StudentDrawing& drawing, ReferenceRenders& refs,
                          const Pictures& solution) {
    CheckReport report = !drawing.finished ? unfinished_report(exercise, drawing.failure)
                         : !drawing.ok     ? compile_failure_report(exercise, drawing.log)
                                           : judge_exercise(exercise, drawing.student, refs, solution);
    report.warnings = drawing.warnings;
    return report;
}

std::vector<FailedStepImages> failed_step_images(const Exercise& exercise, const CheckReport& report,
                                                 const Pictures& student, ReferenceRenders& refs) {
    std::vector<FailedStepImages> out;
    for (std::size_t i = 0; i < report.steps.size(); ++i) {
        const StepResult& r = report.steps[i];
        if (!has_pictures(r)) continue;  // passed, or not judged: nothing to compare
        const PictureKind kind = picture_kind(exercise.steps[i]);
        for (std::size_t s : exercise.steps[i].scenes) {
            const Image* picture = student.find(kind, s);
            if (!picture) continue;
            const ReferenceImage& ref = refs.correct({kind, s});
            Image expected = ref.to_image();
            Image difference = difference_heat_map(*picture, expected, judged_pixels(ref));
            out.push_back({r.id, exercise.scenes[s].name, *picture, std::move(expected), std::move(difference)});
        }
    }
    return out;
}

StepPictures write_step_pictures(const FailedStepImages& images, const std::string& dir) {
    StepPictures p{images.step, images.scene, encode_png(images.student), encode_png(images.reference),
                   encode_png(images.difference)};
    const std::string base = (std::filesystem::path(dir) / (images.step + "-" + images.scene)).string();
    for (const auto& [png, suffix] : {std::pair{&p.student_png, "-student.png"}, std::pair{&p.reference_png, "-reference.png"},
                                      std::pair{&p.difference_png, "-difference.png"}}) {
        try {
            write_file_atomically(base + suffix, *png);
        } catch (const FileWriteError& e) {
            throw ImageError(base + suffix + ": cannot write: " + e.what());
        }
    }
    return p;
}

}  // namespace lightlab
