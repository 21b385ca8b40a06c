// The exercise window's view layout (see exercise_layout.hpp).
#include "app/exercise_layout.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lightlab {

ExerciseViewsLayout layout_exercise_views(float width, float height, int image_width, int image_height,
                                          float caption, float gap) {
    const float aspect = float(image_height) / float(std::max(image_width, 1));  // 1 for the check's 128x128
    ExerciseViewsLayout best;
    best.width = -1.0f;
    // A row first: at equal sizes it keeps the three pictures side by side.
    for (const auto& [columns, rows] : {std::pair{3, 1}, std::pair{2, 2}, std::pair{1, 3}}) {
        const float by_width = (width - gap * float(columns + 1)) / float(columns);
        const float by_height = ((height - gap * float(rows + 1)) / float(rows) - caption) / aspect;
        const float w = std::floor(std::min(by_width, by_height));
        if (w > best.width) best = {columns, rows, w, 0.0f, 0.0f};
    }
    // Enlarged only: a window too small for the pictures scrolls them off
    // its edge rather than shrinking the pixels the check judges.
    best.width = std::max(best.width, float(image_width));
    best.height = std::floor(best.width * aspect);
    best.used_height = float(best.rows) * (best.height + caption + gap) + gap;
    best.left = std::max(0.0f, std::floor((width - float(best.columns) * (best.width + gap) - gap) / 2.0f));
    return best;
}

}  // namespace lightlab
