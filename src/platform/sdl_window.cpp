// SDL2 window + OpenGL 3.3 core context; in a browser (emscripten) the
// page's canvas with an OpenGL ES 3.0 (WebGL2) context (docs/web.md).
#include "platform/sdl_window.hpp"

#include "platform/driver_pin.hpp"

#include <SDL.h>
#include <epoxy/gl.h>
#ifndef __EMSCRIPTEN__
#include <epoxy/glx.h>
#endif

#include <cstdlib>
#include <cstring>

namespace lightlab {

SdlWindow::SdlWindow(const std::string& title, int width, int height) {
    // The window must not stop the desktop's compositor (SDL's default on X11).
    SDL_SetHint(SDL_HINT_VIDEO_X11_NET_WM_BYPASS_COMPOSITOR, "0");
    if (SDL_Init(SDL_INIT_VIDEO) != 0) throw ContextError(std::string("SDL: cannot open a window: ") + SDL_GetError());
#ifdef __EMSCRIPTEN__
    // WebGL2; the canvas keeps one pixel per CSS pixel (no high-DPI
    // scaling), so that its pixels are the views' own.
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
    const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE;
#else
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
#endif
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, flags);
    if (!window_) {
        std::string e = SDL_GetError();
        SDL_Quit();
        throw ContextError("SDL: cannot create the window: " + e);
    }
    context_ = SDL_GL_CreateContext(window_);
    if (!context_) {
        std::string e = SDL_GetError();
        SDL_DestroyWindow(window_);
        SDL_Quit();
        throw ContextError("SDL: cannot create an OpenGL context (3.3 core; WebGL2 in a browser): " + e);
    }
    SDL_GL_MakeCurrent(window_, context_);
#ifdef LIGHTLAB_LEAK_CHECKED
    pin_gl_driver();
#endif
    // Region presents: only where SDL drives GLX (not Wayland, not EGL on
    // X11), and not when the user turns them off for a comparison.
#ifndef __EMSCRIPTEN__
    const char* driver = SDL_GetCurrentVideoDriver();
    if (driver && std::strcmp(driver, "x11") == 0 && !std::getenv("LIGHTLAB_FULL_PRESENT")) {
        Display* dpy = glXGetCurrentDisplay();
        copy_sub_buffer_ = dpy && glXGetCurrentDrawable() &&
                           epoxy_has_glx_extension(dpy, DefaultScreen(dpy), "GLX_MESA_copy_sub_buffer");
    }
#endif
    set_vsync(true);
}

SdlWindow::~SdlWindow() {
    // The full teardown joins the driver's threads before exit; in sanitizer
    // builds the driver stays mapped (pinned in the constructor, see
    // driver_pin.hpp), so its allocations are still attributed to Mesa.
    if (context_) SDL_GL_DeleteContext(context_);
    if (window_) SDL_DestroyWindow(window_);
    SDL_Quit();
}

std::string SdlWindow::renderer() const {
    const GLubyte* r = glGetString(GL_RENDERER);
    return r ? reinterpret_cast<const char*>(r) : "unknown";
}

WindowSize SdlWindow::window_size() const {
    WindowSize s;
    SDL_GetWindowSize(window_, &s.width, &s.height);
    return s;
}

WindowSize SdlWindow::drawable_size() const {
    WindowSize s;
    SDL_GL_GetDrawableSize(window_, &s.width, &s.height);
    return s;
}

bool SdlWindow::minimized() const { return (SDL_GetWindowFlags(window_) & SDL_WINDOW_MINIMIZED) != 0; }

bool SdlWindow::set_vsync(bool on) {
    bool ok = SDL_GL_SetSwapInterval(on ? 1 : 0) == 0;
    vsync_ = ok ? on : SDL_GL_GetSwapInterval() != 0;
    return ok;
}

void SdlWindow::swap() { SDL_GL_SwapWindow(window_); }

void SdlWindow::present_region(int x, int y, int width, int height) {
    if (!copy_sub_buffer_) {
        swap();
        return;
    }
#ifndef __EMSCRIPTEN__
    glXCopySubBufferMESA(glXGetCurrentDisplay(), glXGetCurrentDrawable(), x, y, width, height);  // flushes first
#else
    (void)x, (void)y, (void)width, (void)height;  // copy_sub_buffer_ is never set in a browser
#endif
}

void SdlWindow::set_title(const std::string& title) { SDL_SetWindowTitle(window_, title.c_str()); }

}  // namespace lightlab
