// An SDL2 window with an OpenGL 3.3 core context: resizable, high-DPI aware
// (the drawable can have more pixels than the window has points), vsync on
// by default. Used by the interactive window (src/app/window_app.cpp).
// See also src/platform/egl_context.hpp, the headless twin: same few calls.
#pragma once

#include "platform/egl_context.hpp"  // ContextError

#include <string>

struct SDL_Window;

namespace lightlab {

struct WindowSize {
    int width = 0, height = 0;
};

class SdlWindow {
public:
    // Creates the window and context and makes it current; throws
    // ContextError (no display, no GL 3.3 core).
    SdlWindow(const std::string& title, int width, int height);
    ~SdlWindow();
    SdlWindow(const SdlWindow&) = delete;
    SdlWindow& operator=(const SdlWindow&) = delete;

    std::string renderer() const;  // GL_RENDERER

    WindowSize window_size() const;    // in window coordinates (mouse events use these)
    WindowSize drawable_size() const;  // in pixels (GL viewports use these)
    bool minimized() const;

    // Returns whether the driver accepted it (Xvfb's may refuse: harmless).
    bool set_vsync(bool on);
    bool vsync() const { return vsync_; }

    void swap();
    // Whether present_region() can be used now: X11 through GLX with
    // GLX_MESA_copy_sub_buffer (Mesa, llvmpipe included), and no vsync (a
    // region copy does not wait for the display, so a vsynced window keeps
    // swapping whole frames).
    bool can_present_region() const { return copy_sub_buffer_ && !vsync_; }
    // Shows the back buffer's rectangle (GL pixels, origin bottom-left); the
    // rest of the window keeps what it showed. For a frame where only that
    // part changed: on llvmpipe the window's panel costs about 1.5 ms a
    // frame to redraw, and a frame sent whole costs more to copy.
    void present_region(int x, int y, int width, int height);
    void set_title(const std::string& title);

    SDL_Window* handle() const { return window_; }
    void* gl_context() const { return context_; }

private:
    SDL_Window* window_ = nullptr;
    void* context_ = nullptr;
    bool vsync_ = false;
    bool copy_sub_buffer_ = false;
};

}  // namespace lightlab
