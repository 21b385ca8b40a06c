// The importer process (see importer_process.hpp): the parent starts it
// and reads its messages; the child sets its limits and sends its result.
// Messages on the pipe: 'P' + float (progress), 'R' + u64 size + result,
// 'E' + u64 size + error text.
#include "scene/importer_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>
#include <sstream>
#include <vector>

extern char** environ;

namespace lightlab {

namespace {

// --- The wire format ---------------------------------------------------------

class Writer {
public:
    template <typename T>
    void pod(const T& v) {
        const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
        bytes.insert(bytes.end(), b, b + sizeof v);
    }
    template <typename T>
    void array(const std::vector<T>& v) {
        pod(std::uint64_t(v.size()));
        if (v.empty()) return;
        const auto* b = reinterpret_cast<const std::uint8_t*>(v.data());
        bytes.insert(bytes.end(), b, b + v.size() * sizeof(T));
    }
    void text(const std::string& s) { array(std::vector<char>(s.begin(), s.end())); }
    std::vector<std::uint8_t> bytes;
};

class Reader {
public:
    explicit Reader(const std::vector<std::uint8_t>& b) : b_(b) {}
    template <typename T>
    T pod() {
        T v;
        take(&v, sizeof v);
        return v;
    }
    template <typename T>
    std::vector<T> array() {
        auto n = pod<std::uint64_t>();
        if (n > (b_.size() - at_) / sizeof(T)) throw GeometryError("importer result is malformed");
        std::vector<T> v(n);
        take(v.data(), n * sizeof(T));
        return v;
    }
    std::string text() {
        auto v = array<char>();
        return {v.begin(), v.end()};
    }

private:
    void take(void* dst, std::size_t n) {
        if (n == 0) return;  // dst may be an empty vector's null data()
        if (n > b_.size() - at_) throw GeometryError("importer result is malformed");
        std::memcpy(dst, b_.data() + at_, n);
        at_ += n;
    }
    const std::vector<std::uint8_t>& b_;
    std::size_t at_ = 0;
};

bool write_all(int fd, const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        p += w, n -= std::size_t(w);
    }
    return true;
}

void send(int fd, char tag, const std::vector<std::uint8_t>& payload) {
    std::uint64_t n = payload.size();
    write_all(fd, &tag, 1) && write_all(fd, &n, sizeof n) && write_all(fd, payload.data(), payload.size());
}

std::vector<std::uint8_t> result_bytes(const ImportedModel& im) {
    Writer w;
    w.pod(std::uint64_t(im.geometry.parts.size()));
    for (const Part& p : im.geometry.parts) {
        w.array(p.mesh.vertices);
        w.array(p.mesh.indices);
        w.pod(p.material);
        w.text(p.texture);
        for (const std::string* map : {&p.maps.diffuse, &p.maps.specular, &p.maps.emission, &p.maps.normal})
            w.text(*map);
    }
    w.pod(std::uint64_t(im.geometry.warnings.size()));
    for (const std::string& line : im.geometry.warnings) w.text(line);
    w.array(im.had_normals);
    w.pod(std::uint64_t(im.points_or_lines));
    return w.bytes;
}

ImportedModel read_result(const std::vector<std::uint8_t>& result) {
    Reader r(result);
    ImportedModel im;
    auto parts = r.pod<std::uint64_t>();
    if (parts > kMaxModelMeshes) throw GeometryError("importer result is malformed");
    for (std::uint64_t i = 0; i < parts; ++i) {
        Part p;
        p.mesh.vertices = r.array<Vertex>();
        p.mesh.indices = r.array<std::uint32_t>();
        p.material = r.pod<Material>();
        p.texture = r.text();
        for (std::string* map : {&p.maps.diffuse, &p.maps.specular, &p.maps.emission, &p.maps.normal})
            *map = r.text();
        im.geometry.parts.push_back(std::move(p));
    }
    auto lines = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < lines && i < 1000; ++i) im.geometry.warnings.push_back(r.text());
    im.had_normals = r.array<std::uint8_t>();
    im.points_or_lines = std::size_t(r.pod<std::uint64_t>());
    if (im.had_normals.size() != im.geometry.parts.size()) throw GeometryError("importer result is malformed");
    return im;
}

// --- The child's limits ------------------------------------------------------

