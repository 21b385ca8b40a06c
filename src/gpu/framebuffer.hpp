// An offscreen render target: colour RGBA8 + depth, optionally multisampled
// (resolved on read), read back as an RGB image top row first.
#pragma once

#include "scene/image.hpp"

#include <epoxy/gl.h>

namespace lightlab {

class Framebuffer {
public:
    // samples 0: exactly one sample per pixel (no multisample buffers at all).
    Framebuffer(int width, int height, int samples);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    void bind() const;  // draw into it, viewport set to the whole target
    Image read_rgb();   // resolves MSAA first
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void resolve();
    int width_, height_, samples_;
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;            // drawn into
    GLuint resolve_fbo_ = 0, resolve_color_ = 0;        // single-sample copy
};

}  // namespace lightlab
