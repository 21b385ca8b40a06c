// ImGui's GL backend (see imgui_gl.hpp).
#include "gpu/imgui_gl.hpp"

#include "gpu/gl_features.hpp"

#include <backends/imgui_impl_opengl3.h>  // with imgui.h

namespace lightlab {

// ImGui's own shaders take the context's GLSL version (gpu/gl_features.hpp).
bool imgui_gl_init() { return ImGui_ImplOpenGL3_Init(gl_is_es() ? "#version 300 es" : "#version 330 core"); }

void imgui_gl_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }

void imgui_gl_render(ImDrawData* data) { ImGui_ImplOpenGL3_RenderDrawData(data); }

void imgui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }

}  // namespace lightlab
