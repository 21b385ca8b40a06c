// The exercise window's three views beside the panel (app/exercise_layout):
// as large as the area allows, square, inside it, in whichever arrangement
// gives the largest; never below the check's own size.
#include "app/exercise_layout.hpp"

#include <gtest/gtest.h>

#include <utility>

using namespace lightlab;

namespace {

constexpr float kCaption = 21.0f, kGap = 8.0f;  // ImGui's line with spacing and item spacing at the UI's 16 px font

// The views' right and bottom edges inside the area; none overlapping.
void expect_inside(const ExerciseViewsLayout& l, float width, float height) {
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        EXPECT_LE(l.cell_x(i, kGap) + l.width, width - kGap);
        EXPECT_LE(l.cell_y(i, kGap, kCaption) + kCaption + l.height, height - kGap);
        for (int j = 0; j < i; ++j) {
            const bool apart_x = l.cell_x(i, kGap) >= l.cell_x(j, kGap) + l.width + kGap ||
                                 l.cell_x(j, kGap) >= l.cell_x(i, kGap) + l.width + kGap;
            const bool apart_y = l.cell_y(i, kGap, kCaption) >= l.cell_y(j, kGap, kCaption) + kCaption + l.height ||
                                 l.cell_y(j, kGap, kCaption) >= l.cell_y(i, kGap, kCaption) + kCaption + l.height;
            EXPECT_TRUE(apart_x || apart_y) << "views " << j << " and " << i << " overlap";
        }
    }
    EXPECT_LE(l.used_height, height);
}

}  // namespace

// 1400x860 beside the 380-point panel: before, two 128 px steps (256) in
// a row, two thirds of the area empty. A 2x2 grid gives 397.
TEST(ExerciseLayout, FillsTheAreaBesideThePanel) {
    const ExerciseViewsLayout l = layout_exercise_views(1020, 860, 128, 128, kCaption, kGap);
    EXPECT_EQ(l.columns, 2);
    EXPECT_EQ(l.rows, 2);
    EXPECT_EQ(l.width, l.height) << "square, as the check's 128x128";
    EXPECT_FLOAT_EQ(l.width, 397.0f);  // (860 - 3 * 8) / 2 - 21, the height's limit
    expect_inside(l, 1020, 860);
    // Larger than a row of three could be: (1020 - 4 * 8) / 3 = 329.
    EXPECT_GT(l.width, 329.0f);
    // Centred across the area: the same space left and right, to a point.
    const float right = 1020.0f - (l.cell_x(1, kGap) + l.width + kGap);
    EXPECT_NEAR(l.left, right, 1.0f);
    EXPECT_GT(l.left, 0.0f);
}

// A wide, low area (the editor below the views): the row of three.
TEST(ExerciseLayout, ARowWhenTheAreaIsWide) {
    const ExerciseViewsLayout l = layout_exercise_views(1020, 430, 128, 128, kCaption, kGap);
    EXPECT_EQ(l.columns, 3);
    EXPECT_EQ(l.rows, 1);
    EXPECT_FLOAT_EQ(l.width, 329.0f);
    EXPECT_FLOAT_EQ(l.used_height, 329.0f + kCaption + 2 * kGap);  // the editor starts there
    expect_inside(l, 1020, 430);
}

// A narrow, tall area: a column of three.
TEST(ExerciseLayout, AColumnWhenTheAreaIsTall) {
    const ExerciseViewsLayout l = layout_exercise_views(300, 1200, 128, 128, kCaption, kGap);
    EXPECT_EQ(l.columns, 1);
    EXPECT_EQ(l.rows, 3);
    EXPECT_FLOAT_EQ(l.width, 284.0f);  // 300 - 2 * 8
    expect_inside(l, 300, 1200);
}

// The window sizes the brief names, each inside and at least the check's size.
TEST(ExerciseLayout, EveryWindowSizeFromSmallToLarge) {
    for (const auto& [w, h] : {std::pair{1024.0f, 768.0f}, std::pair{1280.0f, 720.0f}, std::pair{1400.0f, 860.0f},
                              std::pair{1920.0f, 1080.0f}}) {
        SCOPED_TRACE(w);
        const ExerciseViewsLayout l = layout_exercise_views(w - 380.0f, h, 128, 128, kCaption, kGap);
        EXPECT_GE(l.width, 256.0f) << "at least twice the check's pixels";
        expect_inside(l, w - 380.0f, h);
    }
}

// Too small an area: the pictures keep their size (the window scrolls them off) rather than shrink.
TEST(ExerciseLayout, NeverBelowThePicturesSize) {
    const ExerciseViewsLayout l = layout_exercise_views(200, 150, 128, 128, kCaption, kGap);
    EXPECT_FLOAT_EQ(l.width, 128.0f);
    EXPECT_FLOAT_EQ(l.height, 128.0f);
    EXPECT_FLOAT_EQ(l.left, 0.0f) << "starts at the area's edge, not left of it";
}

// A picture not square keeps its aspect.
TEST(ExerciseLayout, KeepsAWidePicturesAspect) {
    const ExerciseViewsLayout l = layout_exercise_views(1020, 860, 160, 120, kCaption, kGap);
    EXPECT_NEAR(l.height / l.width, 0.75f, 1.0f / l.width);
    expect_inside(l, 1020, 860);
}
