// The command line's progress line for slow model files: nothing for a load
// that finishes within `quiet_seconds`, then "loading FILE: NN%" on stderr
// (rewritten in place on a terminal, a line per 10% otherwise).
// See also the window's progress bar (ui), fed by the same callback.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace lightlab {

class StderrLoadProgress {
public:
    explicit StderrLoadProgress(double quiet_seconds = 1.0, std::FILE* out = stderr);
    // A GeometryProgress (scene/geometry.hpp): call with each update.
    void operator()(const std::string& path, float fraction);
    bool printed() const { return printed_; }

private:
    using Clock = std::chrono::steady_clock;
    double quiet_seconds_;
    std::FILE* out_;
    bool tty_;
    std::string path_;
    Clock::time_point started_;
    int last_percent_ = -1;
    bool printed_ = false;
};

}  // namespace lightlab
