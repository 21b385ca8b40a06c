// Embedded textures as content-named files (see embedded_texture.hpp).
#include "scene/embedded_texture.hpp"

#include "scene/atomic_file.hpp"
#include "scene/mesh_cache.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

// FNV-1a, 64 bits: a name that changes with the content (not a security hash).
std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

std::string hex(std::uint64_t v) {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
    return s;
}

// An extension from assimp's hint: lower-case letters and digits only (the
// hint comes from the file), "img" when there is none (stb_image sniffs the
// format from the bytes, not the name).
std::string extension_of(const std::string& hint) {
    std::string ext;
    for (char c : hint) {
        if (!std::isalnum(static_cast<unsigned char>(c))) break;
        ext += char(std::tolower(static_cast<unsigned char>(c)));
    }
    if (ext == "jpeg") ext = "jpg";
    return ext.empty() || ext.size() > 8 ? "img" : ext;
}

fs::path prepared_dir() {
    fs::path dir = embedded_texture_dir();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir, ec))
        throw EmbeddedTextureError("cannot create the folder for embedded textures " + dir.string() +
                                   (ec ? ": " + ec.message() : ""));
    return dir;
}

// Already written by an earlier load (same content, same name) and whole.
bool present(const fs::path& file, std::uintmax_t size) {
    std::error_code ec;
    return fs::is_regular_file(file, ec) && (size == 0 || fs::file_size(file, ec) == size);
}

}  // namespace

std::string embedded_texture_dir() {
    std::string cache = mesh_cache_dir();
    if (!cache.empty()) return (fs::path(cache) / "textures").string();
    std::error_code ec;
    fs::path tmp = fs::temp_directory_path(ec);
    if (ec) tmp = "/tmp";
    return (tmp / ("lightlab-" + std::to_string(getuid())) / "textures").string();
}

bool is_embedded_texture_path(const std::string& path) {
    return !path.empty() && fs::path(path).parent_path() == fs::path(embedded_texture_dir()) &&
           fs::path(path).filename().string().rfind("embedded-", 0) == 0;
}

std::string save_embedded_texture(const std::uint8_t* bytes, std::size_t size, const std::string& format_hint) {
    if (!bytes || size == 0) throw EmbeddedTextureError("embedded texture is empty");
    const fs::path file = prepared_dir() / ("embedded-" + hex(fnv1a(bytes, size)) + "." + extension_of(format_hint));
    if (present(file, size)) return file.string();
    try {
        write_file_atomically(file.string(), {reinterpret_cast<const char*>(bytes), size});
    } catch (const FileWriteError& e) {
        throw EmbeddedTextureError("cannot write " + file.string() + ": " + e.what());
    }
    return file.string();
}

std::string save_embedded_texture(const Image& image) {
    if (image.empty()) throw EmbeddedTextureError("embedded texture is empty");
    if (image.width > kMaxImageSide || image.height > kMaxImageSide ||
        (long long)image.width * image.height > kMaxImagePixels)
        throw EmbeddedTextureError("embedded texture of " + std::to_string(image.width) + "x" +
                                   std::to_string(image.height) + " is over the limit of " +
                                   std::to_string(kMaxImageSide) + " pixels a side / " +
                                   std::to_string(kMaxImagePixels >> 20) + " Mpx");
    std::uint64_t h = fnv1a(image.pixels.data(), image.pixels.size());
    const int dims[3] = {image.width, image.height, image.channels};
    h = fnv1a(reinterpret_cast<const std::uint8_t*>(dims), sizeof dims, h);
    const fs::path file = prepared_dir() / ("embedded-" + hex(h) + ".png");
    if (present(file, 0)) return file.string();
    try {
        write_png(image, file.string());  // atomic (image.hpp)
    } catch (const ImageError& e) {
        throw EmbeddedTextureError(e.what());
    }
    return file.string();
}

}  // namespace lightlab
