// How a picture is split into views: one, the 3x3 comparison grid (rows
// flat / Gouraud / Phong, columns a / ad / ads), the 1x3 row, or the
// pitfall split. One function for every command that draws views: the
// window's scene area (app/window_app.cpp), the grid PNG
// (app/render_job.cpp) and the bench's frame (app/bench_command.cpp).
#pragma once

#include "gpu/renderer.hpp"
#include "scene/enum_names.hpp"
#include "scene/scene.hpp"
#include "ui/scene_panel.hpp"

#include <array>
#include <string>
#include <vector>

namespace lightlab {

// The grid's order: rows flat, Gouraud, Phong; columns a, ad, ads.
constexpr std::array<ShadingMode, 3> kGridRows{ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
constexpr std::array<TermSet, 3> kGridColumns{TermSet::A, TermSet::AD, TermSet::ADS};
const char* grid_row_label(ShadingMode m);   // "Flat", "Gouraud", "Phong"
const char* grid_column_label(TermSet t);    // "Ambient", "Ambient + Diffuse", ...

// One view: where it is drawn, how, and the label the window shows over it.
struct ViewCell {
    Viewport viewport;
    ViewSettings view;
    std::string label;  // empty: none
};

// The views of `layout` over `area` (GL pixels, y from the bottom), `gap`
// pixels between cells, listed top row first, left to right. `base` is how
// every view is drawn, its pitfalls the ones switched on: the grid varies
// shading and terms, the row shading; the pitfall split draws its left
// half without the pitfalls and its right half with them.
std::vector<ViewCell> layout_views(ViewLayout layout, const Viewport& area, const ViewSettings& base, int gap);

// The layout by its name (scene/enum_names.hpp, as --view names them); anything else: single.
ViewLayout layout_from_name(const std::string& name);

}  // namespace lightlab
