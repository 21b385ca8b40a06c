// The shadow map window (see shadow_map_window.hpp).
#include "ui/shadow_map_window.hpp"

#include "ui/strings.hpp"

#include <imgui.h>

#include <cstdint>

namespace lightlab {

void draw_shadow_map_window(bool& open, unsigned texture_id) {
    ImGui::SetNextWindowSize(ImVec2(276.0f, 310.0f), ImGuiCond_FirstUseEver);
    if (ImGui::Begin(tr(StringId::ShadowMapView), &open, ImGuiWindowFlags_NoSavedSettings)) {
        if (texture_id != 0)
            ImGui::Image(ImTextureID(std::intptr_t(texture_id)), ImVec2(256.0f, 256.0f), ImVec2(0, 1),
                         ImVec2(1, 0));  // uploaded bottom row first
        else
            ImGui::TextWrapped("%s", tr(StringId::ShadowMapNone));
    }
    ImGui::End();
}

}  // namespace lightlab
