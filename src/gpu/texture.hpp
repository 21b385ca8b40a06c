// 2D textures: repeat wrapping, mipmapped trilinear filtering.
#pragma once

#include "scene/image.hpp"

#include <epoxy/gl.h>

namespace lightlab {

class Texture {
public:
    Texture() = default;
    // Rows flipped so uv (0,0) is the image's bottom-left. `srgb`: the texels
    // are sRGB-encoded and GL decodes them to linear before filtering.
    explicit Texture(const Image& image, bool srgb = false);
    ~Texture();
    Texture(Texture&& o) noexcept { *this = std::move(o); }
    Texture& operator=(Texture&& o) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    void bind(GLuint unit) const;
    // GL_MAX_TEXTURE_SIZE of the current context: larger images must be
    // scaled down first (scene/image.hpp's resize_to_fit).
    static int max_side();
    GLuint id() const { return id_; }

private:
    GLuint id_ = 0;
};

}  // namespace lightlab
