// The main window's pixel probe (app/window_app.cpp): a click or P asks for
// the pixel under the mouse; the frame takes it on the CPU once its scene and
// views are known (ui/probe.hpp), reads the GPU's pixel before the overlays
// cover it, then reports both on stderr and in the page's status (JSON).
// See also ui/probe_window.hpp, which shows the numbers.
#pragma once

#include "app/view_layout.hpp"
#include "scene/asset_cache.hpp"
#include "ui/probe.hpp"
#include "ui/probe_panel.hpp"  // Rgb8

#include <optional>
#include <vector>

namespace lightlab {

class WindowProbe {
public:
    // A probe at (x, y) in window coordinates, y from the top: taken this frame.
    void request(float x, float y);
    // The pending request taken in the view it falls in, `pixel_scale` pixels
    // per point, in a drawable `drawable_height` pixels high. True when a
    // probe was taken (the probe window unfolds).
    bool take(const Scene& drawn, AssetCache& assets, const std::vector<ViewCell>& cells, float pixel_scale,
              int drawable_height);
    // After view `cell` is drawn, before its overlays: the GPU's pixel, when this view's probe waits for it.
    void read_gpu_pixel(int cell, const Viewport& viewport);
    // Once the GPU's pixel is in: the numbers in the page's status, and on stderr for the request.
    void report();
    // The last probe forgotten (another scene); a request waiting stays.
    void reset() { state_ = State{}; }

    const std::optional<ProbeResult>& result() const { return state_.result; }
    const std::optional<Rgb8>& gpu_pixel() const { return state_.gpu_pixel; }
    bool background() const { return state_.background; }

private:
    bool pending_ = false;
    bool report_ = false;        // print the result once this frame has the GPU's pixel
    float x_ = 0.0f, y_ = 0.0f;  // the request, window coordinates, y from the top

    struct State {  // the last probe, kept between frames
        std::optional<ProbeResult> result;
        bool background = false;
        std::optional<Rgb8> gpu_pixel;
        int cell = -1;  // the view it was taken in
        bool read_pending = false;
        bool in_page_status = false;  // its numbers are in the page's status (platform/page_services.hpp)
    } state_;
};

}  // namespace lightlab
