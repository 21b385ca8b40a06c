// Camera and transform maths of the scene structs (their enums' names: enum_names.cpp).
#include "scene/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace lightlab {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
}

glm::mat4 Transform::world() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    if (rotate_degrees != 0.0f && glm::length(rotate_axis) > 0.0f)
        m = glm::rotate(m, glm::radians(rotate_degrees), glm::normalize(rotate_axis));
    return glm::scale(m, scale);
}

glm::mat4 normal_matrix(const glm::mat4& world) { return glm::transpose(glm::inverse(world)); }

std::string Scene::resolve(const std::string& path) const {
    if (path.empty()) return path;
    std::filesystem::path p(path);
    if (p.is_absolute() || base_dir.empty()) return p.string();
    return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

void animate_lights(Scene& scene, float seconds) {
    const std::size_t n = std::min(scene.lights.size(), scene.light_animations.size());
    for (std::size_t i = 0; i < n; ++i) {
        const LightAnimation& a = scene.light_animations[i];
        if (!a.enabled) continue;
        Light& l = scene.lights[i];
        const float turn = glm::radians(a.degrees_per_second * seconds);
        if (l.type == LightType::Point) {
            glm::vec2 from(l.position.x - a.centre.x, l.position.z - a.centre.z);
            // Counter-clockwise seen from above (+y): from +x towards -z.
            float angle = (glm::length(from) > 0.0f ? std::atan2(-from.y, from.x) : 0.0f) + turn;
            l.position = a.centre + a.radius * glm::vec3(std::cos(angle), 0.0f, -std::sin(angle));
        } else {
            l.direction = glm::vec3(glm::rotate(glm::mat4(1.0f), turn, glm::vec3(0, 1, 0)) * glm::vec4(l.direction, 0.0f));
        }
    }
}

}  // namespace lightlab
