// Texture upload.
#include "gpu/texture.hpp"

#include <stb_image_resize.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace lightlab {

Texture::Texture(const Image& image, bool srgb) {
    // OpenGL's row 0 is the bottom row; files store the top row first.
    const int row = image.width * image.channels;
    std::vector<std::uint8_t> flipped(image.pixels.size());
    for (int y = 0; y < image.height; ++y)
        std::copy_n(&image.pixels[std::size_t(image.height - 1 - y) * row], row, &flipped[std::size_t(y) * row]);
    glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of any width (non-power-of-two, RGB)
    GLenum format = image.channels == 4 ? GL_RGBA : GL_RGB;
    GLint internal = image.channels == 4 ? (srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8) : (srgb ? GL_SRGB8 : GL_RGB8);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, image.width, image.height, 0, format,
                 GL_UNSIGNED_BYTE, flipped.data());
    // The mipmap chain on the CPU, each level a 2x2 box average of the one
    // above (in linear light for sRGB images), as glGenerateMipmap would:
    // llvmpipe compiles a blit shader for glGenerateMipmap on first use,
    // about 100 ms of a render's start-up (docs/performance.md).
    std::vector<std::uint8_t> level = std::move(flipped), next;
    const int alpha = image.channels == 4 ? 3 : STBIR_ALPHA_CHANNEL_NONE;
    int w = image.width, h = image.height;
    for (int l = 1; w > 1 || h > 1; ++l) {
        const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
        next.resize(std::size_t(nw) * std::size_t(nh) * std::size_t(image.channels));
        stbir_resize_uint8_generic(level.data(), w, h, 0, next.data(), nw, nh, 0, image.channels, alpha, 0,
                                   STBIR_EDGE_CLAMP, STBIR_FILTER_BOX,
                                   srgb ? STBIR_COLORSPACE_SRGB : STBIR_COLORSPACE_LINEAR, nullptr);
        glTexImage2D(GL_TEXTURE_2D, l, internal, nw, nh, 0, format, GL_UNSIGNED_BYTE, next.data());
        std::swap(level, next);
        w = nw;
        h = nh;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);  // trilinear
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
}

Texture::~Texture() {
    if (id_) glDeleteTextures(1, &id_);
}

Texture& Texture::operator=(Texture&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteTextures(1, &id_);
        id_ = std::exchange(o.id_, 0);
    }
    return *this;
}

TexturePair::TexturePair(const Image& image)
    : linear_(image), width_(image.width), height_(image.height), channels_(image.channels) {}

const Texture& TexturePair::srgb() const {
    if (!srgb_.id()) {
        // Read back through a framebuffer, as RGBA bytes: the one readback
        // OpenGL ES 3.0 (WebGL2) guarantees; it has no glGetTexImage.
        std::vector<std::uint8_t> rgba(std::size_t(width_) * std::size_t(height_) * 4);
        GLint pack = 4, read_fbo = 0, bound = 0;  // restored after: the active unit keeps what it had
        glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
        GLuint fbo = 0;
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, linear_.id(), 0);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        glPixelStorei(GL_PACK_ALIGNMENT, pack);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fbo));
        glDeleteFramebuffers(1, &fbo);
        // Back to the file's row order (top first), which the constructor
        // flips, and to the image's channels.
        Image img(width_, height_, channels_);
        const std::size_t c = std::size_t(channels_);
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) {
                const std::uint8_t* from = &rgba[(std::size_t(height_ - 1 - y) * std::size_t(width_) + std::size_t(x)) * 4];
                std::copy_n(from, c, &img.pixels[(std::size_t(y) * std::size_t(width_) + std::size_t(x)) * c]);
            }
        srgb_ = Texture(img, true);
        glBindTexture(GL_TEXTURE_2D, GLuint(bound));
    }
    return srgb_;
}

int Texture::max_side() {
    GLint side = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &side);
    return side > 0 ? side : 1024;  // the minimum GL 3.3 guarantees
}

void Texture::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, id_);
}

void Texture::filter_nearest() {
    glBindTexture(GL_TEXTURE_2D, id_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace lightlab
