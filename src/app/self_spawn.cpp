// LightLab started again by itself (see self_spawn.hpp).
#include "app/self_spawn.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include <cerrno>

extern char** environ;

namespace lightlab {

SelfChild spawn_self(const std::vector<std::string>& args) {
    SelfChild child;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        child.error = errno;
        return child;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);  // dup2 clears O_CLOEXEC on stdout
    std::vector<std::string> argv_text{"lightlab"};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawn(&child.pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
        ::close(fds[0]);
        child.pid = -1;
        child.error = rc;
        return child;
    }
    child.fd = fds[0];
    ::fcntl(child.fd, F_SETFL, ::fcntl(child.fd, F_GETFL) | O_NONBLOCK);
    return child;
}

}  // namespace lightlab
