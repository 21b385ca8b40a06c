// The exercise window's ImGui (see exercise_panel.hpp).
#include "app/exercise_panel.hpp"

#include "app/exercise_layout.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace lightlab {

namespace {

const ImVec4 kPassedColour{0.4f, 0.9f, 0.4f, 1.0f}, kFailedColour{1.0f, 0.4f, 0.4f, 1.0f},
    kNeutralColour{0.62f, 0.62f, 0.66f, 1.0f}, kErrorColour{1.0f, 0.45f, 0.4f, 1.0f},
    kWarningColour{1.0f, 0.8f, 0.3f, 1.0f};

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

// "lights.frag:12: message" (no line number when the message has none).
std::string message_line(const ShaderMessage& m, Language language) {
    return m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + ": " + log_message_text(m.message, language);
}

// Wrapped at the panel's edge, never cut.
void wrapped(const ImVec4& colour, const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

ImTextureID imgui_texture(const Texture& t) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.id())); }

// One row: the mark, then the title wrapped to the panel's edge under a
// selectable as tall as the wrapped title (a Selectable's own label would
// be one line, cut at the edge).
bool step_row(const char* mark, const ImVec4& colour, const std::string& title, bool selected) {
    const float start = ImGui::GetCursorPosX();
    ImGui::TextColored(colour, "%s", mark);
    // The titles in one column, whichever mark is on the row.
    float widest = 0.0f;
    for (const char* m : {"[ok]", "[XX]", "[--]"}) widest = std::max(widest, ImGui::CalcTextSize(m).x);
    ImGui::SameLine(start + widest + ImGui::GetStyle().ItemSpacing.x);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float wrap = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
    const ImVec2 size = ImGui::CalcTextSize(title.c_str(), nullptr, false, wrap);
    const bool clicked = ImGui::Selectable("##step", selected, 0, {wrap, size.y});
    ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), at, ImGui::GetColorU32(ImGuiCol_Text),
                                        title.c_str(), nullptr, wrap);
    ImGui::LogText(" %s", title.c_str());  // drawn past ImGui's text functions: logged for its tests here
    return clicked;
}

void draw_checklist(const Exercise& exercise, Language language, ExercisePanelState& st, ExercisePanelRequests& rq) {
    const CheckReport& report = *st.report;
    for (std::size_t i = 0; i < report.steps.size() && i < exercise.steps.size(); ++i) {
        const StepResult& s = report.steps[i];
        const ExerciseStep& step = exercise.steps[i];
        const StepResult::State state = s.state();
        // Waiting and not applicable are not judged: neither a tick nor a cross.
        const bool judged_state = state == StepResult::State::Passed || state == StepResult::State::Failed;
        const char* mark = state == StepResult::State::Passed ? "[ok]" : state == StepResult::State::Failed ? "[XX]" : "[--]";
        const ImVec4& colour = state == StepResult::State::Passed   ? kPassedColour
                               : state == StepResult::State::Failed ? kFailedColour
                                                                    : kNeutralColour;
        ImGui::PushID(int(i));
        const bool selected = st.selected_step == step.id;
        if (step_row(mark, colour, step.title.in(language), selected) && state != StepResult::State::Passed) {
            st.selected_step = step.id;
            st.marker.reset();
            if (s.judged()) {  // a cross: its worst scene and pixel
                rq.scene = s.scene;
                if (s.diff.x >= 0) st.marker = std::array<int, 2>{s.diff.x, s.diff.y};
            }
            rq.step_selected = true;
        }
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
            ImGui::TextUnformatted(step.hint.in(language).c_str());
            if (!judged_state) ImGui::TextDisabled("%s", step_message(exercise, s, language).c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
        if (state != StepResult::State::Passed && selected)
            wrapped(judged_state ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : kNeutralColour,
                    step_message(exercise, s, language));
        ImGui::PopID();
    }
}

// The marked pixel: both colours, and the reference's terms there (the
// symbols are the lab sheet's, the same in both languages).
void draw_marked_pixel(const ExerciseViews& views, Language language, const std::array<int, 2>& at) {
    const int x = at[0], y = at[1];
    ImGui::Text("%s (%d, %d)", tr(StringId::ExercisePixel, language), x, y);
    ImGui::Text("%s: %s", tr(StringId::ExerciseStudent, language), rgb_text(views.student().at(x, y)).c_str());
    ImGui::Text("%s: %s", tr(StringId::ExerciseReference, language), rgb_text(views.reference().at(x, y)).c_str());
    const ProbeEvaluation& p = views.probe()->at_point;
    ImGui::Text("n  %s", vec_text(p.normal).c_str());
    ImGui::Text("e  %s", vec_text(p.to_eye).c_str());
    ImGui::Text("La*Ka  %s", vec_text(p.ambient).c_str());
    if (!p.lights.empty()) {
        const LightContribution& c = p.lights[0].terms;
        ImGui::Text("l  %s", vec_text(c.to_light).c_str());
        ImGui::Text("di %.4f   si %.4f", c.di, c.si);
        ImGui::Text("%s  %s", tr(StringId::ExerciseDiffuse, language), vec_text(c.diffuse).c_str());
        ImGui::Text("%s  %s", tr(StringId::ExerciseSpecular, language), vec_text(c.specular).c_str());
    }
    ImGui::Text("%s  %s", tr(StringId::ExerciseSum, language), vec_text(p.lit).c_str());
}

}  // namespace

