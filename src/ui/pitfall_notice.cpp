// The pitfall split's notice (see pitfall_notice.hpp).
#include "ui/pitfall_notice.hpp"

#include <imgui.h>

namespace lightlab {

int draw_pitfall_notices(float x, float bottom, float width, const std::vector<PitfallNotice>& notices,
                         NoticePoint* first_button) {
    if (notices.empty()) return -1;
    int clicked = -1;
    ImGui::SetNextWindowPos({x, bottom}, ImGuiCond_Always, {0.0f, 1.0f});  // anchored at its bottom-left
    ImGui::SetNextWindowSize({width, 0.0f});  // as tall as its lines
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f, 8.0f});
    ImGui::Begin("##pitfall_notices", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing);
    for (std::size_t i = 0; i < notices.size(); ++i) {
        ImGui::PushID(int(i));
        if (ImGui::Button(notices[i].button.c_str())) clicked = int(i);
        if (i == 0 && first_button) {
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            *first_button = {0.5f * (a.x + b.x), 0.5f * (a.y + b.y)};
        }
        ImGui::TextWrapped("%s", notices[i].sentence.c_str());
        ImGui::PopID();
    }
    ImGui::End();
    ImGui::PopStyleVar();
    return clicked;
}

}  // namespace lightlab
