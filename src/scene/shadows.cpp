// Shadow light choice and projections.
#include "scene/shadows.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lightlab {

int shadow_light_index(const Scene& scene, const ViewSettings& view) {
    if (!view.shadows) return -1;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (l.enabled && l.cast_shadows && l.type != LightType::Point) return int(i);
    }
    return -1;
}

namespace {
glm::vec3 any_up(const glm::vec3& d) {  // an up vector not parallel to d
    return std::abs(d.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
}
}  // namespace

glm::mat4 shadow_view_projection(const Light& light, const glm::vec3& centre, float radius) {
    radius = std::max(radius, 1e-3f);
    glm::vec3 d = glm::normalize(light.direction);
    if (light.type == LightType::Spot) {
        float far_plane = glm::length(light.position - centre) + radius;
        float near_plane = std::max(far_plane * 1e-3f, 0.02f);
        float fov = glm::radians(std::min(2.0f * light.outer_cone_degrees + 2.0f, 179.0f));
        return glm::perspective(fov, 1.0f, near_plane, far_plane) *
               glm::lookAt(light.position, light.position + d, any_up(d));
    }
    glm::vec3 eye = centre - d * (2.0f * radius);
    return glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f) *
           glm::lookAt(eye, centre, any_up(d));
}

glm::mat4 shadow_texture_matrix(const glm::mat4& view_projection) {
    glm::mat4 bias = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    return bias * view_projection;
}

}  // namespace lightlab
