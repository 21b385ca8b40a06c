// The background load's progress bar (see load_progress_bar.hpp).
#include "ui/load_progress_bar.hpp"

#include "ui/strings.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

namespace lightlab {

void draw_load_progress(const GeometryJob::Progress& p, std::size_t queued, float left, float top, float width) {
    ImGui::SetNextWindowPos(ImVec2(left + 8, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(120.0f, std::min(width - 16, 420.0f)), 0), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("##loading", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoInputs);
    const std::string name = p.path.empty() ? std::string("...") : std::filesystem::path(p.path).filename().string();
    ImGui::Text("%s %s", tr(StringId::LoadingModel), name.c_str());
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "%d%%", int(p.fraction * 100.0f));
    ImGui::ProgressBar(p.fraction, ImVec2(-1.0f, 0.0f), overlay);
    if (p.total > 1) ImGui::Text(tr(StringId::LoadingFiles), p.done, p.total);
    if (queued > 0) ImGui::Text(tr(StringId::LoadingQueued), int(queued));
    ImGui::End();
}

}  // namespace lightlab
