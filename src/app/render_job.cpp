// Headless views and the labelled comparison table.
#include "app/render_job.hpp"

#include "app/label_text.hpp"
#include "gpu/framebuffer.hpp"

#include <algorithm>
#include <cstring>

namespace lightlab {

Image render_view(Renderer& renderer, const Scene& scene, const ViewSettings& view, int width, int height,
                  int msaa) {
    Framebuffer target(width, height, msaa);
    target.bind();
    renderer.draw(scene, view, {0, 0, width, height});
    Image img = target.read_rgb();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
}

const char* grid_row_label(ShadingMode m) {
    switch (m) {
        case ShadingMode::Flat: return "Flat";
        case ShadingMode::Gouraud: return "Gouraud";
        case ShadingMode::Phong: return "Phong";
    }
    return "?";
}

const char* grid_column_label(TermSet t) {
    switch (t) {
        case TermSet::A: return "Ambient";
        case TermSet::AD: return "Ambient + Diffuse";
        case TermSet::ADS: return "Ambient + Diffuse + Specular";
    }
    return "?";
}

GridImage render_grid(Renderer& renderer, const Scene& scene, const ViewSettings& base, int cell_width,
                      int cell_height, int msaa) {
    GridImage g;
    for (ShadingMode row : kGridRows)
        for (TermSet col : kGridColumns) {
            ViewSettings v = base;
            v.shading = row;
            v.terms = col;
            g.cells.push_back(render_view(renderer, scene, v, cell_width, cell_height, msaa));
        }

    // --- Layout: labels sized to the cells, so small tables stay readable ---
    LabelFont font;
    float px = std::clamp(cell_height / 12.0f, 12.0f, 22.0f);
    for (TermSet col : kGridColumns)  // shrink until the longest column label fits its cell
        while (px > 9.0f && font.measure(grid_column_label(col), px) > cell_width - 8) px -= 1.0f;
    g.gap = 2;
    g.label_height = int(px * 1.8f);
    float widest_row = 0;
    for (ShadingMode row : kGridRows) widest_row = std::max(widest_row, font.measure(grid_row_label(row), px));
    g.label_width = int(widest_row) + 16;
    const int W = g.label_width + 3 * cell_width + 2 * g.gap;
    const int H = g.label_height + 3 * cell_height + 2 * g.gap;
    g.composed = Image(W, H, 3);
    std::fill(g.composed.pixels.begin(), g.composed.pixels.end(), std::uint8_t(32));  // dark grey margins
    const glm::vec3 ink(0.95f);

    for (int c = 0; c < 3; ++c) {
        const char* text = grid_column_label(kGridColumns[c]);
        float x = g.label_width + c * (cell_width + g.gap) + (cell_width - font.measure(text, px)) / 2;
        font.draw(g.composed, x, (g.label_height - px * 1.2f) / 2, text, px, ink);
    }
    for (int r = 0; r < 3; ++r) {
        const char* text = grid_row_label(kGridRows[r]);
        float label_y = g.label_height + r * (cell_height + g.gap) + (cell_height - px * 1.2f) / 2;
        font.draw(g.composed, 8, label_y, text, px, ink);
        for (int c = 0; c < 3; ++c) {
            const Image& cell = g.cells[r * 3 + c];
            int ox = g.label_width + c * (cell_width + g.gap), oy = g.label_height + r * (cell_height + g.gap);
            for (int y = 0; y < cell_height; ++y)
                std::memcpy(g.composed.at(ox, oy + y), cell.at(0, y), std::size_t(cell_width) * 3);
        }
    }
    return g;
}

}  // namespace lightlab
