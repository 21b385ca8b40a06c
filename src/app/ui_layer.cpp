// See ui_layer.hpp.
#include "app/ui_layer.hpp"

#include "gpu/imgui_gl.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {

template <class T>
void put(std::vector<std::uint8_t>& out, const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(data);
    out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

bool overlaps(const PixelRect& a, const PixelRect& b) {  // touching counts: merged anyway
    return a.x <= b.x + b.width && b.x <= a.x + a.width && a.y <= b.y + b.height && b.y <= a.y + a.height;
}

}  // namespace

void merge_overlapping(std::vector<PixelRect>& rects) {
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < rects.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < rects.size() && !merged; ++j) {
                if (!overlaps(rects[i], rects[j])) continue;
                const int x0 = std::min(rects[i].x, rects[j].x), y0 = std::min(rects[i].y, rects[j].y);
                const int x1 = std::max(rects[i].x + rects[i].width, rects[j].x + rects[j].width);
                const int y1 = std::max(rects[i].y + rects[i].height, rects[j].y + rects[j].height);
                rects[i] = {x0, y0, x1 - x0, y1 - y0};
                rects.erase(rects.begin() + std::ptrdiff_t(j));
                merged = true;
            }
    }
}

bool UiLayer::record(const ImDrawData* d, int fb_width, int fb_height) {
    bool cacheable = true;
    current_.clear();
    rects_.clear();
    const int size[2] = {fb_width, fb_height};
    put(current_, size, 2);
    put(current_, &d->DisplayPos, 1);
    put(current_, &d->DisplaySize, 1);
    put(current_, &d->FramebufferScale, 1);
    for (int n = 0; n < d->CmdListsCount; ++n) {
        const ImDrawList* list = d->CmdLists[n];
        const int counts[3] = {list->VtxBuffer.Size, list->IdxBuffer.Size, list->CmdBuffer.Size};
        put(current_, counts, 3);
        put(current_, list->VtxBuffer.Data, std::size_t(list->VtxBuffer.Size));
        put(current_, list->IdxBuffer.Data, std::size_t(list->IdxBuffer.Size));
        // The list's clip rectangles, united: one rectangle per UI window.
        float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            put(current_, &cmd.ClipRect, 1);
            put(current_, &cmd.TextureId, 1);
            put(current_, &cmd.VtxOffset, 1);
            put(current_, &cmd.IdxOffset, 1);
            put(current_, &cmd.ElemCount, 1);
            // A callback draws what the data does not show: never reused.
            if (cmd.UserCallback) cacheable = false;
            if (cmd.ElemCount == 0) continue;
            // What the command covers: its triangles' bounds inside its clip
            // rectangle (a window's clip rectangle can span the display).
            float cx0 = 1e30f, cy0 = 1e30f, cx1 = -1e30f, cy1 = -1e30f;
            const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset;
            const ImDrawVert* vtx = list->VtxBuffer.Data + cmd.VtxOffset;
            for (unsigned int i = 0; i < cmd.ElemCount; ++i) {
                const ImVec2 p = vtx[idx[i]].pos;
                cx0 = std::min(cx0, p.x);
                cy0 = std::min(cy0, p.y);
                cx1 = std::max(cx1, p.x);
                cy1 = std::max(cy1, p.y);
            }
            cx0 = std::max(cx0, cmd.ClipRect.x);
            cy0 = std::max(cy0, cmd.ClipRect.y);
            cx1 = std::min(cx1, cmd.ClipRect.z);
            cy1 = std::min(cy1, cmd.ClipRect.w);
            if (cx1 <= cx0 || cy1 <= cy0) continue;  // clipped away
            x0 = std::min(x0, cx0);
            y0 = std::min(y0, cy0);
            x1 = std::max(x1, cx1);
            y1 = std::max(y1, cy1);
        }
        if (x1 <= x0 || y1 <= y0) continue;
        // Display points -> framebuffer pixels (rounded outwards), y up.
        const float sx = d->FramebufferScale.x, sy = d->FramebufferScale.y;
        const int px0 = std::max(0, int(std::floor((x0 - d->DisplayPos.x) * sx)));
        const int px1 = std::min(fb_width, int(std::ceil((x1 - d->DisplayPos.x) * sx)));
        const int py0 = std::max(0, int(std::floor((y0 - d->DisplayPos.y) * sy)));
        const int py1 = std::min(fb_height, int(std::ceil((y1 - d->DisplayPos.y) * sy)));
        if (px1 > px0 && py1 > py0) rects_.push_back({px0, fb_height - py1, px1 - px0, py1 - py0});
    }
    merge_overlapping(rects_);
    return cacheable;
}

bool UiLayer::prepare(ImDrawData* data, int fb_width, int fb_height) {
    const bool cacheable = record(data, fb_width, fb_height);
    same_ = cacheable && !last_.empty() && current_ == last_;
    std::swap(last_, current_);
    data_ = data;
    fb_width_ = fb_width;
    fb_height_ = fb_height;
    if (!same_) layer_valid_ = false;
    return same_;
}

void UiLayer::draw() {
    if (!same_) {
        imgui_gl_render(data_);
        ++stats_.direct;
        return;
    }
    if (refresh_layer())
        ++stats_.redrawn;
    else
        ++stats_.reused;
    layer_.composite(rects_);
}

bool UiLayer::refresh_layer() {
    if (layer_valid_) return false;
    layer_.begin(fb_width_, fb_height_);
    imgui_gl_render(data_);
    layer_.end();
    layer_valid_ = true;
    return true;
}

void UiLayer::draw_outside(const PixelRect& kept) {
    outside_.clear();
    for (const PixelRect& r : rects_)
        if (r.x < kept.x || r.y < kept.y || r.x + r.width > kept.x + kept.width ||
            r.y + r.height > kept.y + kept.height)
            outside_.push_back(r);
    ++stats_.kept;
    if (outside_.empty()) return;
    refresh_layer();
    layer_.composite(outside_);
}

}  // namespace lightlab
