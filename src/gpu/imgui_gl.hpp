// Dear ImGui's OpenGL 3 backend (imgui_impl_opengl3) behind gpu calls, so
// that the window (app/window_app.cpp) and its cached UI layer
// (app/ui_layer.hpp) issue no GL call themselves. The ImGui context and
// the SDL2 platform backend stay with the window.
#pragma once

struct ImDrawData;

namespace lightlab {

// After ImGui::CreateContext(), with the GL context current; false if the
// backend did not start.
bool imgui_gl_init();
// Before ImGui::NewFrame() (makes the font texture on the first frame).
void imgui_gl_new_frame();
// The frame's draw data into the bound framebuffer.
void imgui_gl_render(ImDrawData* data);
// Before ImGui::DestroyContext().
void imgui_gl_shutdown();

}  // namespace lightlab
