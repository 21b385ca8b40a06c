// What each of the shaders' mistakes needs to show, and the demonstration
// scene where it does (scenes/demos/): the window offers them beside a
// mistake that app/pitfall_visibility.hpp measured as not shown. Named as
// pitfall_names() spells them (scene/enum_names.hpp); a name without a
// demonstration is an error, not some other mistake's. No GL.
// See also tests/cpu/test_pitfall_demos.cpp, docs/lab-maths.md.
#pragma once

#include "scene/scene.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace lightlab {

struct UnknownPitfall : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// What a mistake needs to show, one sentence in the UI's language.
// Throws UnknownPitfall for a name that is not one of the shaders' pitfalls.
const char* pitfall_needs(std::string_view name);

// The demonstration scene for a mistake (data_dir()/scenes/demos/...), and
// the mistakes to switch on there (normal_w1 shows only with normal_with_world).
// Throws UnknownPitfall as pitfall_needs() does.
struct PitfallDemo {
    std::string scene_path;
    Pitfalls pitfalls;
};
PitfallDemo pitfall_demo(std::string_view name);

}  // namespace lightlab
