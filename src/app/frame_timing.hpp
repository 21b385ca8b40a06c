// The window's --timing report: frame times collected after a warm-up,
// printed at exit as one JSON line on stdout (docs/controls.md,
// docs/performance.md: the UI's overhead).
// See also app/bench_command.hpp, the headless timings.
#pragma once

#include "app/ui_layer.hpp"
#include "platform/sdl_window.hpp"

#include <vector>

namespace lightlab {

class FrameTiming {
public:
    // `max_frames`: frames reserved up front (none is allocated per frame).
    explicit FrameTiming(bool enabled, int max_frames);
    // Frame `frame` took `ms`; the first kWarmupFrames are not kept
    // (first-use compiles, the delayed fixed-count program, ImGui's font atlas).
    void add(int frame, double ms);
    // {"frames":N,"median_ms":...,"p95_ms":...,"fps":...,"panel":...,"size":"WxH","ui_direct":...,...}
    void print(bool panel, WindowSize drawable, const UiLayer::Stats& ui) const;
    // {"frames":N,"median_ms":...,"p95_ms":...,"fps":...,"size":"WxH"}: a window without the UI layer (the exercise's)
    void print(WindowSize drawable) const;
    bool enabled() const { return enabled_; }

    static constexpr int kWarmupFrames = 30;

private:
    bool enabled_;
    std::vector<double> ms_;
};

}  // namespace lightlab
