// The windows' shared piece (see window_session.hpp).
#include "app/window_session.hpp"

#include "gpu/screen_capture.hpp"
#include "platform/page_services.hpp"
#include "scene/image.hpp"

#include <exception>

namespace lightlab {

WindowSession::WindowSession(const std::string& title, int width, int height, bool timing, int max_frames)
    : window_(title, width, height), timing_(timing, max_frames) {}

void WindowSession::open_imgui(std::string* font_error) { imgui_.emplace(window_, font_error); }

bool WindowSession::write_screenshot(const std::string& path, WindowSize drawable, std::string* error) {
    try {
        write_png(read_back_buffer(drawable.width, drawable.height), path);
        return true;
    } catch (const std::exception& e) {  // ImageError: "path: why" (scene/image.hpp)
        if (error) *error = e.what();
        return false;
    }
}

void WindowSession::present() {
    window_.swap();
    page_status_frame(gl_renderer_);  // the page's <pre id="status"> (platform/page_services.hpp)
}

void WindowSession::present_region(int x, int y, int width, int height) {
    window_.present_region(x, y, width, height);
    page_status_frame(gl_renderer_);
}

}  // namespace lightlab
