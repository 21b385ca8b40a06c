// Dear ImGui for one SDL window: the context, DejaVu Sans (ő and ű) at the
// display's pixel density, the SDL2 and OpenGL 3 backends; one per window,
// shared by the main window (app/window_app.cpp) and the exercise window
// (app/exercise_window.cpp), so both look and scale alike.
#pragma once

#include <string>

union SDL_Event;

namespace lightlab {

class SdlWindow;

class ImGuiSession {
public:
    // `font_error`: set when the UI font could not be loaded (ImGui's own
    // font is used instead, without ő and ű).
    explicit ImGuiSession(SdlWindow& window, std::string* font_error = nullptr);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;

    void process_event(const SDL_Event& e);
    void new_frame();  // the backends, then ImGui::NewFrame()
    void render();     // ImGui::Render(), then its draw data into the bound framebuffer

    // Text pasted into a browser page (web/shell.html: the system clipboard,
    // which SDL cannot read there), typed into the active text field at the
    // next frame where Ctrl (or Cmd) is up: ImGui 1.86 drops typed
    // characters while Ctrl is held, as it is when Ctrl+V pastes.
    static void paste_text(const std::string& text);
};

}  // namespace lightlab