// The importer process's memory ceiling: what it holds now plus
// kImporterMemoryBytes. A file whose header makes assimp reserve more gets
// std::bad_alloc at once, instead of the machine paging for a minute. Not
// under the sanitizers, whose shadow memory is terabytes of address space
// (LIGHTLAB_LEAK_CHECKED builds).
bool set_importer_memory_ceiling() {
#ifdef LIGHTLAB_LEAK_CHECKED
    return false;
#else
    std::ifstream statm("/proc/self/statm");
    unsigned long long pages = 0;
    if (!(statm >> pages)) return false;
    const unsigned long long now = pages * static_cast<unsigned long long>(sysconf(_SC_PAGESIZE));
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = rlim_t(now + kImporterMemoryBytes);
    return setrlimit(RLIMIT_AS, &limit) == 0;
#endif
}

// --- The parent's side -------------------------------------------------------

// A process's CPU time so far (user + system), from /proc/PID/stat; 0 when
// it cannot be read (the process is gone: the pipe then tells).
double process_cpu_seconds(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t close = stat.rfind(')');  // after the command name, which may hold spaces
    if (close == std::string::npos) return 0.0;
    std::istringstream fields(stat.substr(close + 1));
    std::string field;
    unsigned long long ticks = 0;
    for (int i = 3; i <= 15 && fields >> field; ++i)  // field 3 is the state; 14 utime, 15 stime
        if (i >= 14) ticks += std::strtoull(field.c_str(), nullptr, 10);
    return double(ticks) / double(sysconf(_SC_CLK_TCK));
}

// A pipe whose ends are both above kImporterResultFd and close on exec: the
// child's copy of the write end is made by posix_spawn's dup2 only.
bool importer_pipe(int fds[2]) {
    if (::pipe2(fds, O_CLOEXEC) != 0) return false;
    for (int i = 0; i < 2; ++i)
        if (fds[i] <= kImporterResultFd) {
            const int moved = ::fcntl(fds[i], F_DUPFD_CLOEXEC, kImporterResultFd + 1);
            ::close(fds[i]);
            fds[i] = moved;
        }
    if (fds[0] >= 0 && fds[1] >= 0) return true;
    for (int i = 0; i < 2; ++i)
        if (fds[i] >= 0) ::close(fds[i]);
    return false;
}

// Starts `executable import-model --model=PATH [--progress]` with its results
// on kImporterResultFd and its own output on /dev/null; the crash signals'
// default actions and no signal blocked (the loading thread may block some).
// Returns the pid, or -1 with errno set.
pid_t spawn_importer(const std::string& executable, const std::string& path, bool progress, int write_fd) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, write_fd, kImporterResultFd);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE}) sigaddset(&defaults, sig);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::vector<std::string> args{"lightlab", kImporterSubcommand, "--model=" + path};
    if (progress) args.push_back("--progress");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, executable.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        errno = rc;
        return -1;
    }
    return pid;
}

}  // namespace

std::string default_importer_executable() {
    const char* named = std::getenv("LIGHTLAB_IMPORTER");
    return named && *named ? named : "/proc/self/exe";
}

[[noreturn]] void serve_model_import(int fd, const std::string& path, bool report_progress,
                                     const ImportFunction& import) {
    // A crash here must end only this process, quietly: no core file, no
    // sanitizer report (the sanitizers install their handlers at start).
    rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
    const bool ceiling = set_importer_memory_ceiling();
    ModelOptions options;
    options.isolate_importer = false;
    if (report_progress)
        options.progress = [fd](const std::string&, float f) {
            char tag = 'P';
            write_all(fd, &tag, 1) && write_all(fd, &f, sizeof f);
        };
    try {
        send(fd, 'R', result_bytes(import(options)));
    } catch (const std::bad_alloc&) {
        std::string msg = path + ": needs more memory than " +
                          (ceiling ? "the importer may use (" + std::to_string(kImporterMemoryBytes >> 30) +
                                         " GiB: a header claiming more than the file holds?)"
                                   : std::string("there is"));
        send(fd, 'E', std::vector<std::uint8_t>(msg.begin(), msg.end()));
    } catch (const std::exception& e) {
        std::string msg = e.what();
        send(fd, 'E', std::vector<std::uint8_t>(msg.begin(), msg.end()));
    }
    _exit(0);  // no atexit handlers, no leak check: the parent owns the results
}

