// Where the exercise window puts its three views (student | reference |
// difference) beside the panel: as large as the area allows, each square
// to the check's picture, in a row, a 2x2 grid or a column, whichever gives
// the largest views, centred across the area; with the editor, the views' part of the area, the
// editor having the rest. Pure maths, no ImGui: tested in
// tests/cpu/test_exercise_layout.cpp. See also app/exercise_panel.cpp
// (draw_exercise_views, which draws into it).
#pragma once

namespace lightlab {

struct ExerciseViewsLayout {
    int columns = 3, rows = 1;
    float width = 0, height = 0;  // one view's picture, points (whole)
    float used_height = 0;        // the area's height the views take, captions and gaps included
    float left = 0;               // the views centred across the area: the space left of the first column
    // The top left of view i's caption, from the area's top left (the
    // picture is `caption` below it): row by row.
    float cell_x(int i, float gap) const { return left + gap + float(i % columns) * (width + gap); }
    float cell_y(int i, float gap, float caption) const { return gap + float(i / columns) * (height + caption + gap); }
};

// The views in an area of `width` x `height` points, for pictures of
// `image_width` x `image_height`, each under a `caption` line, `gap` between
// them and at the area's edges (with the editor, the area is the part of
// the window it leaves the views: the editor then starts at used_height).
// Never smaller than the picture itself.
ExerciseViewsLayout layout_exercise_views(float width, float height, int image_width, int image_height,
                                          float caption, float gap);

}  // namespace lightlab
