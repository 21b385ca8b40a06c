// See layer_cache.hpp.
#include "gpu/layer_cache.hpp"

namespace lightlab {

LayerCache::LayerCache(const std::string& shader_dir)
    : program_(shader_dir, {{GL_VERTEX_SHADER, "fullscreen_triangle.vert"}, {GL_FRAGMENT_SHADER, "layer_composite.frag"}}) {
    glGenVertexArrays(1, &vao_);  // core profile: a draw needs one, even without attributes
    glGenFramebuffers(1, &fbo_);
    glGenTextures(1, &texture_);
    program_.use();
    program_.set("layer", 0);
    glUseProgram(0);
}

LayerCache::~LayerCache() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

void LayerCache::begin(int width, int height) {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo_);
    if (width != width_ || height != height_) {
        width_ = width;
        height_ = height;
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

void LayerCache::end() { glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fbo_)); }

void LayerCache::composite(const std::vector<PixelRect>& rects) {
    if (!width_ || rects.empty()) return;
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_SCISSOR_TEST);
    program_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glBindVertexArray(vao_);
    for (const PixelRect& r : rects) {
        if (r.width <= 0 || r.height <= 0) continue;
        glScissor(r.x, r.y, r.width, r.height);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
}

}  // namespace lightlab
