// The GL state an offscreen pass changes and must give back: both
// framebuffer bindings (read and draw), the viewport and the scissor test
// with its box, saved when made and restored when it goes out of scope
// (gpu/shadow_pass: the shadow map and its picture).
#pragma once

#include <epoxy/gl.h>

namespace lightlab {

class TargetStateScope {
public:
    TargetStateScope() {
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo_);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        glGetIntegerv(GL_SCISSOR_BOX, scissor_box_);
        scissor_ = glIsEnabled(GL_SCISSOR_TEST);
    }
    ~TargetStateScope() {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fbo_));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_fbo_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glScissor(scissor_box_[0], scissor_box_[1], scissor_box_[2], scissor_box_[3]);
        if (scissor_) glEnable(GL_SCISSOR_TEST);
        else glDisable(GL_SCISSOR_TEST);
    }
    TargetStateScope(const TargetStateScope&) = delete;
    TargetStateScope& operator=(const TargetStateScope&) = delete;

private:
    GLint read_fbo_ = 0, draw_fbo_ = 0, viewport_[4] = {}, scissor_box_[4] = {};
    GLboolean scissor_ = GL_FALSE;
};

}  // namespace lightlab
