// The sheet's comparison table: nine cells that differ as the sheet says,
// laid out with readable labels.
#include "gl_test_support.hpp"

#include <algorithm>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlGrid : public GlTest {};

double brightness(const Image& img) {
    double sum = 0;
    for (std::uint8_t v : img.pixels) sum += v;
    return sum / img.pixels.size();
}

// Does any pixel in the rectangle differ from the margin colour (text ink)?
int ink_pixels(const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) n += img.at(x, y)[0] > 128;
    return n;
}

}  // namespace

TEST_F(GlGrid, NineCellsDifferAsTheSheetSays) {
    Scene scene = sphere_scene(LightType::Point, 16, 8);  // coarse, so the rows differ
    sync_scene(scene);
    GridImage g = render_grid(renderer(), scene, ViewSettings::from_scene(scene), 96, 72, 0);
    ASSERT_EQ(g.cells.size(), 9u);
    auto cell = [&](int row, int col) -> const Image& { return g.cells[row * 3 + col]; };

    // Ambient does not depend on the normal: the same in every shading mode.
    EXPECT_EQ(diff_images(cell(0, 0), cell(1, 0), {}).max, 0);
    EXPECT_EQ(diff_images(cell(1, 0), cell(2, 0), {}).max, 0);

    for (int row = 0; row < 3; ++row) {
        // Each column adds light: a < ad < ads.
        EXPECT_GT(brightness(cell(row, 1)), brightness(cell(row, 0)) + 5) << "row " << row;
        EXPECT_GT(brightness(cell(row, 2)), brightness(cell(row, 1)) + 0.2) << "row " << row;
    }
    for (int col = 1; col < 3; ++col) {
        // With diffuse on, flat, Gouraud and Phong all differ, flat the most.
        double flat_phong = diff_images(cell(0, col), cell(2, col), {}).mean;
        double gouraud_phong = diff_images(cell(1, col), cell(2, col), {}).mean;
        EXPECT_GT(gouraud_phong, 0.05) << "column " << col;
        EXPECT_GT(flat_phong, gouraud_phong) << "column " << col;
    }

    // Layout: three columns and three rows of cells behind the label margins.
    EXPECT_EQ(g.composed.width, g.label_width + 3 * 96 + 2 * g.gap);
    EXPECT_EQ(g.composed.height, g.label_height + 3 * 72 + 2 * g.gap);
    for (int c = 0; c < 3; ++c) {
        int x0 = g.label_width + c * (96 + g.gap);
        EXPECT_GT(ink_pixels(g.composed, x0, 0, x0 + 96, g.label_height), 20) << "column label " << c;
        EXPECT_EQ(diff_images(cell(0, c), cell(0, c), {}).max, 0);
    }
    for (int r = 0; r < 3; ++r) {
        int y0 = g.label_height + r * (72 + g.gap);
        EXPECT_GT(ink_pixels(g.composed, 0, y0, g.label_width, y0 + 72), 20) << "row label " << r;
        // The cell is copied into place unchanged.
        const Image& src = cell(r, 1);
        int x0 = g.label_width + 96 + g.gap;
        int same = 0;
        for (int y = 0; y < 72; ++y)
            for (int x = 0; x < 96; ++x) same += std::equal(src.at(x, y), src.at(x, y) + 3, g.composed.at(x0 + x, y0 + y));
        EXPECT_EQ(same, 96 * 72);
    }
    if (HasFailure()) write_png(g.composed, std::string(LIGHTLAB_TEST_OUT) + "/grid-failed.png");
}
