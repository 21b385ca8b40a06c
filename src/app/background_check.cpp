// The desktop's check (see background_check.hpp): `lightlab check` in a
// child process, its JSON read back when the child ends.
#include "app/background_check.hpp"

#include "app/self_spawn.hpp"

#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <vector>

namespace lightlab {

namespace {

class ChildProcessCheck final : public BackgroundCheck {
public:
    explicit ChildProcessCheck(const Exercise& exercise) : exercise_(exercise) {}
    ~ChildProcessCheck() override { stop(); }
    ChildProcessCheck(const ChildProcessCheck&) = delete;
    ChildProcessCheck& operator=(const ChildProcessCheck&) = delete;

    bool start(const ExerciseConfig& cfg) override;
    bool running() const override { return pid_ > 0; }
    std::optional<CheckOutcome> poll() override;

private:
    void stop();
    const Exercise& exercise_;
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string output_;
};

// Starts this binary with --timeout 5 and the window's --language (the
// report's "language"), its stdout into a non-blocking pipe.
bool ChildProcessCheck::start(const ExerciseConfig& cfg) {
    stop();
    std::vector<std::string> args{"check", cfg.dir, "--json", "--timeout", "5",
                                  "--language", cfg.language == Language::Hungarian ? "hu" : "en"};
    if (!cfg.exercise_path.empty()) args.insert(args.end(), {"--exercise", cfg.exercise_path});
    const SelfChild child = spawn_self(args);
    if (child.pid < 0) return false;
    pid_ = child.pid;
    fd_ = child.fd;
    output_.clear();
    return true;
}

std::optional<CheckOutcome> ChildProcessCheck::poll() {
    if (pid_ <= 0) return std::nullopt;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n > 0) {
            output_.append(buf, std::size_t(n));
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EINTR)) return std::nullopt;
        break;  // end of file: the child is done
    }
    ::close(fd_);
    fd_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    const nlohmann::json json = nlohmann::json::parse(output_, nullptr, false);
    CheckOutcome outcome;
    try {  // text that is no report (none printed, or another's) says so, in one line
        outcome.report = read_report_json(exercise_, json.is_discarded() ? nlohmann::json() : json);
    } catch (const ExerciseError& e) {
        outcome.error = e.what();
    }
    return outcome;
}

void ChildProcessCheck::stop() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
}

}  // namespace

std::unique_ptr<BackgroundCheck> make_background_check(const Exercise& exercise) {
    return std::make_unique<ChildProcessCheck>(exercise);
}

}  // namespace lightlab
