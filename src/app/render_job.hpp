// Headless rendering to images: one view, or the sheet's 3x3 comparison
// table. Shared by the render and grid commands, the GL tests and the bench,
// so every path draws through the same code as the window.
#pragma once

#include "gpu/renderer.hpp"
#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <array>
#include <string>
#include <vector>

namespace lightlab {

// Render one view into an offscreen target of w x h with `msaa` samples
// (0 = exactly one sample per pixel) and read it back, top row first.
Image render_view(Renderer& renderer, const Scene& scene, const ViewSettings& view, int width, int height,
                  int msaa);

// The grid's order: rows flat, Gouraud, Phong; columns a, ad, ads.
constexpr std::array<ShadingMode, 3> kGridRows{ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
constexpr std::array<TermSet, 3> kGridColumns{TermSet::A, TermSet::AD, TermSet::ADS};
const char* grid_row_label(ShadingMode m);   // "Flat", "Gouraud", "Phong"
const char* grid_column_label(TermSet t);    // "Ambient", "Ambient + Diffuse", ...

struct GridImage {
    Image composed;            // labelled table
    std::vector<Image> cells;  // 9, row-major (row = shading, column = terms)
    int label_width = 0;       // left margin with the row labels
    int label_height = 0;      // top margin with the column labels
    int gap = 0;               // pixels between cells
};

// The specular model and pitfalls come from `base`; shading and terms vary.
GridImage render_grid(Renderer& renderer, const Scene& scene, const ViewSettings& base, int cell_width,
                      int cell_height, int msaa);

}  // namespace lightlab
