// A layer drawn into a texture of its own, then composited over the frame
// in a few rectangles: what does not change from frame to frame (the
// window's panel) is drawn once and copied after. On llvmpipe the panel's
// ~2200 small blended triangles cost about 2.3 ms a frame; copying its strip
// costs a fraction of that (docs/performance.md).
//
//     layer.begin(w, h);   // binds the layer, cleared to transparent black
//     ... draw, with colour SRC_ALPHA, ONE_MINUS_SRC_ALPHA and alpha ONE,
//         ONE_MINUS_SRC_ALPHA (Dear ImGui's OpenGL 3 backend does) ...
//     layer.end();         // back to the framebuffer bound before begin()
//     layer.composite(rects);  // each frame, over the bound framebuffer
// See also src/app/ui_layer.hpp, which decides when to redraw it.
#pragma once

#include "gpu/shader_program.hpp"

#include <string>
#include <vector>

namespace lightlab {

struct PixelRect {  // GL pixels, origin bottom-left
    int x = 0, y = 0, width = 0, height = 0;
};

class LayerCache {
public:
    // Compiles fullscreen_triangle.vert and layer_composite.frag from
    // `shader_dir`; throws ShaderError.
    explicit LayerCache(const std::string& shader_dir);
    ~LayerCache();
    LayerCache(const LayerCache&) = delete;
    LayerCache& operator=(const LayerCache&) = delete;

    // The layer the size of the frame (reallocated when that changes),
    // bound for drawing and cleared to transparent black.
    void begin(int width, int height);
    void end();
    // Blends the layer over the bound framebuffer inside `rects`, which must
    // not overlap (an overlap would be blended twice). Leaves blending and
    // the scissor test off.
    void composite(const std::vector<PixelRect>& rects);

    int width() const { return width_; }
    int height() const { return height_; }

private:
    ShaderProgram program_;
    GLuint vao_ = 0, fbo_ = 0, texture_ = 0;
    GLint previous_fbo_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace lightlab
