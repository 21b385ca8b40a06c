// Texel arrays in 2D textures.
#include "gpu/texture_buffer.hpp"

#include <algorithm>

namespace lightlab {

namespace {

struct PixelFormat {
    GLenum format, type;
    std::size_t bytes;
};

PixelFormat pixel_format(GLenum internal) {
    switch (internal) {
        case GL_RGBA32F: return {GL_RGBA, GL_FLOAT, 16};
        case GL_RG32UI: return {GL_RG_INTEGER, GL_UNSIGNED_INT, 8};
        default: return {GL_RED_INTEGER, GL_UNSIGNED_INT, 4};  // GL_R32UI
    }
}

}  // namespace

TextureBuffer::TextureBuffer(GLenum format, std::size_t bytes)
    : format_(format), texel_bytes_(pixel_format(format).bytes) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    // Integer and float textures are read with texelFetch only: no filtering,
    // and without mipmaps they must not ask for any to be complete.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    allocate(bytes);
}

TextureBuffer::~TextureBuffer() { glDeleteTextures(1, &texture_); }

std::size_t TextureBuffer::max_texels() {
    GLint side = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &side);
    return std::size_t(kRow) * std::size_t(std::max(side, 2048));
}

void TextureBuffer::allocate(std::size_t bytes) {
    const std::size_t texels = std::max<std::size_t>((bytes + texel_bytes_ - 1) / texel_bytes_, 1);
    rows_ = int((texels + kRow - 1) / kRow);
    const PixelFormat f = pixel_format(format_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format_), kRow, rows_, 0, f.format, f.type, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void TextureBuffer::write(const void* data, std::size_t bytes) {
    const std::size_t texels = std::min(bytes / texel_bytes_, std::size_t(rows_) * kRow);
    if (texels == 0) return;
    const PixelFormat f = pixel_format(format_);
    GLint unpack = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // every texel is 4, 8 or 16 bytes
    glBindTexture(GL_TEXTURE_2D, texture_);
    const auto* bytes_in = static_cast<const unsigned char*>(data);
    const int full_rows = int(texels / kRow);
    if (full_rows > 0) glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kRow, full_rows, f.format, f.type, bytes_in);
    if (const int rest = int(texels % kRow); rest > 0)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, full_rows, rest, 1, f.format, f.type,
                        bytes_in + std::size_t(full_rows) * kRow * texel_bytes_);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack);
}

void TextureBuffer::bind(GLint unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, texture_);
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace lightlab
