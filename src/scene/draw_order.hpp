// The order surfaces are drawn in, shared by the GPU renderer and the CPU
// reference so both blend alike: opaque parts first in scene order (depth
// writes on), then translucent ones (opacity < 1) from the farthest to the
// nearest by the distance of their bounding-box centre to the eye (depth
// writes off), the usual approximation that is exact for separate convex
// objects.
#pragma once

#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace lightlab {

struct DrawItem {
    std::size_t object;
    std::size_t part;
    bool translucent;
    float distance;  // eye to the part's world-space centre (translucent only)
};

// Object-space centre of a mesh's bounding box.
glm::vec3 bounding_box_centre(const Mesh& mesh);

// `centres[o][p]`: object o's part p bounding-box centre (object space);
// `opacity[o][p]` its material's opacity.
// Fills `out` (reusing its capacity: no allocation per frame once warm).
void draw_order(const Scene& scene, const std::vector<std::vector<glm::vec3>>& centres,
                const std::vector<std::vector<float>>& opacity, std::vector<DrawItem>& out);

}  // namespace lightlab
