// The scene panel (see scene_panel.hpp). ImGui only: no GL, no files.
#include "ui/scene_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include "scene/model_import.hpp"
#include "scene/scene_limits.hpp"
#include "scene/shape_params.hpp"
#include "ui/strings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace lightlab {

namespace {

constexpr ShapeKind kShapes[] = {ShapeKind::Plane, ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Cube,
                                 ShapeKind::Teapot};

// Widths of the next item, for same_line_if_fits(): the text up to "##".
float toggle_width(const std::string& label) {  // a checkbox or radio button
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(label.c_str(), nullptr, true).x;
}
float button_width(const std::string& label) {
    return ImGui::CalcTextSize(label.c_str(), nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

// The next item on this line when it fits beside the last one, else on a
// new line: nothing is cut at the panel's default width, in either
// language (the Hungarian labels are longer).
void same_line_if_fits(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

// Radio buttons over an enum, returning whether it changed.
template <typename E, std::size_t N>
bool radio_row(const char* const (&labels)[N], const E (&values)[N], E& value) {
    bool changed = false;
    for (std::size_t i = 0; i < N; ++i) {
        if (i) same_line_if_fits(toggle_width(labels[i]));
        if (ImGui::RadioButton(labels[i], value == values[i])) {
            value = values[i];
            changed = true;
        }
    }
    return changed;
}

// A translated label with a fixed ImGui id, so widget state survives a
// change of language: "Mentés###save".
std::string L(StringId id, const char* key) { return std::string(tr(id)) + "###" + key; }
std::string L(StringId id, const char* suffix, const char* key) {
    return std::string(tr(id)) + suffix + "###" + key;
}

void help_marker(const char* text) {
    same_line_if_fits(ImGui::CalcTextSize("(?)").x);
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// A colour in [0, 1] per channel (the scene file's colours are >= 0; the
// picker keeps them in the displayable range).
bool colour(const char* label, glm::vec3& c) { return ImGui::ColorEdit3(label, &c.x, ImGuiColorEditFlags_Float); }

// Scale components may be negative (mirroring) but never zero (the matrix
// would have no inverse transpose).
void keep_non_zero(glm::vec3& s) {
    for (int i = 0; i < 3; ++i)
        if (std::abs(s[i]) < 1e-3f) s[i] = s[i] < 0.0f ? -1e-3f : 1e-3f;
}

void object_name(const Object& o, int i, char* buf, std::size_t n) {
    const char* kind = o.shape == ShapeKind::Mesh ? "model" : to_string(o.shape);
    if (o.name.empty()) std::snprintf(buf, n, "%d: %s", i, kind);
    else std::snprintf(buf, n, "%d: %s (%s)", i, o.name.c_str(), kind);
}

// ---------------------------------------------------------------------------
// Sections
// ---------------------------------------------------------------------------

void files_section(PanelState& st, PanelRequests& rq) {
    // The file's name, its whole path on hover: the panel's rows then stay
    // where they are whatever folder the scene is in (scripts click them).
    const std::string name = st.scene_path.empty() ? tr(StringId::SceneNotSaved)
                                                   : std::filesystem::path(st.scene_path).filename().string();
    ImGui::TextWrapped("%s %s", tr(StringId::SceneFile), name.c_str());
    if (!st.scene_path.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", st.scene_path.c_str());
    if (ImGui::Button(L(StringId::Save, " (Ctrl+S)", "save").c_str())) rq.save = true;
    const std::string reload = L(StringId::ReloadShaders, "reload");
    same_line_if_fits(button_width(reload));
    if (ImGui::Button(reload.c_str())) rq.reload_shaders = true;
    if (st.focus_load_field) {
        ImGui::SetKeyboardFocusHere();
        st.focus_load_field = false;
    }
    if (ImGui::InputText("##load", &st.load_path, ImGuiInputTextFlags_EnterReturnsTrue)) rq.load = true;
    ImGui::SameLine();
    if (ImGui::Button(L(StringId::Open, " (Ctrl+O)", "open").c_str())) rq.load = true;
    if (ImGui::Button(L(StringId::Screenshot, "shot").c_str())) rq.screenshot = true;
    if (!st.last_screenshot.empty()) {
        ImGui::SameLine();
        ImGui::TextWrapped("%s", st.last_screenshot.c_str());
    }
}

void view_section(Scene& scene, PanelState& st, PanelRequests& rq) {
    ImGui::Text("%s (1, 2, 3)", tr(StringId::Shading));
    const char* const shading_labels[] = {tr(ShadingMode::Flat), tr(ShadingMode::Gouraud), tr(ShadingMode::Phong)};
    static constexpr ShadingMode shadings[] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    radio_row(shading_labels, shadings, scene.shading);
    ImGui::Text("%s (4, 5, 6)", tr(StringId::Terms));
    static constexpr const char* term_labels[] = {"a", "ad", "ads"};
    static constexpr TermSet terms[] = {TermSet::A, TermSet::AD, TermSet::ADS};
    radio_row(term_labels, terms, scene.terms);
    ImGui::Text("%s", tr(StringId::SpecularModel));
    const char* const model_labels[] = {tr(StringId::SpecularPhongShort), tr(StringId::SpecularBlinnShort),
                                        tr(StringId::SpecularBlinnNormalized)};
    static constexpr SpecularModel models[] = {SpecularModel::Phong, SpecularModel::Blinn,
                                               SpecularModel::BlinnNormalized};
    radio_row(model_labels, models, scene.specular_model);
    ImGui::Checkbox(L(StringId::ShadowsOn, "shadows").c_str(), &scene.shadows);
    const std::string normal_maps = L(StringId::NormalMapsOn, "normal_maps");
    same_line_if_fits(toggle_width(normal_maps));
    ImGui::Checkbox(normal_maps.c_str(), &scene.normal_maps);
    const std::string shadow_map = L(StringId::ShadowMapView, "show_shadow_map");
    same_line_if_fits(toggle_width(shadow_map));
    ImGui::Checkbox(shadow_map.c_str(), &st.show_shadow_map);
    const std::string srgb_label = L(StringId::SrgbOutput, "srgb");
    same_line_if_fits(toggle_width(srgb_label));
    bool srgb = scene.gamma == Gamma::Srgb;
    if (ImGui::Checkbox(srgb_label.c_str(), &srgb)) scene.gamma = srgb ? Gamma::Srgb : Gamma::Linear;
    help_marker(tr(StringId::HelpSrgbOutput));

    ImGui::Text("%s", tr(StringId::View));
    const char* const layout_labels[] = {tr(StringId::ViewSingle), tr(StringId::ViewGrid), tr(StringId::ViewRow),
                                         tr(StringId::ViewPitfallSplit)};
    static constexpr ViewLayout layouts[] = {ViewLayout::Single, ViewLayout::Grid, ViewLayout::Row,
                                             ViewLayout::PitfallSplit};
    for (int i = 0; i < 4; ++i) {
        if (i) same_line_if_fits(toggle_width(layout_labels[i]));
        if (ImGui::RadioButton(layout_labels[i], st.layout == layouts[i])) st.layout = layouts[i];
    }

    colour(L(StringId::SceneAmbient, "ambient").c_str(), scene.ambient);
    colour(L(StringId::Background, "background").c_str(), scene.background);
    if (ImGui::Checkbox(L(StringId::Vsync, "vsync").c_str(), &st.vsync)) rq.vsync_changed = true;
    same_line_if_fits(ImGui::CalcTextSize("00.00 ms  000 fps").x);
    ImGui::Text("%.2f ms  %.0f fps", st.shown_frame_ms, st.shown_frame_ms > 0 ? 1000.0 / st.shown_frame_ms : 0.0);
    ImGui::TextDisabled(tr(StringId::RendererTriangles), st.gl_renderer.c_str(), st.triangles);
}

void pitfalls_section(PanelState& st) {
    ImGui::TextWrapped(tr(StringId::PitfallsIntro), tr(StringId::ViewPitfallSplit));
    ImGui::Checkbox(L(StringId::PitfallNormalWithWorld, "p1").c_str(), &st.pitfalls.normal_with_world);
    help_marker(tr(StringId::HelpNormalWithWorld));
    ImGui::Checkbox(L(StringId::PitfallNormalW1, "p2").c_str(), &st.pitfalls.normal_w1);
    help_marker(tr(StringId::HelpNormalW1));
    ImGui::Checkbox(L(StringId::PitfallNoRenormalize, "p3").c_str(), &st.pitfalls.no_renormalize);
    help_marker(tr(StringId::HelpNoRenormalize));
    ImGui::Checkbox(L(StringId::PitfallSpecularWithoutGate, "p4").c_str(), &st.pitfalls.specular_without_gate);
    help_marker(tr(StringId::HelpSpecularWithoutGate));
}

void camera_section(PanelState& st, PanelRequests& rq) {
    bool fly = st.fly_mode;
    if (ImGui::Checkbox(L(StringId::CameraFly, " (C)", "fly").c_str(), &fly)) rq.toggle_camera_mode = true;
    if (ImGui::Button(L(StringId::CameraFrame, "frame").c_str())) rq.frame_selection = true;
    const std::string reset = L(StringId::CameraReset, "reset");
    same_line_if_fits(button_width(reset));
    if (ImGui::Button(reset.c_str())) rq.reset_camera = true;
    ImGui::Checkbox(L(StringId::CameraAutoOrbit, "auto").c_str(), &st.auto_orbit);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat(L(StringId::DegreesPerSecond, "orbit_speed").c_str(), &st.auto_orbit_degrees_per_second, -90.0f,
                       90.0f, "%.0f");
    ImGui::SliderFloat(L(StringId::FlySpeed, "fly_speed").c_str(), &st.fly_speed, 0.1f, 20.0f, "%.1f /s",
                       ImGuiSliderFlags_Logarithmic);
}

// The shape's parameters (scene/shape_params.hpp): a drag for a size, a
// slider for a count.
void shape_section(Object& o) {
    ShapeParams& p = o.params;
    if (o.shape == ShapeKind::Mesh) ImGui::TextWrapped(tr(StringId::ModelFileShown), p.mesh.c_str());
    const std::span<const ShapeParam> params = shape_params(o.shape);
    for (const ShapeParam& param : params) {
        if (!param.label) continue;
        const std::optional<StringId> id = string_id_named(param.label);
        const std::string label = (id ? tr(*id) : param.label) + std::string("###") + param.panel_id;
        if (param.real) ImGui::DragFloat(label.c_str(), &(p.*param.real), param.speed, param.low, param.high);
        if (param.count) ImGui::SliderInt(label.c_str(), &(p.*param.count), int(param.low), int(param.high));
    }
    if (o.shape == ShapeKind::Torus)
        p.minor_radius = std::min(p.minor_radius, p.major_radius * 0.99f);  // the tube inside the ring
    // Typed values (Ctrl+click) bypass the widgets' limits.
    for (const ShapeParam& param : params) {
        if (!param.label) continue;
        if (param.real) p.*param.real = std::max(p.*param.real, param.floor);
        if (param.count) p.*param.count = std::clamp(p.*param.count, int(param.low), param.max);
    }
}

void material_section(Object& o, int index, PanelState& st) {
    if (o.shape == ShapeKind::Mesh) {
        ImGui::Checkbox(L(StringId::OverrideModelMaterials, "override").c_str(), &o.has_material);
        if (!o.has_material) return;
    }
    Material& m = o.material.lighting;
    colour(L(StringId::MaterialAmbient, "ka").c_str(), m.ambient);
    colour(L(StringId::MaterialDiffuse, "kd").c_str(), m.diffuse);
    colour(L(StringId::MaterialSpecular, "ks").c_str(), m.specular);
    colour(L(StringId::MaterialEmission, "emission").c_str(), m.emission);
    ImGui::Checkbox(L(StringId::MaterialUnlit, "unlit").c_str(), &m.unlit);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat(L(StringId::MaterialOpacity, "opacity").c_str(), &m.opacity, 0.0f, 1.0f, "%.2f");
    m.opacity = std::clamp(m.opacity, 0.0f, 1.0f);
    ImGui::SliderFloat(L(StringId::Shininess, "shininess").c_str(), &m.shininess, 0.0f, 1000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    m.shininess = std::clamp(m.shininess, 0.0f, kMaxShininess);
    o.has_material = true;

    bool textured = !o.material.texture.empty();
    if (ImGui::Checkbox(L(StringId::Texture, "texture_on").c_str(), &textured)) {
        if (textured) {
            auto it = st.hidden_textures.find(index);
            o.material.texture = it != st.hidden_textures.end() ? it->second : "";
        } else {
            st.hidden_textures[index] = o.material.texture;
            o.material.texture.clear();
        }
    }
    std::string path = textured ? o.material.texture : st.hidden_textures[index];
    ImGui::SameLine();
    if (ImGui::InputText("##texture", &path, ImGuiInputTextFlags_EnterReturnsTrue)) {
        o.material.texture = path;  // Enter applies (a half-typed path would be a missing file)
        st.hidden_textures.erase(index);
    }
    help_marker(tr(StringId::HelpTexturePath));

    // Lighting maps (Phong shading): Enter applies, an empty path removes the map.
    MaterialMaps& maps = o.material.maps;
    for (auto [id, key, value] : {std::tuple{StringId::DiffuseMap, "diffuse_map", &maps.diffuse},
                                  {StringId::SpecularMap, "specular_map", &maps.specular},
                                  {StringId::EmissionMap, "emission_map", &maps.emission},
                                  {StringId::NormalMap, "normal_map", &maps.normal}}) {
        std::string v = *value;
        if (ImGui::InputText(L(id, key).c_str(), &v, ImGuiInputTextFlags_EnterReturnsTrue)) *value = v;
    }
    help_marker(tr(StringId::HelpLightingMaps));
}

// Attenuation presets: LearnOpenGL's table of constant, linear and quadratic
// terms for lights that reach about a given distance (from Ogre3D's wiki).
struct AttenuationPreset {
    int distance;  // 0: no attenuation
    glm::vec3 k;
};
constexpr AttenuationPreset kAttenuationPresets[] = {
    {0, {1.0f, 0.0f, 0.0f}},        {7, {1.0f, 0.7f, 1.8f}},          {13, {1.0f, 0.35f, 0.44f}},
    {20, {1.0f, 0.22f, 0.20f}},     {32, {1.0f, 0.14f, 0.07f}},       {50, {1.0f, 0.09f, 0.032f}},
    {100, {1.0f, 0.045f, 0.0075f}}, {200, {1.0f, 0.022f, 0.0019f}},   {600, {1.0f, 0.007f, 0.0002f}},
    {3250, {1.0f, 0.0014f, 0.000007f}},
};

std::string preset_name(const AttenuationPreset& p) {
    if (p.distance == 0) return tr(StringId::AttenuationNone);
    char name[64];
    std::snprintf(name, sizeof name, tr(StringId::AttenuationDistance), p.distance);
    return name;
}

void attenuation_plot(const Light& l) {
    // The factor over distance, as the shaders apply it (range window and all).
    float far = l.range > 0.0f ? l.range * 1.2f : 20.0f;
    float values[64];
    for (int i = 0; i < 64; ++i) {
        float d = far * float(i) / 63.0f;
        const glm::vec3& k = l.attenuation;
        values[i] = range_window(d, l.range) / (k.x + k.y * d + k.z * d * d);
    }
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, tr(StringId::AttenuationPlot), far);
    ImGui::PlotLines("##attenuation_plot", values, 64, 0, overlay, 0.0f, 1.0f, ImVec2(-1, 60));
}

void objects_section(Scene& scene, PanelState& st, PanelRequests& rq) {
    char name[160];
    if (ImGui::BeginListBox("##objects", ImVec2(-1, 5 * ImGui::GetTextLineHeightWithSpacing()))) {
        for (int i = 0; i < int(scene.objects.size()); ++i) {
            object_name(scene.objects[i], i, name, sizeof name);
            ImGui::PushID(i);
            if (ImGui::Selectable(name, st.selected_object == i)) st.selected_object = i;
            ImGui::PopID();
        }
        ImGui::EndListBox();
    }
    ImGui::SetNextItemWidth(100);
    const char* const shape_labels[] = {tr(kShapes[0]), tr(kShapes[1]), tr(kShapes[2]), tr(kShapes[3]), tr(kShapes[4])};
    ImGui::Combo("##kind", &st.add_shape_kind, shape_labels, 5);
    st.add_shape_kind = std::clamp(st.add_shape_kind, 0, 4);
    ImGui::SameLine();
    if (ImGui::Button(L(StringId::AddObject, "add").c_str())) {
        scene.objects.push_back(make_object(kShapes[st.add_shape_kind], int(scene.objects.size())));
        st.selected_object = int(scene.objects.size()) - 1;
    }
    const std::string remove = L(StringId::RemoveObject, "remove");
    same_line_if_fits(button_width(remove));
    if (ImGui::Button(remove.c_str()) && st.selected_object >= 0 && st.selected_object < int(scene.objects.size())) {
        scene.objects.erase(scene.objects.begin() + st.selected_object);
        // Remembered texture paths follow their objects' new indices.
        std::map<int, std::string> moved;
        for (auto& [i, p] : st.hidden_textures)
            if (i != st.selected_object) moved[i > st.selected_object ? i - 1 : i] = p;
        st.hidden_textures = std::move(moved);
        st.selected_object = std::min(st.selected_object, int(scene.objects.size()) - 1);
    }
    ImGui::InputText("##model", &st.new_model_path);
    ImGui::SameLine();
    if (ImGui::Button(L(StringId::ShapeMesh, " +", "add_model").c_str())) rq.add_model = true;
    help_marker(tr(model_formats() == ModelFormats::ObjAndGltf ? StringId::HelpModelFileWeb : StringId::HelpModelFile));

    if (st.selected_object < 0 || st.selected_object >= int(scene.objects.size())) return;
    Object& o = scene.objects[st.selected_object];
    ImGui::PushID("object");
    ImGui::Separator();
    ImGui::InputText(L(StringId::ObjectName, "name").c_str(), &o.name);
    ImGui::DragFloat3(L(StringId::Translate, "translate").c_str(), &o.transform.translate.x, 0.02f);
    ImGui::DragFloat3(L(StringId::RotateAxis, "axis").c_str(), &o.transform.rotate_axis.x, 0.01f, -1.0f, 1.0f);
    if (glm::length(o.transform.rotate_axis) < 1e-6f) o.transform.rotate_axis = {0.0f, 1.0f, 0.0f};
    ImGui::DragFloat(L(StringId::RotateDegrees, "degrees").c_str(), &o.transform.rotate_degrees, 0.5f, -360.0f, 360.0f);
    ImGui::DragFloat3(L(StringId::Scale, "scale").c_str(), &o.transform.scale.x, 0.01f, -100.0f, 100.0f);
    keep_non_zero(o.transform.scale);
    ImGui::DragFloat(L(StringId::SpinSpeed, "spin").c_str(), &o.spin.degrees_per_second, 0.5f, -720.0f, 720.0f);
    if (o.spin.degrees_per_second != 0.0f) {
        ImGui::DragFloat3(L(StringId::SpinAxis, "spin_axis").c_str(), &o.spin.axis.x, 0.01f, -1.0f, 1.0f);
        if (glm::length(o.spin.axis) < 1e-6f) o.spin.axis = {0.0f, 1.0f, 0.0f};
    }
    if (ImGui::TreeNodeEx(L(StringId::Tessellation, "shape").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        shape_section(o);
        ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx(L(StringId::Material, "material").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        material_section(o, st.selected_object, st);
        ImGui::TreePop();
    }
    ImGui::PopID();
}

void lights_section(Scene& scene, PanelState& st) {
    scene.light_animations.resize(scene.lights.size());  // one per light, always
    if (ImGui::BeginListBox("##lights", ImVec2(-1, 4 * ImGui::GetTextLineHeightWithSpacing()))) {
        for (int i = 0; i < int(scene.lights.size()); ++i) {
            char name[64];
            std::snprintf(name, sizeof name, "%d: %s%s", i, to_string(scene.lights[i].type),
                          scene.lights[i].enabled ? "" : " (off)");
            ImGui::PushID(i);
            if (ImGui::Selectable(name, st.selected_light == i)) st.selected_light = i;
            ImGui::PopID();
        }
        ImGui::EndListBox();
    }
    auto add = [&](LightType type) {
        Light l;
        l.type = type;
        if (type == LightType::Point) l.position = {2.0f, 4.0f, 2.0f};
        else l.direction = {-1.0f, -1.0f, -0.5f};
        scene.lights.push_back(l);
        scene.light_animations.emplace_back();
        st.selected_light = int(scene.lights.size()) - 1;
    };
    if (ImGui::Button(L(StringId::AddPointLight, "add_point").c_str())) add(LightType::Point);
    const std::string add_dir = L(StringId::AddDirectionalLight, "add_dir");
    same_line_if_fits(button_width(add_dir));
    if (ImGui::Button(add_dir.c_str())) add(LightType::Directional);
    const std::string add_spot = std::string("+ ") + tr(StringId::SpotLight) + "###add_spot";
    same_line_if_fits(button_width(add_spot));
    if (ImGui::Button(add_spot.c_str())) add(LightType::Spot);
    if (ImGui::Button(L(StringId::RemoveLight, "remove_light").c_str()) && st.selected_light >= 0 && st.selected_light < int(scene.lights.size())) {
        scene.lights.erase(scene.lights.begin() + st.selected_light);
        scene.light_animations.erase(scene.light_animations.begin() + st.selected_light);
        st.selected_light = std::min(st.selected_light, int(scene.lights.size()) - 1);
    }

    if (st.selected_light < 0 || st.selected_light >= int(scene.lights.size())) return;
    Light& l = scene.lights[st.selected_light];
    LightAnimation& a = scene.light_animations[st.selected_light];
    ImGui::PushID("light");
    ImGui::Separator();
    ImGui::Checkbox(L(StringId::LightOn, "on").c_str(), &l.enabled);
    const char* const type_labels[] = {tr(StringId::PointLight), tr(StringId::DirectionalLight), tr(StringId::SpotLight)};
    static constexpr LightType types[] = {LightType::Point, LightType::Directional, LightType::Spot};
    radio_row(type_labels, types, l.type);
    if (!l.follow.empty()) ImGui::TextDisabled("%s \"%s\"", tr(StringId::FollowsObject), l.follow.c_str());
    if (l.type != LightType::Directional) ImGui::DragFloat3(L(StringId::LightPosition, "position").c_str(), &l.position.x, 0.05f);
    if (l.type != LightType::Point) {
        ImGui::DragFloat3(L(StringId::LightDirection, "direction").c_str(), &l.direction.x, 0.01f, -1.0f, 1.0f);
        if (glm::length(l.direction) < 1e-6f) l.direction = {0.0f, -1.0f, 0.0f};
    }
    if (l.type == LightType::Spot) {
        ImGui::DragFloat(L(StringId::InnerCone, "inner").c_str(), &l.inner_cone_degrees, 0.2f, 0.0f, 89.0f);
        ImGui::DragFloat(L(StringId::OuterCone, "outer").c_str(), &l.outer_cone_degrees, 0.2f, 0.0f, 89.9f);
        // The scene file wants 0 <= inner < outer <= 90.
        l.outer_cone_degrees = std::clamp(l.outer_cone_degrees, 0.2f, 90.0f);
        l.inner_cone_degrees = std::clamp(l.inner_cone_degrees, 0.0f, l.outer_cone_degrees - 0.1f);
    }
    if (l.type != LightType::Point) {
        ImGui::Checkbox(L(StringId::CastsShadows, "cast_shadows").c_str(), &l.cast_shadows);
        help_marker(tr(StringId::HelpCastsShadows));
    }
    colour(L(StringId::LightDiffuse, "ld").c_str(), l.diffuse);
    colour(L(StringId::LightSpecular, "ls").c_str(), l.specular);
    if (l.type != LightType::Directional) {
        ImGui::DragFloat3(L(StringId::Attenuation, "attenuation").c_str(), &l.attenuation.x, 0.002f, 0.0f, 10.0f, "%.3f");
        l.attenuation = glm::max(l.attenuation, glm::vec3(0.0f));
        if (l.attenuation == glm::vec3(0.0f)) l.attenuation.x = 1.0f;  // 1/0 is no light
        help_marker(tr(StringId::HelpAttenuation));
        if (ImGui::BeginCombo(L(StringId::AttenuationPreset, "att_preset").c_str(), tr(StringId::AttenuationChoose))) {
            for (const AttenuationPreset& p : kAttenuationPresets)
                if (ImGui::Selectable(preset_name(p).c_str())) l.attenuation = p.k;
            ImGui::EndCombo();
        }
        ImGui::DragFloat(L(StringId::LightRange, "range").c_str(), &l.range, 0.05f, 0.0f, 10000.0f, "%.2f");
        l.range = std::max(l.range, 0.0f);
        attenuation_plot(l);
    }
    ImGui::Checkbox(L(StringId::LightAnimate, "animate").c_str(), &a.enabled);
    if (a.enabled) {
        if (l.type != LightType::Directional) {
            ImGui::DragFloat3(L(StringId::LightAnimateCentre, "centre").c_str(), &a.centre.x, 0.05f);
            ImGui::DragFloat(L(StringId::LightAnimateRadius, "anim_radius").c_str(), &a.radius, 0.02f, 0.01f, 1000.0f);
            a.radius = std::max(a.radius, 0.01f);
        }
        const std::string per_second = std::string(" (") + tr(StringId::DegreesPerSecond) + ")";
        ImGui::DragFloat(L(StringId::LightAnimateSpeed, per_second.c_str(), "anim_speed").c_str(), &a.degrees_per_second,
                         0.5f, -720.0f, 720.0f);
    }
    ImGui::PopID();
}

}  // namespace

Object make_object(ShapeKind kind, int serial) {
    Object o;
    o.shape = kind;
    o.name = std::string(to_string(kind)) + " " + std::to_string(serial);
    o.has_material = true;
    o.material.lighting = {{0.4f, 0.3f, 0.2f}, {0.7f, 0.45f, 0.25f}, {0.3f, 0.8f, 0.3f}, 20.0f};
    if (kind != ShapeKind::Plane) o.transform.translate.y = 1.0f;  // standing on the usual ground
    if (kind == ShapeKind::Teapot) o.transform.translate.y = 0.0f;  // stands on y = 0 already
    if (kind == ShapeKind::Plane) o.params.size = 4.0f;
    return o;
}

glm::vec3 panel_background(const glm::vec3& behind) {
    const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    return glm::vec3(bg.x, bg.y, bg.z) * bg.w + behind * (1.0f - bg.w);  // as blending would give
}

PanelRequests draw_scene_panel(Scene& scene, PanelState& st, float width, float height) {
    PanelRequests rq;
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    // No background of its own: the window clears the panel's strip to the
    // same colour (panel_background()), which llvmpipe does far faster than
    // it blends a panel-sized quad (about a third of the UI's cost).
    ImGui::Begin(L(StringId::AppTitle, "panel").c_str(), nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
    ImGui::PushItemWidth(-150);
    if (ImGui::CollapsingHeader(L(StringId::PanelScene, "h_file").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) files_section(st, rq);
    if (ImGui::CollapsingHeader(L(StringId::PanelView, "h_view").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) view_section(scene, st, rq);
    if (ImGui::CollapsingHeader(L(StringId::PanelCamera, "h_camera").c_str())) camera_section(st, rq);
    if (ImGui::CollapsingHeader(L(StringId::PanelPitfalls, "h_pitfalls").c_str())) pitfalls_section(st);
    if (ImGui::CollapsingHeader(L(StringId::PanelObjects, "h_objects").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) objects_section(scene, st, rq);
    if (ImGui::CollapsingHeader(L(StringId::PanelLights, "h_lights").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) lights_section(scene, st);
    ImGui::PopItemWidth();
    ImGui::End();
    return rq;
}

void draw_messages(PanelState& st, double now, float left, float bottom, float width) {
    constexpr double kInfoSeconds = 6.0;
    st.messages.erase(std::remove_if(st.messages.begin(), st.messages.end(),
                                     [&](const PanelMessage& m) { return !m.error && now - m.shown_at > kInfoSeconds; }),
                      st.messages.end());
    if (st.messages.size() > 8) st.messages.erase(st.messages.begin(), st.messages.end() - 8);
    if (st.messages.empty() && st.shader_error.empty()) return;
    ImGui::SetNextWindowPos(ImVec2(left + 8, bottom - 8), ImGuiCond_Always, ImVec2(0, 1));
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::max(100.0f, width - 16), 0), ImVec2(std::max(100.0f, width - 16), 400));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin(L(StringId::PanelMessages, "messages").c_str(), nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
    if (!st.shader_error.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", tr(StringId::MsgShaderErrorKept));
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(st.shader_error.c_str());
        ImGui::PopTextWrapPos();
    }
    int dismiss = -1;
    for (int i = 0; i < int(st.messages.size()); ++i) {
        const PanelMessage& m = st.messages[i];
        ImGui::PushID(i);
        if (m.error) {
            if (ImGui::SmallButton("x")) dismiss = i;
            ImGui::SameLine();
        }
        ImGui::PushTextWrapPos(0.0f);
        if (m.error) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", m.text.c_str());
        else ImGui::TextUnformatted(m.text.c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopID();
    }
    if (dismiss >= 0) st.messages.erase(st.messages.begin() + dismiss);
    ImGui::End();
}

void draw_view_label(float x, float y, const char* text, float max_width) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();  // above the scene, below the ImGui windows
    const float wrap = std::max(40.0f, max_width - 16.0f);  // wrapped inside its view, never into the next
    const ImVec2 size = ImGui::CalcTextSize(text, nullptr, false, wrap);
    dl->AddRectFilled(ImVec2(x + 4, y + 4), ImVec2(x + 12 + size.x, y + 8 + size.y), IM_COL32(0, 0, 0, 160), 3.0f);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(x + 8, y + 6), IM_COL32(240, 240, 240, 255), text, nullptr,
                wrap);
}

float view_label_rows_height() { return 2.0f * ImGui::GetTextLineHeightWithSpacing() + 12.0f; }

}  // namespace lightlab
