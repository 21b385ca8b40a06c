// A 1D array of texels for shaders: the light data and the cluster lists.
// Two routes, chosen once per context (gl_has_texture_buffers()):
//   - desktop GL: a texture buffer (samplerBuffer), read with
//     texelFetch(s, i). On llvmpipe a fetch from it costs well under half
//     of one from a 2D texture, and the 256-light frame is mostly fetches
//     (docs/performance.md, "Light lists").
//   - OpenGL ES 3.0 / WebGL2, which has no texture buffers: a 2D texture in
//     rows of `row` texels, texel i at (i % row, i / row). The caller picks a
//     row that suits its reads, so the shader's index maths stays cheap:
//     a light's 6 texels are one row, the cluster lists one depth slice a
//     row, the light indices rows of kRow (a power of two: a mask and a
//     shift).
// The shaders pick the same route by TEXTURE_BUFFERS (gpu/program_variants:
// texture_list_defines(); shaders/lighting.glsl light_texel,
// shaders/light_clusters.glsl).
#pragma once

#include <epoxy/gl.h>

#include <cstddef>

namespace lightlab {

class TextureBuffer {
public:
    static constexpr int kRowShift = 12;
    static constexpr int kRow = 1 << kRowShift;  // the default row (BUFFER_ROW, BUFFER_ROW_SHIFT in GLSL)

    // `bytes` of storage (0: none yet), read as texels of `format`
    // (GL_RGBA32F, GL_RG32UI or GL_R32UI); `row` texels a row in the 2D route.
    TextureBuffer(GLenum format, std::size_t bytes, int row = kRow);
    ~TextureBuffer();
    TextureBuffer(const TextureBuffer&) = delete;
    TextureBuffer& operator=(const TextureBuffer&) = delete;

    // New storage of at least `bytes`, contents undefined.
    void allocate(std::size_t bytes);
    // `bytes` from `data` at the start of the storage.
    void write(const void* data, std::size_t bytes);
    // The texture on `unit`; GL_TEXTURE0 active afterwards.
    void bind(GLint unit) const;

    // Texels an array of kRow-texel rows can hold in this context.
    static std::size_t max_texels();

private:
    void allocate_rows(std::size_t texels);
    void write_rows(const unsigned char* data, std::size_t texels);

    GLenum format_;
    std::size_t texel_bytes_;
    int row_;
    bool buffered_;  // the texture buffer route
    GLuint texture_ = 0;
    GLuint buffer_ = 0;  // the texture buffer's storage
    int rows_ = 0;       // the 2D route's rows
};

}  // namespace lightlab
