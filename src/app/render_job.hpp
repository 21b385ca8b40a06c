// Headless rendering to images: one view, or the sheet's 3x3 comparison
// table. Shared by the render and grid commands, the GL tests and the bench,
// so every path draws through the same code as the window.
#pragma once

#include "app/view_layout.hpp"
#include "gpu/renderer.hpp"
#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace lightlab {

// Render one view into an offscreen target of w x h with `msaa` samples
// (0 = exactly one sample per pixel) and read it back, top row first.
Image render_view(Renderer& renderer, const Scene& scene, const ViewSettings& view, int width, int height,
                  int msaa);

struct GridImage {
    Image composed;            // labelled table
    std::vector<Image> cells;  // 9, row-major (row = shading, column = terms)
    int label_width = 0;       // left margin with the row labels
    int label_height = 0;      // top margin with the column labels
    int gap = 0;               // pixels between cells
};

// The specular model and pitfalls come from `base`; shading and terms vary
// (the grid of app/view_layout.hpp, `gap` pixels apart).
GridImage render_grid(Renderer& renderer, const Scene& scene, const ViewSettings& base, int cell_width,
                      int cell_height, int msaa);

}  // namespace lightlab
