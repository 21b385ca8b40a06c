// The probe window (see probe_window.hpp).
#include "ui/probe_window.hpp"

#include "ui/overlay_panel.hpp"
#include "ui/scene_panel.hpp"
#include "ui/strings.hpp"

#include <imgui.h>

namespace lightlab {

void draw_probe_window(const ProbeWindowContent& content, bool unfold, float window_width, float window_height) {
    const float probe_width = 380.0f;
    // Below the views' labels (the split view's right label reaches the top-right corner).
    ImGui::SetNextWindowPos(ImVec2(window_width - probe_width - 8.0f, view_label_rows_height()), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(probe_width, window_height * 0.6f), ImGuiCond_FirstUseEver);
    // Folded until the first probe (its title bar is all that covers the scene), then opened.
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (unfold) ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
    if (ImGui::Begin(tr(StringId::PanelProbe), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::CollapsingHeader(tr(StringId::PanelOverlays), ImGuiTreeNodeFlags_DefaultOpen))
            draw_overlay_panel(content.overlays, content.debug_view);
        if (ImGui::CollapsingHeader(tr(StringId::PanelProbe), ImGuiTreeNodeFlags_DefaultOpen))
            draw_probe_panel(content.probe, content.gpu_pixel, content.probed_background);
    }
    ImGui::End();
}

}  // namespace lightlab
