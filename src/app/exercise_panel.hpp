// The exercise window's ImGui: the panel on the left (the exercise's title,
// the check's state and compile log, the checklist with a tick or a cross
// per step, the marked pixel's numbers, the scene and the light) and the
// three views beside it (student | reference | difference), each with a
// square around the marked pixel. The panel asks; the window carries out.
#pragma once

#include "app/exercise_views.hpp"
#include "exercise/judge.hpp"
#include "scene/language.hpp"

#include <array>
#include <optional>
#include <string>

namespace lightlab {

struct ExercisePanelState {
    const CheckReport* report = nullptr;  // the last check's (null: none yet)
    bool checking = false;
    std::string status;                   // one line: "shaders reloaded", why the last good program stays, ...
    std::size_t scene = 0;                // shown: into Exercise::scenes
    std::string selected_step;            // the step whose cross was clicked
    std::optional<std::array<int, 2>> marker;  // its pixel
};

struct ExercisePanelRequests {
    std::optional<std::size_t> scene;  // show this scene (a step's, or the combo's), from its start
    bool step_selected = false;        // a cross clicked: selected_step and marker are set
    bool light_moved = false;
    bool reset = false;                // the scene's camera and light as the exercise has them
};

// `shown`: the scene as shown (the light is edited in place). `views` are
// drawn once fresh (not while they wait to be drawn again).
ExercisePanelRequests draw_exercise_panel(const Exercise& exercise, Language language, ExercisePanelState& st,
                                          ExerciseScene& shown, const ExerciseViews* views, float width,
                                          float height);

// The three views in the window's area right of x = `left` (points), each
// scaled by a whole number so pixels stay square.
void draw_exercise_views(const ExerciseViews& views, const std::optional<std::array<int, 2>>& marker, float left,
                         float width, float height);

}  // namespace lightlab
