// Image loading, atomic PNG writing and the checker fallback.
#include "scene/image.hpp"

#include "lighting/lighting.hpp"
#include "scene/atomic_file.hpp"

#include <stb_image.h>
#include <stb_image_resize.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

namespace lightlab {

namespace {

// The header check and decoding shared by files and bytes in memory: `info`
// and `load` are stb_image's file or memory entry points.
template <typename Info, typename Load>
Image decode_checked(const std::string& name, Info&& info, Load&& load) {
    int w = 0, h = 0, n = 0;
    // Check the header first so an enormous image is refused before it is decoded.
    if (!info(&w, &h, &n)) {
        const char* why = stbi_failure_reason();
        throw ImageError(name + ": not a readable image (" + (why ? why : "unknown format") + ")");
    }
    if (w > kMaxImageSide || h > kMaxImageSide || (long long)w * h > kMaxImagePixels)
        throw ImageError(name + ": image is " + std::to_string(w) + "x" + std::to_string(h) +
                         ", larger than the limit of " + std::to_string(kMaxImageSide) + " per side and " +
                         std::to_string(kMaxImagePixels >> 20) + " Mpx");
    unsigned char* data = load(&w, &h, &n);
    if (!data || w <= 0 || h <= 0) {
        stbi_image_free(data);
        const char* why = stbi_failure_reason();
        throw ImageError(name + ": cannot decode image (" + (why ? why : "unknown") + ")");
    }
    Image img(w, h, 4);
    std::memcpy(img.pixels.data(), data, img.pixels.size());
    stbi_image_free(data);
    return img;
}

}  // namespace

Image load_image(const std::string& path) {
    std::error_code ec;
    std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) throw ImageError(path + ": cannot open: No such file or directory");
    if (std::filesystem::is_directory(st)) throw ImageError(path + ": is a directory, not an image");
    if (!std::filesystem::is_regular_file(st)) throw ImageError(path + ": not a regular file");
    if (std::filesystem::file_size(path, ec) == 0 && !ec) throw ImageError(path + ": empty file");
    return decode_checked(
        path, [&](int* w, int* h, int* n) { return stbi_info(path.c_str(), w, h, n); },
        [&](int* w, int* h, int* n) { return stbi_load(path.c_str(), w, h, n, 4); });
}

Image decode_image(const std::string& name, std::span<const std::uint8_t> bytes) {
    if (bytes.empty()) throw ImageError(name + ": empty file");
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max()))
        throw ImageError(name + ": file too large for an image");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = int(bytes.size());
    return decode_checked(
        name, [&](int* w, int* h, int* n) { return stbi_info_from_memory(data, size, w, h, n); },
        [&](int* w, int* h, int* n) { return stbi_load_from_memory(data, size, w, h, n, 4); });
}

void write_png(const Image& image, const std::string& path) {
    if (image.empty()) throw ImageError(path + ": cannot write an empty image");
    std::filesystem::path target(path);
    std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw ImageError(path + ": cannot write: folder " + dir.string() + " does not exist");
    // Level 2 instead of stb's 8: about 3x faster on a render, 10-20% larger
    // (measured in docs/performance.md); the PNG stays lossless.
    stbi_write_png_compression_level = 2;
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, image.channels, image.pixels.data(),
                                image.width * image.channels))
        throw ImageError(path + ": cannot write PNG (cannot encode the image)");
    try {
        write_file_atomically(path, png);
    } catch (const FileWriteError& e) {
        throw ImageError(path + ": cannot write: " + e.what());
    }
}

Image resize_to_fit(const Image& image, int max_side) {
    if (image.empty() || max_side < 1 || (image.width <= max_side && image.height <= max_side)) return image;
    double s = double(max_side) / std::max(image.width, image.height);
    int w = std::clamp(int(std::lround(image.width * s)), 1, max_side);
    int h = std::clamp(int(std::lround(image.height * s)), 1, max_side);
    Image out(w, h, image.channels);
    if (!stbir_resize_uint8(image.pixels.data(), image.width, image.height, 0, out.pixels.data(), w, h, 0,
                            image.channels))
        throw ImageError("cannot scale a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " image");
    return out;
}

Image checker_image(int size, int squares) {
    Image img(size, size, 4);
    int cell = std::max(1, size / squares);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            bool on = ((x / cell) + (y / cell)) % 2 == 0;
            std::uint8_t* p = img.at(x, y);
            p[0] = on ? 255 : 0;
            p[1] = 0;
            p[2] = on ? 255 : 0;
            p[3] = 255;
        }
    return img;
}

glm::vec4 sample_bilinear_repeat(const Image& image, glm::vec2 uv, bool srgb_decode) {
    auto texel = [&](int x, int y) {
        x = ((x % image.width) + image.width) % image.width;
        y = ((y % image.height) + image.height) % image.height;
        const std::uint8_t* p = image.at(x, image.height - 1 - y);  // GL row 0 is the bottom row
        glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
        for (int i = 0; i < std::min(image.channels, 4); ++i) c[i] = p[i] / 255.0f;
        if (image.channels < 3) c = glm::vec4(glm::vec3(c.r), image.channels == 2 ? c.g : 1.0f);
        if (srgb_decode)
            for (int i = 0; i < 3; ++i) c[i] = srgb_to_linear(c[i]);
        return c;
    };
    // GL's linear filter: texel centres at (i + 0.5) / size.
    float s = uv.x * image.width - 0.5f;
    float t = uv.y * image.height - 0.5f;
    int x0 = int(std::floor(s));
    int y0 = int(std::floor(t));
    float fx = s - x0, fy = t - y0;
    glm::vec4 a = glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx);
    glm::vec4 b = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx);
    return glm::mix(a, b, fy);
}

}  // namespace lightlab
