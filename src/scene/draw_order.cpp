// Opaque first, then translucent back to front.
#include "scene/draw_order.hpp"

#include <algorithm>
#include <limits>

namespace lightlab {

glm::vec3 bounding_box_centre(const Mesh& mesh) {
    if (mesh.vertices.empty()) return glm::vec3(0.0f);
    return bounds(mesh).centre();
}

void draw_order(const Scene& scene, const std::vector<std::vector<glm::vec3>>& centres,
                const std::vector<std::vector<float>>& opacity, std::vector<DrawItem>& out) {
    out.clear();
    for (int pass = 0; pass < 2; ++pass)  // opaque, then translucent
        for (std::size_t o = 0; o < centres.size() && o < scene.objects.size(); ++o)
            for (std::size_t p = 0; p < centres[o].size(); ++p) {
                bool translucent = opacity[o][p] < 1.0f;
                if (translucent != (pass == 1)) continue;
                float distance = 0.0f;
                if (translucent) {
                    glm::vec3 c = glm::vec3(scene.objects[o].transform.world() * glm::vec4(centres[o][p], 1.0f));
                    distance = glm::length(c - scene.camera.eye);
                }
                out.push_back({o, p, translucent, distance});
            }
    // Far to near; insertion sort: stable (ties keep scene order) and
    // allocation-free, and translucent parts are few.
    auto first = std::find_if(out.begin(), out.end(), [](const DrawItem& d) { return d.translucent; });
    for (auto it = first; it != out.end(); ++it)
        for (auto j = it; j != first && (j - 1)->distance < j->distance; --j) std::iter_swap(j, j - 1);
}

void sort_opaque_front_to_back(const Scene& scene,
                               const std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>>& bounds,
                               std::vector<DrawItem>& items) {
    auto end = std::find_if(items.begin(), items.end(), [](const DrawItem& d) { return d.translucent; });
    for (auto it = items.begin(); it != end; ++it) {
        const glm::mat4 world = scene.objects[it->object].transform.world();
        const auto& [lo, hi] = bounds[it->object][it->part];
        float farthest = 0.0f;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 w = glm::vec3(world * glm::vec4(box_corner(lo, hi, c), 1.0f));
            farthest = std::max(farthest, glm::length(w - scene.camera.eye));
        }
        it->distance = farthest;
    }
    std::sort(items.begin(), end, [](const DrawItem& a, const DrawItem& b) {
        if (a.distance != b.distance) return a.distance < b.distance;
        return a.object != b.object ? a.object < b.object : a.part < b.part;  // scene order
    });
}

}  // namespace lightlab
