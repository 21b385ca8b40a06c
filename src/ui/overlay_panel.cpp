// The overlay panel (see overlay_panel.hpp).
#include "ui/overlay_panel.hpp"

#include "ui/strings.hpp"

#include <imgui.h>

#include <string>

namespace lightlab {

namespace {

// ImGui identifies widgets by label: keep the id stable while the text
// follows the language ("Vertex normals##vertex_normals").
std::string label(StringId id, const char* key) { return std::string(tr(id)) + "##" + key; }

}  // namespace

bool draw_overlay_panel(OverlaySettings& s, DebugView& false_colour) {
    bool changed = false;

    // --- Lines over the mesh ---
    changed |= ImGui::Checkbox(label(StringId::VertexNormals, "vertex_normals").c_str(), &s.vertex_normals);
    changed |= ImGui::Checkbox(label(StringId::FaceNormals, "face_normals").c_str(), &s.face_normals);
    changed |= ImGui::SliderFloat(label(StringId::NormalLength, "normal_length").c_str(), &s.normal_length, 0.01f,
                                  1.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    changed |= ImGui::Checkbox(label(StringId::Wireframe, "wireframe").c_str(), &s.wireframe);

    // --- Markers and arrows ---
    changed |= ImGui::Checkbox(label(StringId::LightMarkers, "lights").c_str(), &s.lights);
    changed |= ImGui::Checkbox(label(StringId::ProbeArrows, "probe_arrows").c_str(), &s.probe_arrows);
    changed |= ImGui::SliderFloat(label(StringId::ArrowLength, "arrow_length").c_str(), &s.arrow_length, 0.05f,
                                  3.0f, "%.2f", ImGuiSliderFlags_Logarithmic);

    // --- False colour ---
    ImGui::TextUnformatted(tr(StringId::FalseColour));
    for (DebugView v : {DebugView::Shaded, DebugView::Di, DebugView::Si, DebugView::Normal}) {
        std::string key = std::string("##false_") + to_string(v);
        if (ImGui::RadioButton((std::string(tr(v)) + key).c_str(), false_colour == v)) {
            changed |= false_colour != v;
            false_colour = v;
        }
    }
    if (false_colour == DebugView::Di || false_colour == DebugView::Si)
        ImGui::TextWrapped("%s", tr(StringId::FalseColourNote));

    // --- Language ---
    Language lang = current_language();
    if (ImGui::BeginCombo(label(StringId::Language, "language").c_str(), language_name(lang))) {
        for (Language l : {Language::English, Language::Hungarian})
            if (ImGui::Selectable(language_name(l), l == lang) && l != lang) {
                set_language(l);
                changed = true;
            }
        ImGui::EndCombo();
    }
    return changed;
}

}  // namespace lightlab
