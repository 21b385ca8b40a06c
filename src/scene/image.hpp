// 8-bit images in memory: PNG/JPEG/... loading (stb_image), atomic PNG
// writing (stb_image_write), and the checker used when a texture is missing.
// Rows are stored top row first, as in the files.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab {

struct ImageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;  // 3 (RGB) or 4 (RGBA)
    std::vector<std::uint8_t> pixels;

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0) {}

    bool empty() const { return width == 0 || height == 0; }
    std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * channels]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * channels]; }
};

// Largest texture we accept from a file; bigger images are refused with a
// message before they are decoded (documented in docs/files.md).
constexpr int kMaxImageSide = 32768;  // above GPUs' limits: those are scaled (gpu/texture.hpp)
constexpr long long kMaxImagePixels = 64ll << 20;  // 64 Mpx = 256 MiB as RGBA

// Load any format stb_image reads (PNG, JPEG, TGA, BMP, ...; grey, grey +
// alpha, RGB, RGBA; any size), converted to RGBA. Throws ImageError
// "<path>: <reason>" and nothing else.
Image load_image(const std::string& path);

// The same checks and decoding from a file's bytes in memory (the texture
// fuzzer; a browser's file input). `name` names it in messages.
Image decode_image(const std::string& name, std::span<const std::uint8_t> bytes);

// Write a PNG atomically (scene/atomic_file.hpp), so a reader never sees a
// half-written file. Throws ImageError.
void write_png(const Image& image, const std::string& path);
// The PNG file's bytes, in memory (`lightlab grade`'s report embeds its
// pictures). Throws ImageError naming `name` for an empty image.
std::string encode_png(const Image& image, const std::string& name = "image");

// Scale down (box-filtered, stb_image_resize) so neither side exceeds
// `max_side`, keeping the aspect ratio; an image that fits is returned as is.
Image resize_to_fit(const Image& image, int max_side);

// A two-colour checkerboard (magenta/black), the visible fallback for a
// texture that cannot be loaded.
Image checker_image(int size = 64, int squares = 8);

// Bilinear sample with repeat wrapping, as GL_REPEAT + GL_LINEAR on the base
// level. uv (0,0) is the bottom-left of the image, as in OpenGL (the GPU
// upload flips rows to match). Returns RGBA in [0,1]; with `srgb_decode`
// each texel's RGB is decoded from sRGB before filtering, as GL does.
glm::vec4 sample_bilinear_repeat(const Image& image, glm::vec2 uv, bool srgb_decode = false);

}  // namespace lightlab
