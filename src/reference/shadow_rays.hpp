// Exact shadows for the CPU reference: a ray from the shaded point towards
// the shadow-casting light, tested against every opaque triangle. The GPU
// uses a shadow map instead (src/gpu/shadow_pass.cpp); the two agree away from
// shadow edges, which the map's resolution and filtering soften.
#pragma once

#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace lightlab {

class ShadowRays {
public:
    // Collects the world-space triangles of every opaque part.
    ShadowRays(const Scene& scene, const std::vector<ObjectGeometry>& geometry);

    // 1 if nothing opaque lies between `position_world` and the light, else 0.
    float visibility(const Light& light, const glm::vec3& position_world) const;

private:
    std::vector<glm::vec3> corners_;  // three per triangle
    float epsilon_ = 1e-4f;           // scaled to the scene: skips the surface the ray starts on
};

}  // namespace lightlab