std::string exercise_status_text(const ExerciseStatus& status, Language language) {
    std::string out = tr(status.text, language);
    if (const std::size_t at = out.find("%s"); at != std::string::npos) out.replace(at, 2, status.detail);
    return out;
}

ExercisePanelRequests draw_exercise_panel(const Exercise& exercise, Language language, ExercisePanelState& st,
                                          ExerciseScene& shown, const ExerciseViews* views, float width,
                                          float height) {
    ExercisePanelRequests rq;
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({width, height});
    // The title in the chosen language, the same ImGui id in both.
    const std::string title = std::string(tr(StringId::ExercisePanel, language)) + "###exercise_panel";
    ImGui::Begin(title.c_str(), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped("%s", exercise.title.in(language).c_str());
    if (st.checking) ImGui::TextDisabled("%s", tr(StringId::ExerciseChecking, language));
    else if (st.status) ImGui::TextWrapped("%s", exercise_status_text(*st.status, language).c_str());
    if (st.report) {
        for (const ShaderMessage& m : st.report->log) wrapped(kErrorColour, message_line(m, language));
        if (!st.report->warnings.empty()) {  // what built but may not be meant, above the checklist
            ImGui::TextColored(kWarningColour, "%s", tr(StringId::ExerciseWarnings, language));
            for (const ShaderMessage& m : st.report->warnings) wrapped(kWarningColour, message_line(m, language));
        }
    }
    ImGui::Separator();
    if (st.report) draw_checklist(exercise, language, st, rq);
    if (st.marker && views && views->probe()) {
        ImGui::Separator();
        draw_marked_pixel(*views, language, *st.marker);
    }
    ImGui::Separator();
    // The scenes are named by the exercise file's ids (one word each, in no language).
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    if (ImGui::BeginCombo(tr(StringId::ExerciseScene, language), exercise.scenes[st.scene].name.c_str())) {
        for (std::size_t k = 0; k < exercise.scenes.size(); ++k)
            if (ImGui::Selectable(exercise.scenes[k].name.c_str(), k == st.scene)) {
                rq.scene = k;
                st.marker.reset();
            }
        ImGui::EndCombo();
    }
    ImGui::PopItemWidth();
    // The light's label above its fields: "fényforrás iránya" beside three
    // fields would pass the panel's edge.
    Light& light = shown.scene.lights[0];
    const bool directional = light.type == LightType::Directional;
    ImGui::TextUnformatted(tr(directional ? StringId::ExerciseLightDirection : StringId::ExerciseLightPosition, language));
    ImGui::PushItemWidth(-1.0f);
    rq.light_moved |= ImGui::DragFloat3("##light", directional ? &light.direction.x : &light.position.x, 0.02f);
    ImGui::PopItemWidth();
    rq.reset = ImGui::Button(tr(StringId::ExerciseReset, language));
    ImGui::PushTextWrapPos(0.0f);  // wrapped at the panel's edge, never cut
    ImGui::TextDisabled("%s", tr(StringId::ExerciseDragHint, language));
    ImGui::PopTextWrapPos();
    ImGui::End();
    return rq;
}

float draw_exercise_views(const ExerciseViews& views, Language language, const std::optional<std::array<int, 2>>& marker,
                          float left, float width, float height) {
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float caption = ImGui::GetTextLineHeightWithSpacing();
    const ExerciseViewsLayout layout = layout_exercise_views(width, height, views.width(), views.height(), caption, gap);
    const float scale = layout.width / float(views.width());  // nearest filtering (app/exercise_views): crisp texels
    ImGui::SetNextWindowPos({left, 0});
    ImGui::SetNextWindowSize({width, height});
    ImGui::Begin("views", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                       ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoInputs);
    const StringId captions[3] = {StringId::ExerciseStudent, StringId::ExerciseReference, StringId::ExerciseDifference};
    for (int v = 0; v < 3; ++v) {
        ImGui::SetCursorPos({layout.cell_x(v, gap), layout.cell_y(v, gap, caption)});
        ImGui::TextUnformatted(tr(captions[v], language));
        ImGui::SetCursorPos({layout.cell_x(v, gap), layout.cell_y(v, gap, caption) + caption});
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        if (const Texture* t = views.texture(ExerciseViews::View(v)))
            ImGui::Image(imgui_texture(*t), {layout.width, layout.height}, {0, 1}, {1, 0});
        if (marker) {  // a square around the marked pixel
            const ImVec2 a{std::floor(origin.x + float((*marker)[0]) * scale) - 3,
                           std::floor(origin.y + float((*marker)[1]) * scale) - 3};
            ImGui::GetWindowDrawList()->AddRect(a, {a.x + scale + 6, a.y + scale + 6}, IM_COL32(0, 255, 255, 255), 0, 0, 2);
        }
    }
    ImGui::End();
    return std::min(layout.used_height, height);
}

}  // namespace lightlab
