// The windows' SDL events of one frame (the frame loops: app/window_app.cpp,
// app/exercise_window.cpp).
// ImGui 1.86 reads key state once per frame: a key pressed and released
// within one slow frame (llvmpipe, a script) would be lost, so such a
// release waits for the next frame.
#pragma once

#include <SDL.h>

#include <cstddef>
#include <vector>

namespace lightlab {

class FrameEvents {
public:
    // Starts a frame: the releases held back last frame come first.
    void begin_frame();
    // The next event of this frame; false when there is none left.
    bool next(SDL_Event& e);

private:
    std::vector<SDL_Event> deferred_, batch_;
    std::vector<SDL_Scancode> pressed_now_;
    std::size_t next_ = 0;
};

}  // namespace lightlab
