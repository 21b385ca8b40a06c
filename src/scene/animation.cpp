// Posing animated scenes.
#include "scene/animation.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace lightlab {

glm::mat4 world_at(const Object& o, double t) {
    const Transform& tr = o.transform;
    glm::mat4 m = glm::translate(glm::mat4(1.0f), tr.translate);
    if (o.spin.degrees_per_second != 0.0f && glm::length(o.spin.axis) > 0.0f) {
        double degrees = std::fmod(double(o.spin.degrees_per_second) * t, 360.0);
        m = glm::rotate(m, glm::radians(float(degrees)), glm::normalize(o.spin.axis));
    }
    if (tr.rotate_degrees != 0.0f && glm::length(tr.rotate_axis) > 0.0f)
        m = glm::rotate(m, glm::radians(tr.rotate_degrees), glm::normalize(tr.rotate_axis));
    return glm::scale(m, tr.scale);
}

bool is_animated(const Scene& scene) {
    for (const Object& o : scene.objects)
        if (o.spin.degrees_per_second != 0.0f) return true;
    return false;
}

Scene posed(const Scene& scene, double t) {
    Scene s = scene;
    for (Light& l : s.lights) {
        if (l.follow.empty()) continue;
        for (const Object& o : scene.objects) {
            if (o.name != l.follow) continue;
            glm::mat4 w = world_at(o, t);
            l.position = glm::vec3(w * glm::vec4(l.position, 1.0f));
            glm::vec3 d = glm::vec3(w * glm::vec4(l.direction, 0.0f));
            if (glm::length(d) > 0.0f) l.direction = d;
            break;
        }
        l.follow.clear();  // now in world space
    }
    for (Object& o : s.objects) {
        if (o.spin.degrees_per_second == 0.0f) continue;
        // Fold the spin into one axis-angle rotation: the Transform has one.
        glm::mat4 w = world_at(o, t);
        glm::mat3 r(w);
        for (int i = 0; i < 3; ++i) r[i] /= o.transform.scale[i];
        glm::quat q = glm::quat_cast(r);
        float angle = glm::degrees(glm::angle(q));
        glm::vec3 axis = glm::axis(q);
        o.transform.rotate_degrees = angle;
        o.transform.rotate_axis = glm::length(axis) > 0.0f ? axis : glm::vec3(0, 1, 0);
        o.spin.degrees_per_second = 0.0f;
    }
    return s;
}

}  // namespace lightlab
