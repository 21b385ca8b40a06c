// The --timing report (see frame_timing.hpp).
#include "app/frame_timing.hpp"

#include "scene/percentile.hpp"

#include <cstdio>

namespace lightlab {

FrameTiming::FrameTiming(bool enabled, int max_frames) : enabled_(enabled) {
    if (enabled_) ms_.reserve(std::size_t(max_frames > 0 ? max_frames : 100000));
}

void FrameTiming::add(int frame, double ms) {
    if (enabled_ && frame > kWarmupFrames && ms_.size() < ms_.capacity()) ms_.push_back(ms);  // reserved
}

void FrameTiming::print(bool panel, WindowSize drawable, const UiLayer::Stats& ui) const {
    if (ms_.empty()) {
        std::printf("{\"frames\":0}\n");
        return;
    }
    const double median = percentile(ms_, 50), p95 = percentile(ms_, 95);  // the one percentile (nearest rank)
    // ui_*: frames whose UI was drawn straight in, drawn into the cached
    // layer, copied from it, or kept on screen while only the views were
    // presented (app/ui_layer.hpp); warm-up frames included.
    std::printf("{\"frames\":%zu,\"median_ms\":%.3f,\"p95_ms\":%.3f,\"fps\":%.2f,\"panel\":%s,\"size\":\"%dx%d\","
                "\"ui_direct\":%ld,\"ui_redrawn\":%ld,\"ui_reused\":%ld,\"ui_kept\":%ld}\n",
                ms_.size(), median, p95, 1000.0 / median, panel ? "true" : "false", drawable.width, drawable.height,
                ui.direct, ui.redrawn, ui.reused, ui.kept);
    std::fflush(stdout);
}

void FrameTiming::print(WindowSize drawable) const {
    if (ms_.empty()) {
        std::printf("{\"frames\":0}\n");
        return;
    }
    const double median = percentile(ms_, 50), p95 = percentile(ms_, 95);
    std::printf("{\"frames\":%zu,\"median_ms\":%.3f,\"p95_ms\":%.3f,\"fps\":%.2f,\"size\":\"%dx%d\"}\n", ms_.size(), median,
                p95, 1000.0 / median, drawable.width, drawable.height);
    std::fflush(stdout);
}

}  // namespace lightlab
