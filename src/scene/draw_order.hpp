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

// Corner c (0 to 7: bit 0 picks x, bit 1 y, bit 2 z from hi, else lo) of
// the box [lo, hi].
inline glm::vec3 box_corner(const glm::vec3& lo, const glm::vec3& hi, int c) {
    return {c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z};
}

// `centres[o][p]`: object o's part p bounding-box centre (object space);
// `opacity[o][p]` its material's opacity.
// Fills `out` (reusing its capacity: no allocation per frame once warm).
void draw_order(const Scene& scene, const std::vector<std::vector<glm::vec3>>& centres,
                const std::vector<std::vector<float>>& opacity, std::vector<DrawItem>& out);

// The GPU's refinement: the opaque items (at the front of `items`)
// reordered nearest first, by the eye's distance to the farthest corner of
// each part's world-space box (`bounds[o][p]`, object space), so what is in
// front is drawn before what it hides and the depth test skips the hidden
// fragments' shading (on llvmpipe a fragment's shading is most of a frame).
// A ground plane, whose far corners are far, goes last. Depth-tested opaque
// parts give the same image in any order but for exact depth ties, so the
// CPU reference keeps scene order. Allocation-free; ties keep scene order.
void sort_opaque_front_to_back(const Scene& scene,
                               const std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>>& bounds,
                               std::vector<DrawItem>& items);

}  // namespace lightlab
