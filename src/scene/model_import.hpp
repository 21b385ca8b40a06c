// The model loaders' shared steps (scene/model_loader.hpp): the checks a
// file meets before any importer sees it, the checks on what an importer
// read (totals, colours, shininess), the clean-up every imported mesh goes
// through, and the one-line error contract. load_model (model_loader.cpp)
// runs them around the import itself, which each build supplies: assimp in
// its own process on the desktop (model_import_assimp.cpp,
// importer_process.cpp), tinyobjloader / tinygltf in the page in a browser
// (model_loader_web.cpp, docs/web.md); both hand their result over as an
// ImportedModel.
#pragma once

#include "scene/model_loader.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

// What an importer gives us, copied into our types: the part of loading
// that runs in the importer (on the desktop, its own process).
struct ImportedModel {
    ObjectGeometry geometry;
    std::vector<std::uint8_t> had_normals;  // per part: the file's normals are usable
    std::size_t points_or_lines = 0;
};

// --- The import itself: one backend per build ---
// From the file at `path`: on the desktop in the importer process unless
// options.isolate_importer is false.
ImportedModel import_model_file(const std::string& path, const ModelOptions& options);
// From the file's bytes, in this process; `name`'s extension tells the format.
ImportedModel import_model_bytes(const std::string& name, std::span<const std::uint8_t> bytes,
                                 const ModelOptions& options);
// Which files this build's backend reads: assimp's formats, or only OBJ and
// glTF (the browser's); the panel's hint says so.
enum class ModelFormats { Assimp, ObjAndGltf };
ModelFormats model_formats();

// --- What an importer read, checked the same for every backend ---
// The totals against the limits (scene/scene_limits.hpp), before anything is copied.
void check_model_totals(const std::string& path, std::size_t meshes, std::size_t vertices, std::size_t faces);
// A file's colour as a reflectance: each channel clamped to [0, 1]; a NaN
// or infinite one is the fallback's.
glm::vec3 reflectance(glm::vec3 colour, glm::vec3 fallback);
// A file's specular exponent when it is positive and finite, at most
// kMaxShininess; else the fallback.
float shininess_or(float exponent, float fallback);

// A library's message on one line ("unknown error" when empty).
std::string one_line(std::string s);

// Throws LoadCancelled when options.cancel is set.
void throw_if_cancelled(const std::string& path, const ModelOptions& options);

// ".obj" for "a/B.OBJ"; empty without an extension.
std::string lower_extension(const std::string& path);

// A model's size in bytes: not empty, not over kMaxModelFileBytes (`name` in the message).
void check_byte_count(const std::string& name, std::uintmax_t bytes);

// The file exists, is a regular readable file, not empty, not over kMaxModelFileBytes.
void check_file(const std::string& path);

// Formats whose header declares counts (PLY, OFF, STL): refused when the
// counts are over the limits or more than the file could hold. `head` is
// the file's first 4 KiB; `has_end_header` tells whether a PLY header ends.
void check_declared_counts(const std::string& path, std::string_view head, std::uintmax_t bytes,
                           const std::function<bool()>& has_end_header);
void check_declared_counts(const std::string& path);

// Bad triangles dropped, winding made consistent, missing normals made,
// the fit to the unit box; warnings added; throws when nothing is left.
ObjectGeometry clean_up(const std::string& path, const ModelOptions& options, ImportedModel imported,
                        ModelStats& stats);

// The documented contract: a GeometryError naming the file, whatever went wrong.
template <typename Load>
ObjectGeometry guarded(const std::string& path, ModelStats* stats, Load&& load) {
    ModelStats local;
    ModelStats& s = stats ? *stats : local;
    s = {};
    try {
        return load(s);
    } catch (const GeometryError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw GeometryError(path + ": too large to load (out of memory)");
    } catch (const std::exception& e) {
        throw GeometryError(path + ": cannot read model (" + one_line(e.what()) + ")");
    }
}


}  // namespace lightlab
