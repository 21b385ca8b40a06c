// The default framebuffer's calls (see frame_target.hpp).
#include "gpu/frame_target.hpp"

#include "gpu/pixel_readback.hpp"

#include <epoxy/gl.h>

namespace lightlab {

void clear_frame(int width, int height, const glm::vec3& colour) {
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, width, height);
    glClearColor(colour.r, colour.g, colour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void clear_rect(const Viewport& rect, const glm::vec3& colour) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, rect.y, rect.width, rect.height);
    glClearColor(colour.r, colour.g, colour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

void use_whole_frame(int width, int height) { glViewport(0, 0, width, height); }

std::optional<std::array<std::uint8_t, 3>> read_back_buffer_pixel(const Viewport& viewport, int x, int y) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    return read_pixel(viewport, x, y);
}

void bind_default_framebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void finish_gpu() { glFinish(); }

}  // namespace lightlab
