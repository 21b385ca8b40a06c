// The probe panel (see probe_panel.hpp).
#include "ui/probe_panel.hpp"

#include "ui/overlay.hpp"
#include "ui/strings.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace lightlab {

namespace {

constexpr ImGuiTableFlags kTableFlags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;

void swatch(const char* id, const glm::vec3& c) {
    ImGui::ColorButton(id, ImVec4(c.r, c.g, c.b, 1.0f), ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                       ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
    ImGui::SameLine();
}

// One row: a label (with the arrow's colour as a swatch where it has one) and a value.
void row(const char* label, const char* value, const glm::vec3* arrow = nullptr) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    if (arrow) swatch((std::string("##arrow") + label).c_str(), *arrow);
    ImGui::TextUnformatted(label);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(value);
}

std::string fmt(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

std::string fmt(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f)", v.x, v.y, v.z);
    return buf;
}

std::string fmt8(const Rgb8& c) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "(%d, %d, %d)", c[0], c[1], c[2]);
    return buf;
}

// False where ImGui skips the table (clipped): then no rows and no EndTable().
bool begin_two_columns(const char* id) {
    if (!ImGui::BeginTable(id, 2, kTableFlags)) return false;
    ImGui::TableSetupColumn("##field", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("##value", ImGuiTableColumnFlags_WidthStretch, 1.6f);
    return true;
}

}  // namespace

void draw_probe_panel(const std::optional<ProbeResult>& probe, const std::optional<Rgb8>& gpu_pixel,
                      bool probed_background) {
    if (!probe) {
        ImGui::TextWrapped("%s", tr(probed_background ? StringId::ProbeNothing : StringId::ProbeHint));
        return;
    }
    const ProbeResult& p = *probe;
    const ProbeEvaluation& e = p.at_point;
    const bool blinn = p.view.specular_model == SpecularModel::Blinn;

    // --- Where: pixel, object, triangle, how this mode evaluates ---
    ImGui::Text("%s (%d, %d)   %s %zu   %s %d", tr(StringId::ProbePixel), p.x, p.y, tr(StringId::Object), p.object,
                tr(StringId::ProbeTriangle), p.triangle);
    if (p.near_edge) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.2f, 1.0f), "%s", tr(StringId::ProbeNearEdge));
    StringId how = p.view.shading == ShadingMode::Flat      ? StringId::EvaluatedFlat
                   : p.view.shading == ShadingMode::Gouraud ? StringId::EvaluatedGouraud
                                                            : StringId::EvaluatedPhong;
    ImGui::TextWrapped("%s", tr(how));

    // --- The surface point and the vectors every light shares ---
    if (begin_two_columns("##probe_point")) {
        row(tr(StringId::WorldPosition), fmt(p.position_world).c_str());
        row(tr(StringId::TextureCoordinates), (fmt(p.uv.x) + ", " + fmt(p.uv.y)).c_str());
        row(tr(StringId::SurfaceNormal), fmt(e.normal).c_str(), &kArrowNormal);
        row(tr(StringId::ToEye), fmt(e.to_eye).c_str(), &kArrowToEye);
        row(tr(StringId::AmbientTerm), fmt(e.ambient).c_str());
        ImGui::EndTable();
    }

    // --- One table per enabled light ---
    for (const ProbeLight& l : e.lights) {
        const LightContribution& c = l.terms;
        ImGui::Text("%s %zu: %s", tr(StringId::Light), l.index, tr(l.type));
        std::string id = "##probe_light" + std::to_string(l.index);
        if (!begin_two_columns(id.c_str())) continue;
        row(tr(StringId::ToLight), fmt(c.to_light).c_str(), &kArrowToLight);
        if (l.type == LightType::Point) row(tr(StringId::Distance), fmt(c.distance).c_str());
        row(tr(StringId::AttenuationFactor), fmt(c.attenuation).c_str());
        row(tr(StringId::Di), fmt(c.di).c_str());
        row(tr(blinn ? StringId::HalfH : StringId::MirrorR), fmt(c.mirror).c_str(), &kArrowMirror);
        row(tr(StringId::Si), fmt(c.si).c_str());
        row(tr(StringId::DiffuseTerm), fmt(c.diffuse).c_str());
        row(tr(StringId::SpecularTerm), fmt(c.specular).c_str());
        ImGui::EndTable();
    }

    // --- Gouraud: the vertices' colours and how they mix ---
    if (p.view.shading == ShadingMode::Gouraud) {
        ImGui::TextUnformatted(tr(StringId::VertexValues));
        if (ImGui::BeginTable("##probe_vertices", 4, kTableFlags)) {
            ImGui::TableSetupColumn(tr(StringId::Vertex));
            ImGui::TableSetupColumn(tr(StringId::Weights));
            ImGui::TableSetupColumn(tr(StringId::SurfaceNormal));
            ImGui::TableSetupColumn(tr(StringId::LitColour));
            ImGui::TableHeadersRow();
            for (int i = 0; i < 3; ++i) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::Text("%d", i);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(fmt(p.weights[i]).c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(fmt(p.vertices[i].normal).c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(fmt(p.vertices[i].lit).c_str());
            }
            ImGui::EndTable();
        }
    }

    // --- The colour: CPU reference beside the GPU's pixel ---
    if (!begin_two_columns("##probe_colour")) return;
    row(tr(StringId::LitColour), fmt(p.lit).c_str());
    row(tr(StringId::TextureSample), fmt(p.texel).c_str());
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(tr(StringId::FinalColour));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(fmt(p.color).c_str());
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(tr(StringId::CpuReference));
    ImGui::TableNextColumn();
    swatch("##cpu", p.color);
    ImGui::TextUnformatted(fmt8(p.color8).c_str());
    if (gpu_pixel) {
        const Rgb8& g = *gpu_pixel;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(tr(StringId::GpuPixel));
        ImGui::TableNextColumn();
        swatch("##gpu", glm::vec3(g[0], g[1], g[2]) / 255.0f);
        ImGui::TextUnformatted(fmt8(g).c_str());
        int diff = 0;
        for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(int(g[c]) - int(p.color8[c])));
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(tr(StringId::Difference));
        ImGui::TableNextColumn();
        ImGui::Text("%d", diff);
    }
    ImGui::EndTable();
}

}  // namespace lightlab
