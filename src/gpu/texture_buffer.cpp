// Texture buffers.
#include "gpu/texture_buffer.hpp"

namespace lightlab {

TextureBuffer::TextureBuffer(GLenum format, std::size_t bytes) {
    glGenBuffers(1, &buffer_);
    allocate(bytes);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_BUFFER, texture_);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

TextureBuffer::~TextureBuffer() {
    glDeleteTextures(1, &texture_);
    glDeleteBuffers(1, &buffer_);
}

void TextureBuffer::allocate(std::size_t bytes) {
    glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void TextureBuffer::write(const void* data, std::size_t bytes) {
    glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(bytes), data);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void TextureBuffer::bind(GLint unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_BUFFER, texture_);
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace lightlab
