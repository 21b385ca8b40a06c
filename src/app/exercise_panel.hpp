// The exercise window's ImGui: the panel on the left (the exercise's title,
// the check's state, compile log and warnings, the checklist with a tick, a
// cross or [--] (waiting, not applicable) per step, the marked pixel's
// numbers, the scene and the light; every text wrapped at its edge, in the
// chosen language) and the three views beside it (student | reference |
// difference, app/exercise_layout), each with a square around the marked
// pixel. The panel asks; the window carries out.
#pragma once

#include "app/exercise_views.hpp"
#include "exercise/judge.hpp"
#include "scene/language.hpp"
#include "ui/strings.hpp"

#include <array>
#include <optional>
#include <string>

namespace lightlab {

// What the panel says about the check, one line in the window's language:
// a string of the table, its "%s" (if it has one) filled with `detail`.
struct ExerciseStatus {
    StringId text;
    std::string detail;
};

// The line in `language`.
std::string exercise_status_text(const ExerciseStatus& status, Language language);

struct ExercisePanelState {
    const CheckReport* report = nullptr;  // the last check's (null: none yet)
    bool checking = false;
    std::optional<ExerciseStatus> status;  // "shaders reloaded", why the last good program stays, ...
    std::size_t scene = 0;                // shown: into Exercise::scenes
    std::string selected_step;            // the step whose row was clicked (not a passed one)
    std::optional<std::array<int, 2>> marker;  // its pixel (a failed step's)
};

struct ExercisePanelRequests {
    std::optional<std::size_t> scene;  // show this scene (a step's, or the combo's), from its start
    bool step_selected = false;        // a step not passed clicked: selected_step (and for a cross, marker) set
    bool light_moved = false;
    bool reset = false;                // the scene's camera and light as the exercise has them
};

// `shown`: the scene as shown (the light is edited in place). `views` are
// drawn once fresh (not while they wait to be drawn again).
ExercisePanelRequests draw_exercise_panel(const Exercise& exercise, Language language, ExercisePanelState& st,
                                          ExerciseScene& shown, const ExerciseViews* views, float width,
                                          float height);

// The three views in the window's area right of x = `left` (points), laid
// out by layout_exercise_views (app/exercise_layout.hpp), enlarged with
// nearest filtering; returns the height they took (the editor goes below).
float draw_exercise_views(const ExerciseViews& views, Language language, const std::optional<std::array<int, 2>>& marker,
                          float left, float width, float height);

}  // namespace lightlab
