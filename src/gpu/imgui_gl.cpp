// ImGui's GL backend (see imgui_gl.hpp).
#include "gpu/imgui_gl.hpp"

#include <backends/imgui_impl_opengl3.h>  // with imgui.h

namespace lightlab {

bool imgui_gl_init() { return ImGui_ImplOpenGL3_Init("#version 330 core"); }

void imgui_gl_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }

void imgui_gl_render(ImDrawData* data) { ImGui_ImplOpenGL3_RenderDrawData(data); }

void imgui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }

}  // namespace lightlab
