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
#include <fstream>
#include <limits>
#include <system_error>
#include <vector>

namespace lightlab {

namespace {

// A PNG's chunks must each fit in the file. stb_image grows its buffer to
// an IDAT chunk's stated length before it reads it, so a file of a few
// bytes that claims a 1.2 GB chunk would allocate that much. Walked up to IEND; anything after it is ignored,
// as decoders do.
void check_png_chunks(const std::string& name, std::span<const std::uint8_t> bytes) {
    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) return;  // not a PNG
    std::size_t at = 8;
    while (at + 8 <= bytes.size()) {
        const std::uint32_t length = std::uint32_t(bytes[at]) << 24 | std::uint32_t(bytes[at + 1]) << 16 |
                                     std::uint32_t(bytes[at + 2]) << 8 | std::uint32_t(bytes[at + 3]);
        const bool iend = std::memcmp(&bytes[at + 4], "IEND", 4) == 0;
        if (length > bytes.size() - at - 8 || bytes.size() - at - 8 - length < 4)
            throw ImageError(name + ": not a readable image (a PNG chunk of " + std::to_string(length) +
                             " bytes runs past the end of the file)");
        if (iend) return;
        at += 12 + std::size_t(length);
    }
}

}  // namespace

Image load_image(const std::string& path) {
    std::error_code ec;
    std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) throw ImageError(path + ": cannot open: No such file or directory");
    if (std::filesystem::is_directory(st)) throw ImageError(path + ": is a directory, not an image");
    if (!std::filesystem::is_regular_file(st)) throw ImageError(path + ": not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw ImageError(path + ": cannot read: " + ec.message());
    if (size == 0) throw ImageError(path + ": empty file");
    if (size > std::uintmax_t(std::numeric_limits<int>::max())) throw ImageError(path + ": file too large for an image");
    // Read whole, then decoded as bytes in memory: one route, checked the same way.
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    std::ifstream in(path, std::ios::binary);
    if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
        throw ImageError(path + ": cannot read");
    return decode_image(path, bytes);
}

Image decode_image(const std::string& name, std::span<const std::uint8_t> bytes) {
    if (bytes.empty()) throw ImageError(name + ": empty file");
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max()))
        throw ImageError(name + ": file too large for an image");
    check_png_chunks(name, bytes);
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = int(bytes.size());
    int w = 0, h = 0, n = 0;
    // The header first, so that an enormous image is refused before it is decoded.
    if (!stbi_info_from_memory(data, size, &w, &h, &n)) {
        const char* why = stbi_failure_reason();
        throw ImageError(name + ": not a readable image (" + (why ? why : "unknown format") + ")");
    }
    // Debian's stb_image (git 2022-09-08) crashed decoding a 16-bit PNM (maxval
    // over 255): a read past a heap buffer inside libstb, found by
    // fuzz_texture_decode. Such files are refused instead.
    if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6') &&
        stbi_is_16_bit_from_memory(data, size))
        throw ImageError(name + ": not a readable image (a 16-bit PNM; save it with 8 bits per channel)");
    if (w > kMaxImageSide || h > kMaxImageSide || (long long)w * h > kMaxImagePixels)
        throw ImageError(name + ": image is " + std::to_string(w) + "x" + std::to_string(h) +
                         ", larger than the limit of " + std::to_string(kMaxImageSide) + " per side and " +
                         std::to_string(kMaxImagePixels >> 20) + " Mpx");
    unsigned char* pixels = stbi_load_from_memory(data, size, &w, &h, &n, 4);
    if (!pixels || w <= 0 || h <= 0) {
        stbi_image_free(pixels);
        const char* why = stbi_failure_reason();
        throw ImageError(name + ": cannot decode image (" + (why ? why : "unknown") + ")");
    }
    Image img(w, h, 4);
    std::memcpy(img.pixels.data(), pixels, img.pixels.size());
    stbi_image_free(pixels);
    return img;
}

std::string encode_png(const Image& image, const std::string& name) {
    if (image.empty()) throw ImageError(name + ": cannot write an empty image");
    // Level 2 instead of stb's 8: about 3x faster on a render, 10-20% larger
    // (measured in docs/performance.md); the PNG stays lossless.
    stbi_write_png_compression_level = 2;
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, image.channels, image.pixels.data(),
                                image.width * image.channels))
        throw ImageError(name + ": cannot write PNG (cannot encode the image)");
    return png;
}

void write_png(const Image& image, const std::string& path) {
    if (image.empty()) throw ImageError(path + ": cannot write an empty image");
    std::filesystem::path target(path);
    std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw ImageError(path + ": cannot write: folder " + dir.string() + " does not exist");
    const std::string png = encode_png(image, path);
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
