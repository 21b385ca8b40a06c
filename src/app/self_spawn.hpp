// LightLab started again by itself, for work that must not share this
// process (the exercise window's check, the student's shaders drawn with a
// time limit: app/background_check.cpp, app/student_draw.cpp):
// posix_spawn of /proc/self/exe, never a fork of a process with threads
// and a GL context. Its stdout is a pipe whose read end comes back
// non-blocking and close-on-exec (a second child does not hold it open).
// Desktop only: a browser page has no processes.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace lightlab {

struct SelfChild {
    pid_t pid = -1;  // -1: not started (`error` says why)
    int fd = -1;     // the child's stdout, to read
    int error = 0;   // errno of pipe or posix_spawn
};

// `args` without argv[0] ("check", DIR, "--json", ...); stdin and stderr
// are this process's.
SelfChild spawn_self(const std::vector<std::string>& args);

}  // namespace lightlab
