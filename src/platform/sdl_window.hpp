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
    void set_title(const std::string& title);

    SDL_Window* handle() const { return window_; }
    void* gl_context() const { return context_; }

private:
    SDL_Window* window_ = nullptr;
    void* context_ = nullptr;
    bool vsync_ = false;
};

}  // namespace lightlab
