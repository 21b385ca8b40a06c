// The UI font: DejaVu Sans (Debian's fonts-dejavu-core) loaded into Dear
// ImGui's atlas with every glyph the UI strings use (ui/strings.hpp's
// ui_glyph_ranges(): Hungarian's ő and ű are in Latin Extended-A, which
// ImGui's default font lacks). No GL: the renderer backend uploads the atlas.
#pragma once

#include <string>

struct ImFont;

namespace lightlab {

inline constexpr const char* kUiFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Add the font at `size_pixels` (multiply by the display's DPI scale) to the
// current ImGui context's atlas and make it the default. Call before the
// atlas is built (before the backend's first NewFrame). On failure returns
// nullptr with one line in `error` naming the file (ImGui's own font stays,
// without ő and ű), never aborts. `path` is for tests; the UI uses the default.
ImFont* load_ui_font(float size_pixels, std::string* error = nullptr, const std::string& path = kUiFontPath);

}  // namespace lightlab
