// The exercise window's shader editor (see shader_editor.hpp).
#include "app/shader_editor.hpp"

#include "platform/page_services.hpp"
#include "scene/atomic_file.hpp"
#include "ui/strings.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace lightlab {

void ShaderEditor::load(const ExerciseConfig& cfg, const Exercise& exercise) {
    const std::string names[2] = {exercise.vertex_file, exercise.fragment_file};
    for (std::size_t i = 0; i < files.size(); ++i) {
        File& f = files[i];
        const bool unsaved = !f.path.empty() && f.text != f.saved;
        f.name = names[i];
        f.path = (std::filesystem::path(cfg.dir) / names[i]).string();
        std::ifstream in(f.path, std::ios::binary);
        f.saved.assign(std::istreambuf_iterator<char>(in), {});
        if (!unsaved) f.text = f.saved;  // an edit not yet saved is the student's work: kept
    }
}

bool ShaderEditor::modified() const {
    for (const File& f : files)
        if (f.text != f.saved) return true;
    return false;
}

bool ShaderEditor::save() {
    bool any = false;
    for (File& f : files) {
        if (f.text == f.saved) continue;
        try {
            write_file_atomically(f.path, f.text);  // never half a file (scene/atomic_file)
            f.saved = f.text;
            message_ = "saved " + f.name;
            any = true;
            page_persist_files();  // in a browser: kept for the next visit (platform/page_services.hpp)
        } catch (const std::exception& e) {
            message_ = e.what();  // the text stays in the editor
        }
    }
    return any;
}

bool ShaderEditor::draw(float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
    ImGui::Begin(tr(StringId::ShaderEditor), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                          ImGuiWindowFlags_NoCollapse);
    bool saved = false;
    if (ImGui::Button(tr(StringId::SaveAndCheck))) saved = save();
    ImGui::SameLine();
    if (modified()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s", tr(StringId::EditorModified));
    else ImGui::TextDisabled("%s", message_.c_str());
    // Both files at once, the vertex shader above the fragment shader: the
    // sheet's steps go back and forth between them.
    const float each = (ImGui::GetContentRegionAvail().y - 2.0f * ImGui::GetTextLineHeightWithSpacing()) / 2.0f;
    for (File& f : files) {
        ImGui::TextUnformatted((f.name + (f.text != f.saved ? " *" : "")).c_str());
        ImGui::InputTextMultiline(("##" + f.name).c_str(), &f.text, ImVec2(-1.0f, std::max(each, 40.0f)),
                                  ImGuiInputTextFlags_AllowTabInput);
    }
    ImGui::End();
    return saved;
}

}  // namespace lightlab
