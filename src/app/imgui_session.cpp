// ImGui for one window (see imgui_session.hpp).
#include "app/imgui_session.hpp"

#include "gpu/imgui_gl.hpp"
#include "platform/page_services.hpp"
#include "platform/sdl_window.hpp"
#include "ui/ui_font.hpp"

#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>

namespace lightlab {

ImGuiSession::ImGuiSession(SdlWindow& window, std::string* font_error) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsDark();
    // Pixels per point: 2 on a high-DPI display, where the font is made at
    // twice the size and drawn at half the scale, so it stays sharp.
    const float pixel_scale = float(window.drawable_size().width) / float(std::max(1, window.window_size().width));
    const float font_scale = std::max(1.0f, pixel_scale);
    std::string error;
    if (load_ui_font(15.0f * font_scale, &error)) io.FontGlobalScale = 1.0f / font_scale;
    else if (font_error) *font_error = error;
    ImGui_ImplSDL2_InitForOpenGL(window.handle(), window.gl_context());
#ifdef __EMSCRIPTEN__
    io.SetClipboardTextFn = [](void*, const char* text) { page_copy_text(text); };  // SDL's copy and the system's
#endif
    imgui_gl_init();
}

ImGuiSession::~ImGuiSession() {
    imgui_gl_shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiSession::process_event(const SDL_Event& e) { ImGui_ImplSDL2_ProcessEvent(&e); }

namespace {
std::string& pending_paste() {
    static std::string text;  // one ImGui context per window, one window per page
    return text;
}
}  // namespace

void ImGuiSession::paste_text(const std::string& text) { pending_paste() += text; }

void ImGuiSession::new_frame() {
    imgui_gl_new_frame();
    ImGui_ImplSDL2_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (!pending_paste().empty() && !io.KeyCtrl && !io.KeySuper) {
        io.AddInputCharactersUTF8(pending_paste().c_str());
        pending_paste().clear();
    }
    ImGui::NewFrame();
}

void ImGuiSession::render() {
    ImGui::Render();
    imgui_gl_render(ImGui::GetDrawData());
}

}  // namespace lightlab
