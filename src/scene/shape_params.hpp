// The built-in shapes' parameters, one table: which keys each ShapeKind has,
// the ShapeParams member each sets, what a scene file may ask of it and how
// the panel edits it. The scene file reader and writer (scene/scene_file*.cpp)
// and the scene panel (ui/scene_panel.cpp) all loop over it, so a parameter
// is added here once. See also docs/scene-format.md, which lists the keys.
#pragma once

#include "scene/scene.hpp"

#include <span>

namespace lightlab {

// One parameter; exactly one of real, count and flag is set.
struct ShapeParam {
    const char* key;                     // the scene file's key
    float ShapeParams::*real = nullptr;  // a number > 0
    int ShapeParams::*count = nullptr;   // a whole number in [min, max]
    bool ShapeParams::*flag = nullptr;   // written only when true; no widget
    int min = 0;                         // count: the least a file may ask
    int max = 0;                         // count: the most (it bounds allocations)
    // --- The panel (none when label is null) ---
    const char* label = nullptr;     // the name of its ui/strings.hpp StringId
    const char* panel_id = nullptr;  // the ImGui id, kept across languages
    float speed = 0.0f;              // real: the drag's speed per pixel
    float low = 0.0f, high = 0.0f;   // the drag's or slider's range
    // Typed values (Ctrl+click) leave the range: a real is raised to floor,
    // a count clamped to [low, max].
    float floor = 0.0f;
};

// The parameters of `kind`, in the order they are written and shown.
std::span<const ShapeParam> shape_params(ShapeKind kind);

}  // namespace lightlab
