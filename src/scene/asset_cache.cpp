// The CPU-side cache of a scene's meshes and texture images.
#include "scene/asset_cache.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace lightlab {

const Image& TextureCache::get(const std::string& path, std::vector<std::string>* warnings) {
    auto it = images_.find(path);
    if (it != images_.end()) return it->second;
    Image img;
    if (path.empty()) {
        img = Image(1, 1, 4);
        std::fill(img.pixels.begin(), img.pixels.end(), 255);
    } else {
        try {
            img = load_image(path);
        } catch (const ImageError& e) {
            if (warnings) warnings->push_back(std::string(e.what()) + " (showing a checker instead)");
            img = checker_image();
        }
    }
    return images_.emplace(path, std::move(img)).first->second;
}

const Image* TextureCache::find(const std::string& path) const {
    auto it = images_.find(path);
    return it == images_.end() ? nullptr : &it->second;
}

void TextureCache::keep_only(const std::vector<std::string>& paths) {
    for (auto it = images_.begin(); it != images_.end();)
        it = std::find(paths.begin(), paths.end(), it->first) != paths.end() ? std::next(it) : images_.erase(it);
}

std::vector<std::string> AssetCache::update(const Scene& scene, const GeometryProgress& progress) {
    // --- Geometry: everything new built first, so a failure changes nothing ---
    std::vector<std::string> warnings;
    std::vector<std::string> keys(scene.objects.size());
    std::vector<std::unique_ptr<ObjectGeometry>> fresh(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        keys[i] = geometry_key(scene, scene.objects[i]);
        if (i < keys_.size() && keys_[i] == keys[i]) continue;
        auto given = provided_.find(keys[i]);
        fresh[i] = std::make_unique<ObjectGeometry>(
            given != provided_.end() ? given->second : build_geometry(scene, scene.objects[i], progress));
    }
    provided_.clear();
    geometry_.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (fresh[i]) {
            warnings.insert(warnings.end(), fresh[i]->warnings.begin(), fresh[i]->warnings.end());
            geometry_[i] = std::move(*fresh[i]);
        } else {
            apply_scene_material(scene, scene.objects[i], geometry_[i]);  // the same geometry, edited material
        }
    }
    keys_ = std::move(keys);

    // --- Images: every path a part names, decoded once; the rest forgotten ---
    std::vector<std::string> used{""};  // white: the texture and map of parts without one
    for (const ObjectGeometry& g : geometry_)
        for (const Part& p : g.parts)
            for (const std::string* path : {&p.texture, &p.maps.diffuse, &p.maps.specular, &p.maps.emission,
                                            &p.maps.normal})
                if (std::find(used.begin(), used.end(), *path) == used.end()) used.push_back(*path);
    for (const std::string& path : used) textures_.get(path, &warnings);
    textures_.keep_only(used);
    return warnings;
}

const Image& AssetCache::image(const std::string& path) const {
    const Image* img = textures_.find(path);
    if (!img) throw std::out_of_range("AssetCache: no image decoded for \"" + path + "\" (update() first)");
    return *img;
}

}  // namespace lightlab