ImportedModel import_in_importer_process(const std::string& path, const ModelOptions& options) {
    int fds[2];
    if (!importer_pipe(fds)) throw GeometryError(path + ": cannot start the importer (" + std::strerror(errno) + ")");
    const std::string executable =
        options.importer_executable.empty() ? default_importer_executable() : options.importer_executable;
    const pid_t pid = spawn_importer(executable, path, bool(options.progress), fds[1]);
    const int spawn_errno = errno;
    close(fds[1]);
    if (pid < 0) {
        close(fds[0]);
        throw GeometryError(path + ": cannot start the importer " + executable + " (" + std::strerror(spawn_errno) + ")");
    }

    // --- Read messages until the child closes the pipe ---
    std::vector<std::uint8_t> buffer, result, error;
    bool got_result = false, got_error = false, timed_out = false;
    bool cancelled = false;
    std::uint8_t chunk[65536];
    // Waits in slices of a tenth of a second, so a cancelled load
    // (ModelOptions::cancel) ends the child that soon. The watchdog counts
    // the child's CPU time since it was last heard from, not the clock: a
    // busy machine stretches a real import's silences many times over by
    // the clock, while a file that loops assimp burns CPU at full speed. A child that is silent without working at all is
    // killed after kImporterWallSilenceFactor times as long by the clock.
    using Clock = std::chrono::steady_clock;
    const int work_limit = std::max(1, options.importer_timeout_seconds);
    const auto wall_limit = std::chrono::seconds(work_limit * kImporterWallSilenceFactor);
    auto last_heard = Clock::now();
    double cpu_when_heard = process_cpu_seconds(pid);
    for (;;) {
        if (options.cancel && options.cancel->load()) {
            cancelled = true;
            kill(pid, SIGKILL);
            break;
        }
        pollfd pfd{fds[0], POLLIN, 0};
        int ready = poll(&pfd, 1, 100);
        if (ready == 0) {
            const double cpu = process_cpu_seconds(pid);
            if (cpu - cpu_when_heard < work_limit && Clock::now() - last_heard < wall_limit) continue;
            timed_out = true;  // working without progress for too long: a loop inside the importer
            kill(pid, SIGKILL);
            break;
        }
        if (ready < 0 && errno == EINTR) continue;
        last_heard = Clock::now();
        cpu_when_heard = process_cpu_seconds(pid);
        ssize_t n = read(fds[0], chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        buffer.insert(buffer.end(), chunk, chunk + n);
        // Parse complete messages off the front.
        std::size_t at = 0;
        for (;;) {
            if (buffer.size() - at < 1) break;
            char tag = char(buffer[at]);
            if (tag == 'P') {
                if (buffer.size() - at < 1 + sizeof(float)) break;
                float f;
                std::memcpy(&f, &buffer[at + 1], sizeof f);
                at += 1 + sizeof f;
                if (options.progress) options.progress(path, std::clamp(f, 0.0f, 0.9f));
                continue;
            }
            std::uint64_t size;
            if (buffer.size() - at < 1 + sizeof size) break;
            std::memcpy(&size, &buffer[at + 1], sizeof size);
            if (buffer.size() - at - 1 - sizeof size < size) break;
            auto begin = buffer.begin() + std::ptrdiff_t(at + 1 + sizeof size);
            (tag == 'R' ? result : error).assign(begin, begin + std::ptrdiff_t(size));
            (tag == 'R' ? got_result : got_error) = true;
            at += 1 + sizeof size + size;
        }
        buffer.erase(buffer.begin(), buffer.begin() + std::ptrdiff_t(at));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }

    if (cancelled) throw LoadCancelled(path + ": loading cancelled");
    if (timed_out)
        throw GeometryError(path + ": the model importer made no progress in " + std::to_string(work_limit) +
                            " s of work (malformed file?)");
    if (got_error) throw GeometryError(std::string(error.begin(), error.end()));
    if (!got_result) {
        if (WIFSIGNALED(status))
            throw GeometryError(path + ": the model importer crashed reading this file (signal " +
                                std::to_string(WTERMSIG(status)) + "; malformed or unsupported file)");
        throw GeometryError(path + ": the model importer failed without a message");
    }
    return read_result(result);
}

}  // namespace lightlab
