// Back-buffer read-back.
#include "gpu/screen_capture.hpp"

#include <epoxy/gl.h>

#include <cstring>
#include <vector>

namespace lightlab {

Image read_back_buffer(int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    return read_rgb_top_first(width, height);
}

Image read_rgb_top_first(int width, int height) {
    Image img(width, height, 3);
    std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
    GLint pack = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelStorei(GL_PACK_ALIGNMENT, pack);
    for (int y = 0; y < height; ++y) {  // GL's bottom row first -> the file's top row first
        const std::uint8_t* from = &rgba[std::size_t(height - 1 - y) * std::size_t(width) * 4];
        std::uint8_t* to = img.at(0, y);
        for (int x = 0; x < width; ++x, from += 4, to += 3) std::memcpy(to, from, 3);
    }
    return img;
}

}  // namespace lightlab
