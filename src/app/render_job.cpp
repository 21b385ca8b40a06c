// Headless views and the labelled comparison table.
#include "app/render_job.hpp"

#include "app/label_text.hpp"
#include "gpu/frame_target.hpp"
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
    bind_default_framebuffer();
    return img;
}

GridImage render_grid(Renderer& renderer, const Scene& scene, const ViewSettings& base, int cell_width,
                      int cell_height, int msaa) {
    GridImage g;
    g.gap = 2;
    const Viewport table{0, 0, 3 * cell_width + 2 * g.gap, 3 * cell_height + 2 * g.gap};
    const std::vector<ViewCell> views = layout_views(ViewLayout::Grid, table, base, g.gap);
    for (const ViewCell& v : views)
        g.cells.push_back(render_view(renderer, scene, v.view, v.viewport.width, v.viewport.height, msaa));

    // --- Layout: labels sized to the cells, so small tables stay readable ---
    LabelFont font;
    float px = std::clamp(cell_height / 12.0f, 12.0f, 22.0f);
    for (TermSet col : kGridColumns)  // shrink until the longest column label fits its cell
        while (px > 9.0f && font.measure(grid_column_label(col), px) > cell_width - 8) px -= 1.0f;
    g.label_height = int(px * 1.8f);
    float widest_row = 0;
    for (ShadingMode row : kGridRows) widest_row = std::max(widest_row, font.measure(grid_row_label(row), px));
    g.label_width = int(widest_row) + 16;
    const int W = g.label_width + table.width, H = g.label_height + table.height;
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
        float y = g.label_height + r * (cell_height + g.gap) + (cell_height - px * 1.2f) / 2;
        font.draw(g.composed, 8, y, text, px, ink);
    }
    for (std::size_t i = 0; i < views.size(); ++i) {  // each cell where the layout put it (GL rows go up)
        const Viewport& vp = views[i].viewport;
        const int ox = g.label_width + vp.x, oy = g.label_height + table.height - vp.y - vp.height;
        for (int y = 0; y < vp.height; ++y)
            std::memcpy(g.composed.at(ox, oy + y), g.cells[i].at(0, y), std::size_t(vp.width) * 3);
    }
    return g;
}

}  // namespace lightlab
