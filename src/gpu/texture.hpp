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
    // Nearest filtering from now on: an image shown pixel for pixel.
    void filter_nearest();
    // GL_MAX_TEXTURE_SIZE of the current context: larger images must be
    // scaled down first (scene/image.hpp's resize_to_fit).
    static int max_side();
    GLuint id() const { return id_; }

private:
    GLuint id_ = 0;
};

// One image in both decodings: linear (the sheet's pipeline) and
// sRGB-decoded (the sRGB view). The second is made the first time it is
// asked for, from the first's level 0 (the very same bytes): most runs show
// one decoding only, and each costs the image's size and a third more for
// its mipmaps. Making it leaves every texture binding as it was.
class TexturePair {
public:
    TexturePair() = default;
    explicit TexturePair(const Image& image);  // 3 or 4 channels
    const Texture& linear() const { return linear_; }
    const Texture& srgb() const;
    bool has_srgb() const { return srgb_.id() != 0; }  // made already (for tests)

private:
    Texture linear_;
    mutable Texture srgb_;
    int width_ = 0, height_ = 0, channels_ = 0;
};

}  // namespace lightlab
