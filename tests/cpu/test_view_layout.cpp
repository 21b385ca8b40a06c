// The one view layout (app/view_layout.hpp) the window, `grid` and `bench`
// share: cells top row first, the gap between them, what each cell draws,
// and the grid PNG's table tiled exactly by its nine cells.
#include "app/view_layout.hpp"
#include "ui/strings.hpp"

#include <gtest/gtest.h>

using namespace lightlab;

namespace {

ViewSettings with_pitfall() {
    ViewSettings base;
    base.pitfalls.no_renormalize = true;
    base.debug_view = DebugView::Di;
    return base;
}

}  // namespace

TEST(ViewLayout, SingleIsTheWholeAreaAsGiven) {
    const Viewport area{400, 0, 880, 800};
    const std::vector<ViewCell> cells = layout_views(ViewLayout::Single, area, with_pitfall(), 4);
    ASSERT_EQ(cells.size(), 1u);
    EXPECT_EQ(cells[0].viewport.x, 400);
    EXPECT_EQ(cells[0].viewport.width, 880);
    EXPECT_EQ(cells[0].viewport.height, 800);
    EXPECT_TRUE(cells[0].view.pitfalls.no_renormalize);
    EXPECT_TRUE(cells[0].label.empty());
}

TEST(ViewLayout, GridRowsAreShadingColumnsAreTermsTopRowFirst) {
    const int gap = 4;
    const Viewport area{10, 0, 3 * 100 + 2 * gap, 3 * 50 + 2 * gap};
    const std::vector<ViewCell> cells = layout_views(ViewLayout::Grid, area, with_pitfall(), gap);
    ASSERT_EQ(cells.size(), 9u);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const ViewCell& cell = cells[std::size_t(r * 3 + c)];
            EXPECT_EQ(cell.view.shading, kGridRows[std::size_t(r)]);
            EXPECT_EQ(cell.view.terms, kGridColumns[std::size_t(c)]);
            EXPECT_TRUE(cell.view.pitfalls.no_renormalize);       // the pitfalls apply to every cell
            EXPECT_EQ(cell.view.debug_view, DebugView::Di);  // so do the false-colour views
            EXPECT_EQ(cell.viewport.width, 100);
            EXPECT_EQ(cell.viewport.height, 50);
            EXPECT_EQ(cell.viewport.x, 10 + c * (100 + gap));
            EXPECT_EQ(cell.viewport.y, (2 - r) * (50 + gap));  // GL rows go up: the top row is highest
        }
    EXPECT_EQ(cells[0].label, "Flat / a");
    EXPECT_EQ(cells[8].label, "Phong / ads");
}

TEST(ViewLayout, GridLeavesWhatDoesNotDivideAtTheBottomRight) {
    const Viewport area{0, 0, 302, 152};  // 2 pixels more each way than three cells of 100x50
    const std::vector<ViewCell> cells = layout_views(ViewLayout::Grid, area, ViewSettings{}, 0);
    ASSERT_EQ(cells.size(), 9u);
    EXPECT_EQ(cells[0].viewport.y + cells[0].viewport.height, 152);  // the top row touches the top
    EXPECT_EQ(cells[8].viewport.y, 2);
    EXPECT_EQ(cells[8].viewport.x + cells[8].viewport.width, 300);
}

TEST(ViewLayout, RowIsTheThreeShadingsWithTheSceneTerms) {
    ViewSettings base = with_pitfall();
    base.terms = TermSet::AD;
    const std::vector<ViewCell> cells = layout_views(ViewLayout::Row, {0, 0, 308, 100}, base, 4);
    ASSERT_EQ(cells.size(), 3u);
    for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(cells[c].view.shading, kGridRows[c]);
        EXPECT_EQ(cells[c].view.terms, TermSet::AD);
        EXPECT_EQ(cells[c].viewport.height, 100);
        EXPECT_EQ(cells[c].viewport.x, int(c) * 104);
    }
    EXPECT_EQ(cells[1].label, "Gouraud (ad)");
}

TEST(ViewLayout, PitfallSplitDrawsTheLeftHalfRightAndTheRightHalfWithThePitfalls) {
    const std::vector<ViewCell> cells = layout_views(ViewLayout::PitfallSplit, {0, 0, 204, 100}, with_pitfall(), 4);
    ASSERT_EQ(cells.size(), 2u);
    EXPECT_FALSE(cells[0].view.pitfalls.no_renormalize);
    EXPECT_TRUE(cells[1].view.pitfalls.no_renormalize);
    EXPECT_EQ(cells[0].viewport.width, 100);
    EXPECT_EQ(cells[1].viewport.x, 104);
    EXPECT_NE(cells[1].label.find("not re-normalized"), std::string::npos) << cells[1].label;
}

// Every word of the label in the chosen language.
TEST(ViewLayout, PitfallSplitLabelsAreInTheChosenLanguage) {
    ViewSettings base = with_pitfall();
    base.pitfalls.normal_with_world = true;
    set_language(Language::Hungarian);
    const std::vector<ViewCell> hu = layout_views(ViewLayout::PitfallSplit, {0, 0, 204, 100}, base, 4);
    set_language(Language::English);
    const std::vector<ViewCell> en = layout_views(ViewLayout::PitfallSplit, {0, 0, 204, 100}, base, 4);
    EXPECT_EQ(hu[0].label, "Helyes");
    EXPECT_EQ(hu[1].label, "A hibákkal: normál a világ-mátrixszal, nincs újranormálva");
    EXPECT_EQ(en[1].label, "With the mistakes: normals by world, not re-normalized");
}

TEST(ViewLayout, NamesAsTheCommandLineGivesThem) {
    EXPECT_EQ(layout_from_name("grid"), ViewLayout::Grid);
    EXPECT_EQ(layout_from_name("row"), ViewLayout::Row);
    EXPECT_EQ(layout_from_name("pitfall-split"), ViewLayout::PitfallSplit);
    EXPECT_EQ(layout_from_name("single"), ViewLayout::Single);
}
