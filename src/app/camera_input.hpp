// SDL input -> camera calls: the glue between the window's events and the
// pure camera maths of src/scene/orbit_camera.hpp. Nothing here is maths;
// everything here is which button or key does what (docs/controls.md).
#pragma once

#include "scene/orbit_camera.hpp"
#include "scene/scene.hpp"

union SDL_Event;

namespace lightlab {

enum class CameraMode { Orbit, Fly };

class CameraController {
public:
    explicit CameraController(const Camera& start);
    void restart(const Camera& start);  // a new scene: its camera becomes the start

    // Mouse: left-drag orbits (fly: looks), wheel zooms, right/middle-drag
    // pans. Ignored when the UI has the mouse. Returns whether it was used.
    bool handle_event(const SDL_Event& e, bool ui_wants_mouse, float viewport_height);
    // WASD/QE/Shift in fly mode (unless the UI has the keyboard), auto-orbit.
    void update(float seconds, bool ui_wants_keyboard);

    void toggle_mode();  // C: orbit <-> fly, from where the camera is
    void reset();        // Home
    void frame(const BoundingSphere& sphere, float aspect);  // F (switches to orbit)

    Camera camera() const;
    CameraMode mode() const { return mode_; }

    bool auto_orbit = false;
    float auto_orbit_degrees_per_second = 20.0f;
    float fly_speed = 3.0f;                  // units per second
    float orbit_degrees_per_pixel = 0.3f;

private:
    CameraMode mode_ = CameraMode::Orbit;
    OrbitCamera orbit_;
    FlyCamera fly_;
    bool orbit_drag_ = false, pan_drag_ = false;
};

}  // namespace lightlab
