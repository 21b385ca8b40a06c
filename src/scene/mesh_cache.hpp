// A cache of processed model files, so loading the same big OBJ again skips
// assimp: load_model_cached() wraps load_model() (model_loader.hpp) and keeps
// its result in a binary file under $XDG_CACHE_HOME/lightlab (or
// ~/.cache/lightlab), keyed by the model's absolute path, size and
// modification time: editing or replacing the file invalidates it. Written
// atomically (a temporary file, then rename), so a reader never sees half a
// cache file; a damaged or foreign cache file is ignored and rewritten.
// Not seen: edits to a material (.mtl) or texture file alone; touch the model
// file, or set LIGHTLAB_MESH_CACHE=off to bypass the cache.
#pragma once

#include "scene/geometry.hpp"
#include "scene/model_loader.hpp"

#include <string>

namespace lightlab {

// load_model(path), through the cache. `from_cache` (optional) tells whether
// the cache answered. Throws GeometryError as load_model does; a cache that
// cannot be written is not an error.
// `options` that change the result (fit, crease angle) are part of the key;
// the progress callback is called only when the file is really imported; a
// cached load returns the clean-up warnings the import gave.
ObjectGeometry load_model_cached(const std::string& path, const ModelOptions& options = {},
                                 bool* from_cache = nullptr);

// The folder cache files go to; empty when there is none (no $HOME) or the
// cache is switched off.
std::string mesh_cache_dir();

}  // namespace lightlab
