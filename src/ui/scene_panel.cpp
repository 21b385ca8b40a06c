// The scene panel (see scene_panel.hpp). ImGui only: no GL, no files.
#include "ui/scene_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lightlab {

namespace {

constexpr const char* kShapeNames[] = {"plane", "sphere", "torus", "cube", "teapot"};
constexpr ShapeKind kShapes[] = {ShapeKind::Plane, ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Cube,
                                 ShapeKind::Teapot};

// Radio buttons over an enum, returning whether it changed.
template <typename E, std::size_t N>
bool radio_row(const char* const (&labels)[N], const E (&values)[N], E& value) {
    bool changed = false;
    for (std::size_t i = 0; i < N; ++i) {
        if (i) ImGui::SameLine();
        if (ImGui::RadioButton(labels[i], value == values[i])) {
            value = values[i];
            changed = true;
        }
    }
    return changed;
}

void help_marker(const char* text) {
    ImGui::SameLine();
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
    ImGui::TextWrapped("Scene: %s", st.scene_path.empty() ? "(default, not saved)" : st.scene_path.c_str());
    if (ImGui::Button("Save (Ctrl+S)")) rq.save = true;
    ImGui::SameLine();
    if (ImGui::Button("Reload shaders (Ctrl+R)")) rq.reload_shaders = true;
    if (st.focus_load_field) {
        ImGui::SetKeyboardFocusHere();
        st.focus_load_field = false;
    }
    if (ImGui::InputText("##load", &st.load_path, ImGuiInputTextFlags_EnterReturnsTrue)) rq.load = true;
    ImGui::SameLine();
    if (ImGui::Button("Load (Ctrl+O)")) rq.load = true;
    if (ImGui::Button("Screenshot (F12)")) rq.screenshot = true;
    if (!st.last_screenshot.empty()) {
        ImGui::SameLine();
        ImGui::TextWrapped("%s", st.last_screenshot.c_str());
    }
}

void view_section(Scene& scene, PanelState& st, PanelRequests& rq) {
    ImGui::Text("Shading (keys 1, 2, 3)");
    static constexpr const char* shading_labels[] = {"Flat", "Gouraud", "Phong"};
    static constexpr ShadingMode shadings[] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    radio_row(shading_labels, shadings, scene.shading);
    ImGui::Text("Terms (keys 4, 5, 6)");
    static constexpr const char* term_labels[] = {"a", "ad", "ads"};
    static constexpr TermSet terms[] = {TermSet::A, TermSet::AD, TermSet::ADS};
    radio_row(term_labels, terms, scene.terms);
    ImGui::Text("Specular model");
    static constexpr const char* model_labels[] = {"Phong (r)", "Blinn (h)"};
    static constexpr SpecularModel models[] = {SpecularModel::Phong, SpecularModel::Blinn};
    radio_row(model_labels, models, scene.specular_model);

    ImGui::Text("Layout");
    static constexpr const char* layout_labels[] = {"Single", "Grid 3x3 (G)", "Row 1x3", "Pitfall split"};
    static constexpr ViewLayout layouts[] = {ViewLayout::Single, ViewLayout::Grid, ViewLayout::Row,
                                             ViewLayout::PitfallSplit};
    for (int i = 0; i < 4; ++i) {
        if (i % 2) ImGui::SameLine();  // two per line: the labels are long
        if (ImGui::RadioButton(layout_labels[i], st.layout == layouts[i])) st.layout = layouts[i];
    }

    colour("Ambient light La", scene.ambient);
    colour("Background", scene.background);
    if (ImGui::Checkbox("Vsync", &st.vsync)) rq.vsync_changed = true;
    ImGui::SameLine();
    ImGui::Text("%.2f ms  %.0f fps", st.frame_ms, st.frame_ms > 0 ? 1000.0 / st.frame_ms : 0.0);
    ImGui::TextDisabled("%s, %zu triangles", st.gl_renderer.c_str(), st.triangles);
}

void pitfalls_section(PanelState& st) {
    ImGui::TextWrapped("The classic mistakes, switched on. With \"Pitfall split\" they show on the right, the "
                       "correct picture on the left.");
    ImGui::Checkbox("Normals by world, not its inverse transpose", &st.pitfalls.normal_with_world);
    help_marker("Visible with a non-uniform scale: the normals lean the wrong way.");
    ImGui::Checkbox("Normal's w left at 1", &st.pitfalls.normal_w1);
    help_marker("The translation is added to the normal.");
    ImGui::Checkbox("Interpolated normals not re-normalized", &st.pitfalls.no_renormalize);
    help_marker("Phong shading: the highlight dims between vertices of a coarse mesh.");
    ImGui::Checkbox("Specular without the di > 0 gate", &st.pitfalls.specular_without_gate);
    help_marker("A highlight appears on the side facing away from the light.");
}

void camera_section(PanelState& st, PanelRequests& rq) {
    bool fly = st.fly_mode;
    if (ImGui::Checkbox("Fly camera (C)", &fly)) rq.toggle_camera_mode = true;
    ImGui::SameLine();
    if (ImGui::Button("Frame (F)")) rq.frame_selection = true;
    ImGui::SameLine();
    if (ImGui::Button("Reset (Home)")) rq.reset_camera = true;
    ImGui::Checkbox("Auto-orbit", &st.auto_orbit);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("deg/s", &st.auto_orbit_degrees_per_second, -90.0f, 90.0f, "%.0f");
    ImGui::SliderFloat("Fly speed", &st.fly_speed, 0.1f, 20.0f, "%.1f /s", ImGuiSliderFlags_Logarithmic);
}

void shape_section(Object& o) {
    ShapeParams& p = o.params;
    switch (o.shape) {
        case ShapeKind::Plane:
            ImGui::DragFloat("Size", &p.size, 0.05f, 0.01f, 1000.0f);
            ImGui::SliderInt("Subdivisions", &p.subdivisions, 1, 128);
            break;
        case ShapeKind::Sphere:
            ImGui::DragFloat("Radius", &p.radius, 0.01f, 0.01f, 1000.0f);
            ImGui::SliderInt("Slices", &p.slices, 3, 256);
            ImGui::SliderInt("Stacks", &p.stacks, 2, 256);
            break;
        case ShapeKind::Torus:
            ImGui::DragFloat("Major radius", &p.major_radius, 0.01f, 0.02f, 1000.0f);
            ImGui::DragFloat("Minor radius", &p.minor_radius, 0.01f, 0.01f, 1000.0f);
            p.minor_radius = std::min(p.minor_radius, p.major_radius * 0.99f);  // the tube inside the ring
            ImGui::SliderInt("Slices", &p.slices, 3, 256);
            ImGui::SliderInt("Stacks", &p.stacks, 3, 256);
            break;
        case ShapeKind::Cube: ImGui::DragFloat("Size", &p.size, 0.05f, 0.01f, 1000.0f); break;
        case ShapeKind::Teapot:
            ImGui::DragFloat("Size", &p.size, 0.05f, 0.01f, 1000.0f);
            ImGui::SliderInt("Tessellation", &p.tessellation, 1, 64);
            break;
        case ShapeKind::Mesh: ImGui::TextWrapped("Model: %s", p.mesh.c_str()); break;
    }
    // Typed values (Ctrl+click) bypass the drag limits.
    p.size = std::max(p.size, 0.01f);
    p.radius = std::max(p.radius, 0.01f);
    p.minor_radius = std::max(p.minor_radius, 0.001f);
    p.major_radius = std::max(p.major_radius, 0.002f);
    p.subdivisions = std::clamp(p.subdivisions, 1, 2048);
    p.slices = std::clamp(p.slices, 3, 2048);
    p.stacks = std::clamp(p.stacks, o.shape == ShapeKind::Torus ? 3 : 2, 2048);
    p.tessellation = std::clamp(p.tessellation, 1, 256);
}

void material_section(Object& o, int index, PanelState& st) {
    if (o.shape == ShapeKind::Mesh) {
        ImGui::Checkbox("Override the model's materials", &o.has_material);
        if (!o.has_material) return;
    }
    Material& m = o.material.lighting;
    colour("Ka (ambient)", m.ambient);
    colour("Kd (diffuse)", m.diffuse);
    colour("Ks (specular)", m.specular);
    ImGui::SliderFloat("Shininess", &m.shininess, 0.0f, 1000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    m.shininess = std::clamp(m.shininess, 0.0f, 10000.0f);
    o.has_material = true;

    bool textured = !o.material.texture.empty();
    if (ImGui::Checkbox("Texture", &textured)) {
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
    help_marker("A path relative to the scene file's folder; Enter applies. A file that cannot be read shows as a "
                "magenta checker.");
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
    ImGui::Combo("##kind", &st.add_shape_kind, kShapeNames, 5);
    st.add_shape_kind = std::clamp(st.add_shape_kind, 0, 4);
    ImGui::SameLine();
    if (ImGui::Button("Add shape")) {
        scene.objects.push_back(make_object(kShapes[st.add_shape_kind], int(scene.objects.size())));
        st.selected_object = int(scene.objects.size()) - 1;
    }
    ImGui::SameLine();
    if (ImGui::Button("Remove") && st.selected_object >= 0 && st.selected_object < int(scene.objects.size())) {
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
    if (ImGui::Button("Add model")) rq.add_model = true;
    help_marker("A model file assimp reads (OBJ, glTF, PLY, ...), relative to the current folder or absolute.");

    if (st.selected_object < 0 || st.selected_object >= int(scene.objects.size())) return;
    Object& o = scene.objects[st.selected_object];
    ImGui::PushID("object");
    ImGui::Separator();
    ImGui::InputText("Name", &o.name);
    ImGui::DragFloat3("Translate", &o.transform.translate.x, 0.02f);
    ImGui::DragFloat3("Rotate axis", &o.transform.rotate_axis.x, 0.01f, -1.0f, 1.0f);
    if (glm::length(o.transform.rotate_axis) < 1e-6f) o.transform.rotate_axis = {0.0f, 1.0f, 0.0f};
    ImGui::DragFloat("Rotate degrees", &o.transform.rotate_degrees, 0.5f, -360.0f, 360.0f);
    ImGui::DragFloat3("Scale", &o.transform.scale.x, 0.01f, -100.0f, 100.0f);
    keep_non_zero(o.transform.scale);
    if (ImGui::TreeNodeEx("Shape", ImGuiTreeNodeFlags_DefaultOpen)) {
        shape_section(o);
        ImGui::TreePop();
    }
    if (ImGui::TreeNodeEx("Material", ImGuiTreeNodeFlags_DefaultOpen)) {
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
    if (ImGui::Button("Add point")) add(LightType::Point);
    ImGui::SameLine();
    if (ImGui::Button("Add directional")) add(LightType::Directional);
    ImGui::SameLine();
    if (ImGui::Button("Remove##light") && st.selected_light >= 0 && st.selected_light < int(scene.lights.size())) {
        scene.lights.erase(scene.lights.begin() + st.selected_light);
        scene.light_animations.erase(scene.light_animations.begin() + st.selected_light);
        st.selected_light = std::min(st.selected_light, int(scene.lights.size()) - 1);
    }

    if (st.selected_light < 0 || st.selected_light >= int(scene.lights.size())) return;
    Light& l = scene.lights[st.selected_light];
    LightAnimation& a = scene.light_animations[st.selected_light];
    ImGui::PushID("light");
    ImGui::Separator();
    ImGui::Checkbox("On", &l.enabled);
    ImGui::SameLine();
    static constexpr const char* type_labels[] = {"Point", "Directional"};
    static constexpr LightType types[] = {LightType::Point, LightType::Directional};
    radio_row(type_labels, types, l.type);
    if (l.type == LightType::Point) {
        ImGui::DragFloat3("Position", &l.position.x, 0.05f);
    } else {
        ImGui::DragFloat3("Direction", &l.direction.x, 0.01f, -1.0f, 1.0f);
        if (glm::length(l.direction) < 1e-6f) l.direction = {0.0f, -1.0f, 0.0f};
    }
    colour("Ld (diffuse)", l.diffuse);
    colour("Ls (specular)", l.specular);
    if (l.type == LightType::Point) {
        ImGui::DragFloat3("Attenuation c, l, q", &l.attenuation.x, 0.002f, 0.0f, 10.0f, "%.3f");
        l.attenuation = glm::max(l.attenuation, glm::vec3(0.0f));
        if (l.attenuation == glm::vec3(0.0f)) l.attenuation.x = 1.0f;  // 1/0 is no light
        help_marker("1 / (c + l d + q d^2), d the distance to the light");
    }
    ImGui::Checkbox("Animate on a circle", &a.enabled);
    if (a.enabled) {
        if (l.type == LightType::Point) {
            ImGui::DragFloat3("Centre", &a.centre.x, 0.05f);
            ImGui::DragFloat("Radius", &a.radius, 0.02f, 0.01f, 1000.0f);
            a.radius = std::max(a.radius, 0.01f);
        }
        ImGui::DragFloat("Degrees per second", &a.degrees_per_second, 0.5f, -720.0f, 720.0f);
    }
    ImGui::PopID();
}

}  // namespace

const char* to_string(ViewLayout l) {
    switch (l) {
        case ViewLayout::Single: return "single";
        case ViewLayout::Grid: return "grid";
        case ViewLayout::Row: return "row";
        case ViewLayout::PitfallSplit: return "pitfall-split";
    }
    return "?";
}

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

PanelRequests draw_scene_panel(Scene& scene, PanelState& st, float width, float height) {
    PanelRequests rq;
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin("LightLab", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    ImGui::PushItemWidth(-150);
    if (ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) files_section(st, rq);
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) view_section(scene, st, rq);
    if (ImGui::CollapsingHeader("Camera")) camera_section(st, rq);
    if (ImGui::CollapsingHeader("Pitfalls")) pitfalls_section(st);
    if (ImGui::CollapsingHeader("Objects", ImGuiTreeNodeFlags_DefaultOpen)) objects_section(scene, st, rq);
    if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) lights_section(scene, st);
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
    ImGui::Begin("Messages", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
    if (!st.shader_error.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "Shader error: keeping the last good shaders");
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

void draw_view_label(float x, float y, const char* text) {
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    ImVec2 size = ImGui::CalcTextSize(text);
    dl->AddRectFilled(ImVec2(x + 4, y + 4), ImVec2(x + 12 + size.x, y + 8 + size.y), IM_COL32(0, 0, 0, 160), 3.0f);
    dl->AddText(ImVec2(x + 8, y + 6), IM_COL32(240, 240, 240, 255), text);
}

}  // namespace lightlab
