// Camera input glue (see camera_input.hpp).
#include "app/camera_input.hpp"

#include "app/key_bindings.hpp"

#include <SDL.h>

namespace lightlab {

CameraController::CameraController(const Camera& start) { restart(start); }

void CameraController::restart(const Camera& start) {
    orbit_ = OrbitCamera(start);
    fly_ = FlyCamera(start);
    orbit_drag_ = pan_drag_ = false;
}

bool CameraController::handle_event(const SDL_Event& e, bool ui_wants_mouse, float viewport_height) {
    switch (e.type) {
        case SDL_MOUSEBUTTONDOWN:
            if (ui_wants_mouse) return false;
            if (e.button.button == SDL_BUTTON_LEFT) orbit_drag_ = true;
            else if (e.button.button == SDL_BUTTON_RIGHT || e.button.button == SDL_BUTTON_MIDDLE) pan_drag_ = true;
            else return false;
            return true;
        case SDL_MOUSEBUTTONUP:  // always seen, so a drag never sticks
            if (e.button.button == SDL_BUTTON_LEFT) orbit_drag_ = false;
            if (e.button.button == SDL_BUTTON_RIGHT || e.button.button == SDL_BUTTON_MIDDLE) pan_drag_ = false;
            return false;
        case SDL_MOUSEMOTION: {
            if (!orbit_drag_ && !pan_drag_) return false;
            float dx = float(e.motion.xrel), dy = float(e.motion.yrel);
            if (orbit_drag_) {
                if (mode_ == CameraMode::Orbit) orbit_.orbit(-dx * orbit_degrees_per_pixel, dy * orbit_degrees_per_pixel);
                else fly_.look(dx, dy);
            } else if (mode_ == CameraMode::Orbit) {
                orbit_.pan(dx, dy, viewport_height);
            }
            return true;
        }
        case SDL_MOUSEWHEEL:
            if (ui_wants_mouse) return false;
            if (mode_ == CameraMode::Orbit) orbit_.zoom(float(e.wheel.y));
            else fly_.position += fly_.forward() * float(e.wheel.y) * fly_speed * 0.25f;
            return true;
        default: return false;
    }
}

void CameraController::update(float seconds, bool ui_wants_keyboard) {
    if (mode_ == CameraMode::Orbit) {
        if (auto_orbit && !orbit_drag_) orbit_.orbit(auto_orbit_degrees_per_second * seconds, 0.0f);
        return;
    }
    if (ui_wants_keyboard) return;
    const Uint8* k = SDL_GetKeyboardState(nullptr);
    const FlyKeys keys = held_fly_keys(k);  // W A S D Q E, Shift (app/key_bindings.hpp)
    // Ctrl+S must save, not also step back.
    if (k[SDL_SCANCODE_LCTRL] || k[SDL_SCANCODE_RCTRL]) return;
    fly_.move(keys, seconds, fly_speed);
}

void CameraController::toggle_mode() {
    Camera now = camera();
    if (mode_ == CameraMode::Orbit) {
        FlyCamera from(now);  // look where the orbit camera looks, from its eye
        fly_.position = from.position;
        fly_.yaw_degrees = from.yaw_degrees;
        fly_.pitch_degrees = from.pitch_degrees;
        mode_ = CameraMode::Fly;
    } else {
        // Orbit a point ahead at the last orbit distance.
        now.target = now.eye + fly_.forward() * orbit_.distance;
        OrbitCamera from(now);
        orbit_.target = from.target;
        orbit_.yaw_degrees = from.yaw_degrees;
        orbit_.pitch_degrees = from.pitch_degrees;
        orbit_.distance = from.distance;
        mode_ = CameraMode::Orbit;
    }
}

void CameraController::reset() {
    orbit_.reset();
    fly_.reset();
}

void CameraController::frame(const BoundingSphere& sphere, float aspect) {
    if (mode_ == CameraMode::Fly) toggle_mode();
    orbit_.frame(sphere, aspect);
}

Camera CameraController::camera() const { return mode_ == CameraMode::Orbit ? orbit_.camera() : fly_.camera(); }

}  // namespace lightlab
