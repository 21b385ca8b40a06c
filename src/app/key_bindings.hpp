// The window's keys as one table: the key, whether it needs Ctrl, what it
// does, and the line docs/controls.md shows for it. The window dispatches
// pressed keys from it (app/window_app.cpp), the fly camera reads its held
// keys from it (app/camera_input.cpp), `lightlab keys` prints it, and
// tests/cli/keys_documented.sh checks docs/controls.md against that print.
#pragma once

#include "scene/orbit_camera.hpp"

#include <SDL.h>

#include <array>
#include <span>
#include <string>

namespace lightlab {

enum class KeyAction {
    // Pressed: one SDL_KEYDOWN does it.
    Quit,
    ShadingFlat, ShadingGouraud, ShadingPhong,
    TermsA, TermsAD, TermsADS,
    ToggleGrid,
    ToggleCameraMode,
    FrameSelection,
    ResetCamera,
    TogglePanel,
    Screenshot,
    Save,
    FocusLoadField,
    ReloadShaders,
    ToggleWireframe,
    ProbeUnderMouse,
    // Held: the fly camera reads them each frame (scene/orbit_camera.hpp's FlyKeys).
    FlyForward, FlyLeft, FlyBack, FlyRight, FlyDown, FlyUp, FlySlow,
};

struct KeyBinding {
    KeyAction action;
    SDL_Keycode key = SDLK_UNKNOWN;  // pressed: the key by its label (SDL_KEYDOWN's keysym.sym)
    bool ctrl = false;               // pressed: only with Ctrl held (without: any modifiers)
    std::array<SDL_Scancode, 2> held{};  // held: the key by its place, whatever the keyboard layout
    const char* name = "";           // as docs/controls.md writes it: "G", "Ctrl+S", "F12"
    const char* description = "";

    bool is_held() const { return held[0] != SDL_SCANCODE_UNKNOWN; }
};

// Every binding, in the order docs/controls.md lists them.
std::span<const KeyBinding> key_bindings();

// The pressed binding of a key with modifiers `mod`; nullptr: none.
const KeyBinding* find_pressed_key(SDL_Keycode key, Uint16 mod);

// The fly camera's held keys in `keyboard` (SDL_GetKeyboardState()).
FlyKeys held_fly_keys(const Uint8* keyboard);

// The table as docs/controls.md's "Keys" table: a header and one row per
// binding ("| `NAME` | DESCRIPTION |"), each line ending in a newline.
std::string key_table_markdown();

}  // namespace lightlab
