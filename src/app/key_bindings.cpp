// The window's key table (see key_bindings.hpp).
#include "app/key_bindings.hpp"

namespace lightlab {

namespace {

using A = KeyAction;

constexpr KeyBinding press(A action, SDL_Keycode key, const char* name, const char* description) {
    return {action, key, false, {}, name, description};
}
constexpr KeyBinding ctrl(A action, SDL_Keycode key, const char* name, const char* description) {
    return {action, key, true, {}, name, description};
}
constexpr KeyBinding held(A action, SDL_Scancode a, SDL_Scancode b, const char* name, const char* description) {
    return {action, SDLK_UNKNOWN, false, {a, b}, name, description};
}
constexpr SDL_Scancode kNone = SDL_SCANCODE_UNKNOWN;

constexpr KeyBinding kBindings[] = {
    press(A::ShadingFlat, SDLK_1, "1", "shading: flat"),
    press(A::ShadingGouraud, SDLK_2, "2", "shading: Gouraud"),
    press(A::ShadingPhong, SDLK_3, "3", "shading: Phong"),
    press(A::TermsA, SDLK_4, "4", "terms: ambient (a)"),
    press(A::TermsAD, SDLK_5, "5", "terms: + diffuse (ad)"),
    press(A::TermsADS, SDLK_6, "6", "terms: + specular (ads)"),
    press(A::ToggleGrid, SDLK_g, "G",
          "the 3x3 comparison grid (rows flat / Gouraud / Phong, columns a / ad / ads) on and off"),
    press(A::ToggleCameraMode, SDLK_c, "C", "orbit camera <-> fly camera, from where the camera is"),
    press(A::FrameSelection, SDLK_f, "F",
          "frame the selected object (the whole scene when none is selected); switches to orbit"),
    press(A::ResetCamera, SDLK_HOME, "Home", "reset the camera to the scene file's"),
    held(A::FlyForward, SDL_SCANCODE_W, kNone, "W", "fly camera, held: forward (forward follows the view direction)"),
    held(A::FlyLeft, SDL_SCANCODE_A, kNone, "A", "fly camera, held: left"),
    held(A::FlyBack, SDL_SCANCODE_S, kNone, "S", "fly camera, held: back"),
    held(A::FlyRight, SDL_SCANCODE_D, kNone, "D", "fly camera, held: right"),
    held(A::FlyDown, SDL_SCANCODE_Q, kNone, "Q", "fly camera, held: down (along world y)"),
    held(A::FlyUp, SDL_SCANCODE_E, kNone, "E", "fly camera, held: up (along world y)"),
    held(A::FlySlow, SDL_SCANCODE_LSHIFT, SDL_SCANCODE_RSHIFT, "Shift", "fly camera, held: a quarter of the speed"),
    press(A::TogglePanel, SDLK_TAB, "Tab", "hide / show the panel (labels and messages stay)"),
    press(A::Screenshot, SDLK_F12, "F12",
          "screenshot of the window as `lightlab-YYYYMMDD-HHMMSS.png` in the current folder (path shown in the "
          "panel and on stderr)"),
    ctrl(A::Save, SDLK_s, "Ctrl+S", "save the scene back to its file (atomic: a temporary file, then rename)"),
    ctrl(A::FocusLoadField, SDLK_o, "Ctrl+O", "focus the panel's load field; `Enter` loads the path typed there"),
    ctrl(A::ReloadShaders, SDLK_r, "Ctrl+R",
         "recompile the shaders now (they also recompile by themselves when a file under `shaders/` changes, "
         "checked every 0.5 s)"),
    press(A::Quit, SDLK_ESCAPE, "Esc", "quit (closing the window quits too)"),
    press(A::ToggleWireframe, SDLK_F1, "F1", "wireframe over the views on and off"),
    press(A::ProbeUnderMouse, SDLK_p, "P", "probe the pixel under the mouse (as a click)"),
};

bool held_down(const KeyBinding& b, const Uint8* keyboard) {
    for (SDL_Scancode s : b.held)
        if (s != SDL_SCANCODE_UNKNOWN && keyboard[s]) return true;
    return false;
}

}  // namespace

std::span<const KeyBinding> key_bindings() { return kBindings; }

const KeyBinding* find_pressed_key(SDL_Keycode key, Uint16 mod) {
    const bool ctrl_held = (mod & KMOD_CTRL) != 0;
    for (const KeyBinding& b : kBindings)
        if (!b.is_held() && b.key == key && (!b.ctrl || ctrl_held)) return &b;
    return nullptr;
}

FlyKeys held_fly_keys(const Uint8* keyboard) {
    FlyKeys keys;
    for (const KeyBinding& b : kBindings) {
        if (!b.is_held() || !held_down(b, keyboard)) continue;
        switch (b.action) {
            case A::FlyForward: keys.forward = true; break;
            case A::FlyLeft: keys.left = true; break;
            case A::FlyBack: keys.back = true; break;
            case A::FlyRight: keys.right = true; break;
            case A::FlyDown: keys.down = true; break;
            case A::FlyUp: keys.up = true; break;
            case A::FlySlow: keys.slow = true; break;
            default: break;
        }
    }
    return keys;
}

std::string key_table_markdown() {
    std::string table = "| key | does |\n|---|---|\n";
    for (const KeyBinding& b : kBindings) table += std::string("| `") + b.name + "` | " + b.description + " |\n";
    return table;
}

}  // namespace lightlab
