// A GL buffer read by shaders as a texture buffer (samplerBuffer,
// usamplerBuffer): the light data and the cluster lists.
#pragma once

#include <epoxy/gl.h>

#include <cstddef>

namespace lightlab {

class TextureBuffer {
public:
    // `bytes` of storage (0: none yet), read as texels of `format` (GL_RGBA32F, GL_R32UI, ...).
    TextureBuffer(GLenum format, std::size_t bytes);
    ~TextureBuffer();
    TextureBuffer(const TextureBuffer&) = delete;
    TextureBuffer& operator=(const TextureBuffer&) = delete;

    // New storage of `bytes`, contents undefined.
    void allocate(std::size_t bytes);
    // `bytes` from `data` at the start of the storage.
    void write(const void* data, std::size_t bytes);
    // The texture on `unit`; GL_TEXTURE0 active afterwards.
    void bind(GLint unit) const;

private:
    GLuint buffer_ = 0, texture_ = 0;
};

}  // namespace lightlab
