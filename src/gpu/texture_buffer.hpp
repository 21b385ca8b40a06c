// A 1D array of texels for shaders, kept in a 2D texture of rows of kRow
// texels (texel i at (i % kRow, i / kRow)): the light data and the cluster
// lists. The shaders read it with texelFetch (lighting.glsl light_texel,
// light_clusters.glsl buffer_texel).
// Why not a texture buffer (samplerBuffer): OpenGL ES 3.0 / WebGL2 has none
// (docs/web.md), and one route on both platforms keeps one shader. A 2D
// texture holds kRow * GL_MAX_TEXTURE_SIZE texels (ES 3.0 guarantees 2048
// rows: 8M texels), more than the 4M cluster indices the lists are capped at.
#pragma once

#include <epoxy/gl.h>

#include <cstddef>

namespace lightlab {

class TextureBuffer {
public:
    static constexpr int kRow = 4096;  // texels a row (BUFFER_ROW in GLSL)

    // `bytes` of storage (0: none yet), read as texels of `format`
    // (GL_RGBA32F, GL_RG32UI or GL_R32UI).
    TextureBuffer(GLenum format, std::size_t bytes);
    ~TextureBuffer();
    TextureBuffer(const TextureBuffer&) = delete;
    TextureBuffer& operator=(const TextureBuffer&) = delete;

    // New storage of at least `bytes`, contents undefined.
    void allocate(std::size_t bytes);
    // `bytes` from `data` at the start of the storage.
    void write(const void* data, std::size_t bytes);
    // The texture on `unit`; GL_TEXTURE0 active afterwards.
    void bind(GLint unit) const;

    // Texels the storage can hold in this context (rows as GL allows).
    static std::size_t max_texels();

private:
    GLenum format_;
    std::size_t texel_bytes_;
    GLuint texture_ = 0;
    int rows_ = 0;
};

}  // namespace lightlab
