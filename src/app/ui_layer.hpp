// Draws Dear ImGui's frame through a LayerCache (gpu/layer_cache.hpp): a
// frame whose draw data is byte for byte the last one's is not drawn again,
// the cached layer is composited instead, inside the rectangles the UI's
// windows cover. When the draw data changes it is drawn straight into the
// frame; the layer is refreshed on the first frame that repeats it. An
// animated UI therefore costs what drawing it directly costs, a still one
// the copy of its rectangles.
#pragma once

#include "gpu/layer_cache.hpp"

#include <imgui.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lightlab {

class UiLayer {
public:
    explicit UiLayer(const std::string& shader_dir) : layer_(shader_dir) {}

    // Into the bound framebuffer, `fb_width` x `fb_height` pixels (the
    // draw data's display size times its framebuffer scale).
    void draw(ImDrawData* data, int fb_width, int fb_height) {
        prepare(data, fb_width, fb_height);
        draw();
    }
    // The same in two steps, for a window that decides between them: first
    // whether this frame's UI is the last frame's...
    bool prepare(ImDrawData* data, int fb_width, int fb_height);
    // ...then all of it into the frame,
    void draw();
    // or, when it is the same and the window goes on showing `kept` as the
    // last present left it (a region present of the rest), only the
    // rectangles not entirely inside `kept`.
    void draw_outside(const PixelRect& kept);
    // Something the draw data cannot show changed (the pixels of a texture
    // the UI displays): the next frame is drawn afresh.
    void invalidate() { last_.clear(); }

    struct Stats {
        long direct = 0;   // drawn straight into the frame
        long redrawn = 0;  // drawn into the layer, then composited
        long reused = 0;   // composited from the layer as it was
        long kept = 0;     // left as the window showed it (draw_outside)
    };
    const Stats& stats() const { return stats_; }
    // The rectangles of the last frame, GL pixels (tests).
    const std::vector<PixelRect>& rects() const { return rects_; }

private:
    // Serialises `data` into current_ and finds its rectangles; false if it
    // cannot be reused (a draw callback).
    bool record(const ImDrawData* data, int fb_width, int fb_height);
    // Draws the frame's UI into the layer unless it holds it already;
    // whether it drew.
    bool refresh_layer();

    LayerCache layer_;
    std::vector<std::uint8_t> last_, current_;  // the draw data, serialised; capacity kept
    std::vector<PixelRect> rects_;
    bool layer_valid_ = false;
    bool same_ = false;  // prepare(): this frame's data is the last frame's
    ImDrawData* data_ = nullptr;
    int fb_width_ = 0, fb_height_ = 0;
    std::vector<PixelRect> outside_;  // draw_outside()'s rectangles; capacity kept
    Stats stats_;
};

// Merges rectangles that overlap or touch until none do (their union's
// bounding boxes), so that compositing blends every pixel once.
void merge_overlapping(std::vector<PixelRect>& rects);

}  // namespace lightlab
