// What the main window (app/window_app.cpp) and the exercise window
// (app/exercise_window.cpp) share: the SDL window, its ImGui session,
// screenshots of the back buffer, --timing, and the frame on screen with
// the page's status after it (platform/page_services.hpp).
#pragma once

#include "app/frame_timing.hpp"
#include "app/imgui_session.hpp"
#include "platform/sdl_window.hpp"

#include <optional>
#include <string>

namespace lightlab {

class WindowSession {
public:
    // Opens the window (throws ContextError); ImGui comes with open_imgui().
    WindowSession(const std::string& title, int width, int height, bool timing, int max_frames);
    ~WindowSession() { imgui_.reset(); }  // ImGui's GL objects go while the context is there

    // ImGui with its font; separate so a window can make GL objects of its
    // own first (the main window's GL debug output). `font_error` as ImGuiSession's.
    void open_imgui(std::string* font_error);

    SdlWindow& window() { return window_; }
    const SdlWindow& window() const { return window_; }
    ImGuiSession& imgui() { return *imgui_; }
    FrameTiming& timing() { return timing_; }
    const FrameTiming& timing() const { return timing_; }
    const std::string& gl_renderer() const { return gl_renderer_; }

    // The back buffer, `drawable` pixels (the frame as drawn; call before
    // present), as a PNG at `path`; on failure false and `error` set to one
    // line naming the file.
    bool write_screenshot(const std::string& path, WindowSize drawable, std::string* error);

    // The frame on screen, whole or only a rectangle of it (SdlWindow::present_region),
    // then the page's status.
    void present();
    void present_region(int x, int y, int width, int height);

private:
    SdlWindow window_;
    std::optional<ImGuiSession> imgui_;
    FrameTiming timing_;
    const std::string gl_renderer_ = window_.renderer();
};

}  // namespace lightlab
