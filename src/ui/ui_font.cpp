// The UI font (see ui_font.hpp).
#include "ui/ui_font.hpp"

#include "ui/strings.hpp"

#include <imgui.h>

#include <fstream>

namespace lightlab {

static_assert(sizeof(ImWchar) == sizeof(std::uint16_t), "ui_glyph_ranges() is in ImGui's 16-bit format");

ImFont* load_ui_font(float size_pixels, std::string* error, const std::string& path) {
    // ImGui asserts on a file it cannot open: check first, and say what to install.
    if (!std::ifstream(path, std::ios::binary).good()) {
        if (error) *error = path + ": cannot read the UI font (Debian package fonts-dejavu-core)";
        return nullptr;
    }
    if (!(size_pixels > 0.0f)) {
        if (error) *error = path + ": font size must be positive";
        return nullptr;
    }
    ImGuiIO& io = ImGui::GetIO();
    ImFontConfig config;
    config.OversampleH = 2;  // ImGui's defaults are 3x1; 2x1 halves the atlas at no visible cost
    ImFont* font = io.Fonts->AddFontFromFileTTF(path.c_str(), size_pixels, &config,
                                                reinterpret_cast<const ImWchar*>(ui_glyph_ranges()));
    if (!font) {
        if (error) *error = path + ": not a TrueType font ImGui can read";
        return nullptr;
    }
    io.FontDefault = font;
    return font;
}

}  // namespace lightlab
