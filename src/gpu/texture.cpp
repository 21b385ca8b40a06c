// Texture upload.
#include "gpu/texture.hpp"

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
    glGenerateMipmap(GL_TEXTURE_2D);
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

int Texture::max_side() {
    GLint side = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &side);
    return side > 0 ? side : 1024;  // the minimum GL 3.3 guarantees
}

void Texture::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, id_);
}

}  // namespace lightlab
