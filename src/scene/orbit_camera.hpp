// Camera maths for the window, pure and testable without one: an orbit
// camera (yaw/pitch/distance around a target, as Blender's viewport and the
// three.js editor) and a fly camera (position + yaw/pitch, the course
// framework's WASD camera). Both produce a lightlab::Camera.
// See also src/app/camera_input.hpp, the SDL glue that calls these, and
// tests/cpu/test_orbit_camera.cpp.
#pragma once

#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace lightlab {

// A sphere that holds an object, for framing it.
struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
};

// Yaw turns around the world's +y axis (0 degrees: the eye on +z of the
// target, looking down -z); pitch lifts the eye above the target's horizon.
class OrbitCamera {
public:
    static constexpr float kMaxPitchDegrees = 89.0f;  // never exactly up: lookAt needs a horizon
    static constexpr float kMinDistance = 0.05f;
    static constexpr float kMaxDistance = 500.0f;

    OrbitCamera() = default;
    // Take eye, target, fov and planes from a scene camera; reset() returns here.
    explicit OrbitCamera(const Camera& start);

    void orbit(float yaw_degrees, float pitch_degrees);  // pitch clamped to +-kMaxPitchDegrees
    // Multiply the distance by factor^steps (steps > 0 move closer), clamped.
    void zoom(float steps, float factor = 0.9f);
    // Move the target (and eye) in the view plane by a drag of (dx, dy)
    // pixels in a viewport `viewport_height` pixels tall, so the point under
    // the cursor at the target's depth stays under the cursor.
    void pan(float dx_pixels, float dy_pixels, float viewport_height);
    // Centre on the sphere and back off until it fits the view's smaller field.
    void frame(const BoundingSphere& sphere, float aspect);
    void reset();

    Camera camera() const;  // the scene camera for this state
    glm::vec3 eye() const;

    glm::vec3 target{0.0f};
    float yaw_degrees = 0.0f;
    float pitch_degrees = 0.0f;
    float distance = 10.0f;

private:
    Camera start_;  // fov, planes and the pose reset() returns to
};

// Keys held this frame; the glue fills it, the maths moves by it.
struct FlyKeys {
    bool forward = false, back = false, left = false, right = false;  // W S A D
    bool down = false, up = false;                                      // Q E
    bool slow = false;                                                  // Shift: a quarter speed
};

class FlyCamera {
public:
    static constexpr float kMaxPitchDegrees = 89.0f;

    FlyCamera() = default;
    explicit FlyCamera(const Camera& start);  // looks where the scene camera looks

    // Move for `seconds` at `speed` units per second (a quarter with slow);
    // forward follows the view direction, Q/E move along world y.
    void move(const FlyKeys& keys, float seconds, float speed);
    // Mouse look: turn by a drag of (dx, dy) pixels at `degrees_per_pixel`.
    void look(float dx_pixels, float dy_pixels, float degrees_per_pixel = 0.25f);
    void reset();

    glm::vec3 forward() const;  // unit view direction
    Camera camera() const;

    glm::vec3 position{0.0f, 5.0f, 10.0f};
    float yaw_degrees = 0.0f;    // 0: looking down -z
    float pitch_degrees = 0.0f;  // > 0: looking up

private:
    Camera start_;
};

// The bounding sphere of a mesh's positions after `world` (the centre of
// their box, the radius to the farthest). Empty input gives radius 1 at the origin.
BoundingSphere bounding_sphere(const std::vector<glm::vec3>& positions_world);

// The bounding sphere of a scene object in world space, from the meshes
// build_geometry makes of it. Throws GeometryError (a model file that cannot be read).
BoundingSphere object_bounds(const Scene& scene, const Object& object);
// The same from geometry already built for the object (the window's copy:
// framing a big model must not load it again).
BoundingSphere object_bounds(const Object& object, const ObjectGeometry& geometry);

}  // namespace lightlab
