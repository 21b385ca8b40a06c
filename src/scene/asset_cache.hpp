// The one CPU-side cache of what a scene's files decode into: each object's
// meshes and materials (build_geometry, scene/geometry.hpp; model files
// through scene/mesh_cache.hpp) and the texture images its parts name.
// The GPU renderer uploads from it (Renderer::sync, gpu/renderer.hpp); the
// probe, the overlays and the CPU reference read the same meshes and
// images. Model and image files are opened here, nowhere above this layer.
#pragma once

#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>
#include <vector>

namespace lightlab {

// Decoded textures by resolved path ("" is white; an unreadable file is the
// checker, with a warning). Keep one across calls to skip decoding again.
class TextureCache {
public:
    // Decodes on first use. `warnings` (optional) hears "<path>: <reason>
    // (showing a checker instead)" when the file cannot be read.
    const Image& get(const std::string& path, std::vector<std::string>* warnings = nullptr);
    // Already decoded; null otherwise.
    const Image* find(const std::string& path) const;
    void clear() { images_.clear(); }  // after a texture file changed
    // Forget every image whose path is not in `paths` (sorted or not).
    void keep_only(const std::vector<std::string>& paths);

private:
    std::map<std::string, Image> images_;
};

class AssetCache {
public:
    // Bring the geometry up to date with `scene`: rebuilt only where an
    // object's geometry_key changed, materials refreshed every time (they
    // are edited live), the images every part names decoded. Builds
    // everything new before replacing anything: on a GeometryError (naming
    // the file) the cache is as it was. Returns warnings, one line each
    // (a model's clean-up, a texture shown as a checker). Images no part
    // uses any more are forgotten. `progress` hears about model files.
    std::vector<std::string> update(const Scene& scene, const GeometryProgress& progress = {});

    // Geometry built elsewhere (the window's background load,
    // scene/geometry_job.hpp) for objects whose geometry_key is `key`: the
    // next update() uses it instead of building it, then forgets it.
    void provide(const std::string& key, ObjectGeometry geometry) { provided_[key] = std::move(geometry); }

    // Per object of the scene last updated: its meshes and materials, and
    // the geometry key they were built for.
    const std::vector<ObjectGeometry>& geometry() const { return geometry_; }
    const std::vector<std::string>& keys() const { return keys_; }

    // The decoded image of a path some part names (update() decoded it).
    // Throws std::out_of_range for one it did not.
    const Image& image(const std::string& path) const;
    // The images, for the CPU reference and the probe (ReferenceOptions::textures).
    TextureCache& textures() { return textures_; }

private:
    std::map<std::string, ObjectGeometry> provided_;
    std::vector<std::string> keys_;
    std::vector<ObjectGeometry> geometry_;
    TextureCache textures_;
};

}  // namespace lightlab
