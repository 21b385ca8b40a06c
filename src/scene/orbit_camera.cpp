// Orbit and fly camera maths (see orbit_camera.hpp). Angles in degrees at
// the interface, radians inside; y is up everywhere.
#include "scene/orbit_camera.hpp"

#include "scene/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {

constexpr glm::vec3 kWorldUp{0.0f, 1.0f, 0.0f};

// Unit vector from the target to the eye for a yaw/pitch pair.
glm::vec3 orbit_direction(float yaw_degrees, float pitch_degrees) {
    float yaw = glm::radians(yaw_degrees), pitch = glm::radians(pitch_degrees);
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

// Wrap into (-180, 180] so long drags do not lose float precision.
float wrap_degrees(float a) {
    a = std::fmod(a, 360.0f);
    if (a > 180.0f) a -= 360.0f;
    if (a <= -180.0f) a += 360.0f;
    return a;
}

}  // namespace

// ---------------------------------------------------------------------------
// Orbit
// ---------------------------------------------------------------------------

OrbitCamera::OrbitCamera(const Camera& start) : start_(start) { reset(); }

void OrbitCamera::reset() {
    target = start_.target;
    glm::vec3 offset = start_.eye - start_.target;
    distance = std::clamp(glm::length(offset), kMinDistance, kMaxDistance);
    glm::vec3 d = offset / glm::max(glm::length(offset), 1e-12f);
    pitch_degrees = std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f))), -kMaxPitchDegrees,
                               kMaxPitchDegrees);
    yaw_degrees = glm::degrees(std::atan2(d.x, d.z));
}

void OrbitCamera::orbit(float yaw_delta, float pitch_delta) {
    yaw_degrees = wrap_degrees(yaw_degrees + yaw_delta);
    pitch_degrees = std::clamp(pitch_degrees + pitch_delta, -kMaxPitchDegrees, kMaxPitchDegrees);
}

void OrbitCamera::zoom(float steps, float factor) {
    distance = std::clamp(distance * std::pow(factor, steps), kMinDistance, kMaxDistance);
}

void OrbitCamera::pan(float dx_pixels, float dy_pixels, float viewport_height) {
    if (!(viewport_height > 0.0f)) return;
    glm::vec3 forward = -orbit_direction(yaw_degrees, pitch_degrees);
    glm::vec3 right = glm::normalize(glm::cross(forward, kWorldUp));
    glm::vec3 up = glm::cross(right, forward);
    // World units per pixel on the plane through the target, facing the eye.
    float units_per_pixel = 2.0f * distance * std::tan(glm::radians(start_.fov_y_degrees) / 2.0f) / viewport_height;
    // The scene follows the cursor: the target moves against the drag.
    target += (-dx_pixels * right + dy_pixels * up) * units_per_pixel;
}

void OrbitCamera::frame(const BoundingSphere& sphere, float aspect) {
    target = sphere.centre;
    float half_fov_y = glm::radians(start_.fov_y_degrees) / 2.0f;
    float half_fov_x = std::atan(std::tan(half_fov_y) * std::max(aspect, 1e-3f));
    float half = std::min(half_fov_y, half_fov_x);
    distance = std::clamp(sphere.radius / std::sin(half), kMinDistance, kMaxDistance);  // tangent to the sphere
}

glm::vec3 OrbitCamera::eye() const { return target + distance * orbit_direction(yaw_degrees, pitch_degrees); }

Camera OrbitCamera::camera() const {
    Camera c = start_;
    c.target = target;
    c.eye = eye();
    c.up = kWorldUp;
    c.far_plane = std::max(start_.far_plane, distance * 3.0f);  // a framed far object stays in range
    return c;
}

// ---------------------------------------------------------------------------
// Fly
// ---------------------------------------------------------------------------

FlyCamera::FlyCamera(const Camera& start) : start_(start) { reset(); }

void FlyCamera::reset() {
    position = start_.eye;
    glm::vec3 f = start_.target - start_.eye;
    f /= glm::max(glm::length(f), 1e-12f);
    pitch_degrees = std::clamp(glm::degrees(std::asin(std::clamp(f.y, -1.0f, 1.0f))), -kMaxPitchDegrees,
                               kMaxPitchDegrees);
    yaw_degrees = glm::degrees(std::atan2(-f.x, -f.z));
}

glm::vec3 FlyCamera::forward() const {
    float yaw = glm::radians(yaw_degrees), pitch = glm::radians(pitch_degrees);
    return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

void FlyCamera::move(const FlyKeys& keys, float seconds, float speed) {
    glm::vec3 f = forward();
    glm::vec3 right = glm::normalize(glm::cross(f, kWorldUp));
    glm::vec3 step(0.0f);
    if (keys.forward) step += f;
    if (keys.back) step -= f;
    if (keys.right) step += right;
    if (keys.left) step -= right;
    if (keys.up) step += kWorldUp;
    if (keys.down) step -= kWorldUp;
    if (glm::length(step) == 0.0f) return;
    // Diagonals are not faster than straight moves.
    position += glm::normalize(step) * speed * (keys.slow ? 0.25f : 1.0f) * seconds;
}

void FlyCamera::look(float dx_pixels, float dy_pixels, float degrees_per_pixel) {
    yaw_degrees = wrap_degrees(yaw_degrees - dx_pixels * degrees_per_pixel);  // drag right: turn right
    pitch_degrees =
        std::clamp(pitch_degrees - dy_pixels * degrees_per_pixel, -kMaxPitchDegrees, kMaxPitchDegrees);
}

Camera FlyCamera::camera() const {
    Camera c = start_;
    c.eye = position;
    c.target = position + forward();
    c.up = kWorldUp;
    return c;
}

// ---------------------------------------------------------------------------

BoundingSphere bounding_sphere(const std::vector<glm::vec3>& points) {
    if (points.empty()) return {};
    Box box;
    for (const glm::vec3& p : points) box.add(p);
    BoundingSphere s{box.centre(), 0.0f};
    for (const glm::vec3& p : points) s.radius = std::max(s.radius, glm::length(p - s.centre));
    if (!(s.radius > 0.0f)) s.radius = 0.5f;  // a single point: frame a small region around it
    return s;
}

BoundingSphere object_bounds(const Scene& scene, const Object& object) {
    return object_bounds(object, build_geometry(scene, object));
}

BoundingSphere object_bounds(const Object& object, const ObjectGeometry& geometry) {
    const glm::mat4 world = object.transform.world();
    std::vector<glm::vec3> points;
    for (const Part& part : geometry.parts)
        for (const Vertex& v : part.mesh.vertices) points.push_back(glm::vec3(world * glm::vec4(v.position, 1.0f)));
    return bounding_sphere(points);
}

}  // namespace lightlab
