// The exercise window's ImGui (see exercise_panel.hpp).
#include "app/exercise_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace lightlab {

namespace {

std::string rgb_text(const std::uint8_t* p) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "(%d, %d, %d)", p[0], p[1], p[2]);
    return buf;
}

std::string vec_text(const glm::vec3& v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
    return buf;
}

ImTextureID imgui_texture(const Texture& t) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.id())); }

void draw_checklist(const Exercise& exercise, Language language, ExercisePanelState& st, ExercisePanelRequests& rq) {
    const CheckReport& report = *st.report;
    for (std::size_t i = 0; i < report.steps.size() && i < exercise.steps.size(); ++i) {
        const StepResult& s = report.steps[i];
        const ExerciseStep& step = exercise.steps[i];
        ImGui::PushID(int(i));
        ImGui::TextColored(s.passed ? ImVec4{0.4f, 0.9f, 0.4f, 1.0f} : ImVec4{1.0f, 0.4f, 0.4f, 1.0f}, "%s",
                           s.passed ? "[ok]" : "[XX]");
        ImGui::SameLine();
        if (ImGui::Selectable(step.title.in(language).c_str(), st.selected_step == step.id) && !s.passed) {
            st.selected_step = step.id;
            st.marker.reset();
            if (s.failure.empty()) {  // judged: its worst scene and pixel
                rq.scene = s.scene;
                if (s.diff.x >= 0) st.marker = std::array<int, 2>{s.diff.x, s.diff.y};
            }
            rq.step_selected = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", step.hint.in(language).c_str());
        if (!s.passed && st.selected_step == step.id)
            ImGui::TextWrapped("%s", step_message(exercise, s, language).c_str());
        ImGui::PopID();
    }
}

// The marked pixel: both colours, and the reference's terms there.
void draw_marked_pixel(const ExerciseViews& views, const std::array<int, 2>& at) {
    const int x = at[0], y = at[1];
    ImGui::Text("pixel (%d, %d)", x, y);
    ImGui::Text("student   %s", rgb_text(views.student().at(x, y)).c_str());
    ImGui::Text("reference %s", rgb_text(views.reference().at(x, y)).c_str());
    const ProbeEvaluation& p = views.probe()->at_point;
    ImGui::Text("n  %s", vec_text(p.normal).c_str());
    ImGui::Text("e  %s", vec_text(p.to_eye).c_str());
    ImGui::Text("La*Ka  %s", vec_text(p.ambient).c_str());
    if (!p.lights.empty()) {
        const LightContribution& c = p.lights[0].terms;
        ImGui::Text("l  %s", vec_text(c.to_light).c_str());
        ImGui::Text("di %.4f   si %.4f", c.di, c.si);
        ImGui::Text("diffuse  %s", vec_text(c.diffuse).c_str());
        ImGui::Text("specular %s", vec_text(c.specular).c_str());
    }
    ImGui::Text("sum  %s", vec_text(p.lit).c_str());
}

}  // namespace

ExercisePanelRequests draw_exercise_panel(const Exercise& exercise, Language language, ExercisePanelState& st,
                                          ExerciseScene& shown, const ExerciseViews* views, float width,
                                          float height) {
    ExercisePanelRequests rq;
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({width, height});
    ImGui::Begin("Exercise", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped("%s", exercise.title.in(language).c_str());
    if (st.checking) ImGui::TextDisabled("checking...");
    else if (!st.status.empty()) ImGui::TextWrapped("%s", st.status.c_str());
    if (st.report)
        for (const ShaderMessage& m : st.report->log)
            ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "%s%s: %s", m.file.c_str(),
                               m.line ? (":" + std::to_string(m.line)).c_str() : "", m.message.c_str());
    ImGui::Separator();
    if (st.report) draw_checklist(exercise, language, st, rq);
    if (st.marker && views && views->probe()) {
        ImGui::Separator();
        draw_marked_pixel(*views, *st.marker);
    }
    ImGui::Separator();
    if (ImGui::BeginCombo("scene", exercise.scenes[st.scene].name.c_str())) {
        for (std::size_t k = 0; k < exercise.scenes.size(); ++k)
            if (ImGui::Selectable(exercise.scenes[k].name.c_str(), k == st.scene)) {
                rq.scene = k;
                st.marker.reset();
            }
        ImGui::EndCombo();
    }
    Light& light = shown.scene.lights[0];
    if (light.type == LightType::Directional) rq.light_moved |= ImGui::DragFloat3("light direction", &light.direction.x, 0.02f);
    else rq.light_moved |= ImGui::DragFloat3("light position", &light.position.x, 0.02f);
    rq.reset = ImGui::Button("reset camera and light");
    ImGui::PushTextWrapPos(0.0f);  // wrapped at the panel's edge, never cut
    ImGui::TextDisabled("drag the views to turn the camera, wheel to zoom, right-drag to pan");
    ImGui::PopTextWrapPos();
    ImGui::End();
    return rq;
}

void draw_exercise_views(const ExerciseViews& views, const std::optional<std::array<int, 2>>& marker, float left,
                         float width, float height) {
    const float W = float(views.width()), H = float(views.height());
    const float scale = std::max(1.0f, std::floor(std::min((width - 40.0f) / (3.0f * W), (height - 60.0f) / H)));
    ImGui::SetNextWindowPos({left, 0});
    ImGui::SetNextWindowSize({width, height});
    ImGui::Begin("views", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                       ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoInputs);
    const char* captions[3] = {"student", "reference", "difference"};
    for (int v = 0; v < 3; ++v) {
        if (v) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::TextUnformatted(captions[v]);
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        if (const Texture* t = views.texture(ExerciseViews::View(v)))
            ImGui::Image(imgui_texture(*t), {W * scale, H * scale}, {0, 1}, {1, 0});
        if (marker) {  // a square around the marked pixel
            const ImVec2 a{origin.x + float((*marker)[0]) * scale - 3, origin.y + float((*marker)[1]) * scale - 3};
            ImGui::GetWindowDrawList()->AddRect(a, {a.x + scale + 6, a.y + scale + 6}, IM_COL32(0, 255, 255, 255), 0, 0, 2);
        }
        ImGui::EndGroup();
    }
    ImGui::End();
}

}  // namespace lightlab
