// The GPU copy of a scene's objects, as Renderer::sync() uploads them from
// the AssetCache (scene/asset_cache.hpp): per part its mesh, material and
// textures, per object the parts' boxes for the draw order and the shadow
// map's bounds.
#pragma once

#include "gpu/mesh_buffer.hpp"
#include "gpu/texture.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <string>
#include <utility>
#include <vector>

namespace lightlab {

struct GpuPart {
    MeshBuffer mesh;
    Material material;
    const TexturePair* texture = nullptr;  // linear (the sheet's pipeline) or decoded from sRGB
    // Lighting maps: colour maps in both decodings, data maps linear.
    const TexturePair* diffuse_map = nullptr;
    const TexturePair* emission_map = nullptr;
    const Texture* specular_map = nullptr;
    const Texture* normal_map = nullptr;  // null: none
};

struct GpuObject {
    std::string key;  // the geometry_key it was uploaded for
    std::vector<GpuPart> parts;
    std::vector<glm::vec3> centres;                       // per part, object space
    std::vector<std::pair<glm::vec3, glm::vec3>> bounds;  // per part: object-space box
};

}  // namespace lightlab
