// Back-buffer read-back.
#include "gpu/screen_capture.hpp"

#include <epoxy/gl.h>

#include <cstring>
#include <vector>

namespace lightlab {

Image read_back_buffer(int width, int height) {
    Image img(width, height, 3);
    std::vector<std::uint8_t> rows(img.pixels.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);  // RGB rows are not 4-byte multiples
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t stride = std::size_t(width) * 3;
    for (int y = 0; y < height; ++y)  // GL's bottom row first -> the file's top row first
        std::memcpy(img.at(0, y), rows.data() + std::size_t(height - 1 - y) * stride, stride);
    return img;
}

}  // namespace lightlab
