// Progress line on stderr (see load_progress.hpp).
#include "app/load_progress.hpp"

#include <unistd.h>

namespace lightlab {

StderrLoadProgress::StderrLoadProgress(double quiet_seconds, std::FILE* out)
    : quiet_seconds_(quiet_seconds), out_(out), tty_(isatty(fileno(out)) == 1) {}

void StderrLoadProgress::operator()(const std::string& path, float fraction) {
    if (path != path_) {  // a new file: its own clock
        path_ = path;
        started_ = Clock::now();
        last_percent_ = -1;
        printed_ = false;
    }
    const bool done = fraction >= 1.0f;
    const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
    if (elapsed < quiet_seconds_) return;  // fast loads stay silent
    const int percent = int(fraction * 100.0f + 0.5f);
    const int step = tty_ ? 1 : 10;
    if (!done && last_percent_ >= 0 && percent / step == last_percent_ / step) return;
    last_percent_ = percent;
    std::fprintf(out_, tty_ ? "\rloading %s: %3d%%%s" : "loading %s: %d%%\n%s", path.c_str(), percent,
                 tty_ && done ? "\n" : "");
    std::fflush(out_);
    printed_ = true;
}

}  // namespace lightlab
