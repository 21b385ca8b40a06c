// Texel arrays: texture buffers on desktop GL, 2D textures under ES.
#include "gpu/texture_buffer.hpp"

#include "gpu/gl_features.hpp"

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

TextureBuffer::TextureBuffer(GLenum format, std::size_t bytes, int row)
    : format_(format), texel_bytes_(pixel_format(format).bytes), row_(row), buffered_(gl_has_texture_buffers()) {
    glGenTextures(1, &texture_);
    if (buffered_) {
        glGenBuffers(1, &buffer_);
    } else {
        glBindTexture(GL_TEXTURE_2D, texture_);
        // Integer and float textures are read with texelFetch only: no
        // filtering, and without mipmaps they must not ask for any to be complete.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    allocate(bytes);
}

TextureBuffer::~TextureBuffer() {
    glDeleteTextures(1, &texture_);
    if (buffer_) glDeleteBuffers(1, &buffer_);
}

std::size_t TextureBuffer::max_texels() {
    GLint texels = 0;
    if (gl_has_texture_buffers()) {
        glGetIntegerv(kMaxTextureBufferSize, &texels);
        return std::size_t(std::max(texels, 65536));  // GL 3.1's minimum
    }
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texels);
    return std::size_t(kRow) * std::size_t(std::max(texels, 2048));  // ES 3.0's minimum rows
}

void TextureBuffer::allocate(std::size_t bytes) {
    const std::size_t texels = std::max<std::size_t>((bytes + texel_bytes_ - 1) / texel_bytes_, 1);
    if (!buffered_) return allocate_rows(texels);
    glBindBuffer(kTextureBufferTarget, buffer_);
    glBufferData(kTextureBufferTarget, GLsizeiptr(texels * texel_bytes_), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(kTextureBufferTarget, 0);
    // Attached after every new storage: glTexBuffer takes the buffer's size then.
    glBindTexture(kTextureBufferTarget, texture_);
    gl_tex_buffer(format_, buffer_);
    glBindTexture(kTextureBufferTarget, 0);
}

void TextureBuffer::allocate_rows(std::size_t texels) {
    rows_ = int((texels + std::size_t(row_) - 1) / std::size_t(row_));
    const PixelFormat f = pixel_format(format_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format_), row_, rows_, 0, f.format, f.type, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void TextureBuffer::write(const void* data, std::size_t bytes) {
    const auto* bytes_in = static_cast<const unsigned char*>(data);
    if (!buffered_) return write_rows(bytes_in, bytes / texel_bytes_);
    if (bytes == 0) return;
    glBindBuffer(kTextureBufferTarget, buffer_);
    glBufferSubData(kTextureBufferTarget, 0, GLsizeiptr(bytes), bytes_in);
    glBindBuffer(kTextureBufferTarget, 0);
}

void TextureBuffer::write_rows(const unsigned char* data, std::size_t texels_in) {
    const std::size_t texels = std::min(texels_in, std::size_t(rows_) * std::size_t(row_));
    if (texels == 0) return;
    const PixelFormat f = pixel_format(format_);
    GLint unpack = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // every texel is 4, 8 or 16 bytes
    glBindTexture(GL_TEXTURE_2D, texture_);
    const int full_rows = int(texels / std::size_t(row_));
    if (full_rows > 0) glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, row_, full_rows, f.format, f.type, data);
    if (const int rest = int(texels % std::size_t(row_)); rest > 0)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, full_rows, rest, 1, f.format, f.type,
                        data + std::size_t(full_rows) * std::size_t(row_) * texel_bytes_);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack);
}

void TextureBuffer::bind(GLint unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(buffered_ ? kTextureBufferTarget : GL_TEXTURE_2D, texture_);
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace lightlab
