// Textures stored inside model files (a .glb's bufferView images, glTF data
// URIs, FBX's embedded media) become ordinary image files: written once
// under the cache folder with a name made from their content, so the
// texture path (Renderer, CPU reference, limits, checker fallback) reads
// them like any other file and the mesh cache can name them.
// See also scene/model_loader.cpp (which finds them) and mesh_cache.hpp.
#pragma once

#include "scene/image.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace lightlab {

struct EmbeddedTextureError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Where they go: mesh_cache_dir()/textures, or, with the cache off or no
// home folder, a per-user folder under the system's temporary folder.
std::string embedded_texture_dir();

// The file for an encoded image (PNG, JPEG, ... bytes as found in the
// model); `format_hint` is assimp's extension hint ("png", "jpg"; may be
// empty). Returns the path of "<dir>/embedded-<hash>.<ext>", writing it
// atomically unless it is already there. Throws EmbeddedTextureError.
std::string save_embedded_texture(const std::uint8_t* bytes, std::size_t size, const std::string& format_hint);

// The same for decoded texels (written as PNG). The image must be within
// kMaxImageSide / kMaxImagePixels (image.hpp), else EmbeddedTextureError.
std::string save_embedded_texture(const Image& image);

// Whether `path` names a file in embedded_texture_dir() (the mesh cache
// checks such files still exist before it trusts a cached model).
bool is_embedded_texture_path(const std::string& path);

}  // namespace lightlab
