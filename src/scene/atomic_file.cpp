// Whole-or-nothing file writes (see atomic_file.hpp).
#include "scene/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace lightlab {

namespace {

std::string errno_text(int err) { return std::generic_category().message(err); }

// Unique per process and call: two threads (the background geometry jobs)
// may write the same file at once, each through its own temporary.
std::string temporary_beside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path target(path);
    const std::string name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1));
    return (target.parent_path() / name).string();
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
    const std::string tmp = temporary_beside(path);
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw FileWriteError(errno_text(errno));
    auto fail = [&](int err) {
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        throw FileWriteError(errno_text(err));
    };
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(errno);
        done += static_cast<std::size_t>(n);
    }
    // On disk before the rename, so a crash leaves the old file or the new,
    // never an empty one.
    if (::fsync(fd) != 0) fail(errno);
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) fail(errno);
    if (::rename(tmp.c_str(), path.c_str()) != 0) fail(errno);
}

}  // namespace lightlab
