// One pixel read back (see pixel_readback.hpp).
#include "gpu/pixel_readback.hpp"

namespace lightlab {

std::optional<std::array<std::uint8_t, 3>> read_pixel(const Viewport& vp, int x, int y) {
    if (x < 0 || y < 0 || x >= vp.width || y >= vp.height) return std::nullopt;
    std::uint8_t rgba[4] = {0, 0, 0, 0};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(vp.x + x, vp.y + (vp.height - 1 - y), 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);  // GL rows go up
    return std::array<std::uint8_t, 3>{rgba[0], rgba[1], rgba[2]};
}

}  // namespace lightlab
