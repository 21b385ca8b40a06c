// Shadow rays against all opaque triangles (Moller-Trumbore).
#include "reference/shadow_rays.hpp"

#include <cmath>
#include <limits>

namespace lightlab {

ShadowRays::ShadowRays(const Scene& scene, const std::vector<ObjectGeometry>& geometry) {
    Box box;
    for (std::size_t o = 0; o < geometry.size() && o < scene.objects.size(); ++o) {
        const glm::mat4 world = scene.objects[o].transform.world();
        for (const Part& part : geometry[o].parts) {
            if (!casts_shadow(part.material)) continue;
            for (std::uint32_t index : part.mesh.indices) {
                glm::vec3 p = glm::vec3(world * glm::vec4(part.mesh.vertices[index].position, 1.0f));
                corners_.push_back(p);
                box.add(p);
            }
        }
    }
    if (!corners_.empty()) epsilon_ = std::max(1e-5f, 1e-4f * glm::length(box.size()));
}

float ShadowRays::visibility(const Light& light, const glm::vec3& p) const {
    glm::vec3 dir;
    float t_max;
    if (light.type == LightType::Directional) {
        dir = -glm::normalize(light.direction);
        t_max = std::numeric_limits<float>::infinity();
    } else {
        glm::vec3 d = light.position - p;
        t_max = glm::length(d);
        dir = d / t_max;
    }
    for (std::size_t i = 0; i + 2 < corners_.size(); i += 3) {
        const glm::vec3 &a = corners_[i], &b = corners_[i + 1], &c = corners_[i + 2];
        glm::vec3 e1 = b - a, e2 = c - a;
        glm::vec3 h = glm::cross(dir, e2);
        float det = glm::dot(e1, h);
        if (std::abs(det) < 1e-12f) continue;  // parallel
        float inv = 1.0f / det;
        glm::vec3 s = p - a;
        float u = glm::dot(s, h) * inv;
        if (u < 0.0f || u > 1.0f) continue;
        glm::vec3 q = glm::cross(s, e1);
        float v = glm::dot(dir, q) * inv;
        if (v < 0.0f || u + v > 1.0f) continue;
        float t = glm::dot(e2, q) * inv;
        if (t > epsilon_ && t < t_max) return 0.0f;
    }
    return 1.0f;
}

}  // namespace lightlab
