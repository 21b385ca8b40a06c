// Does the scene show a classic mistake? The pitfall split view puts the
// correct picture beside the one with the mistakes, and on a scene where a
// mistake changes nothing (normals by world without a non-uniform scale,
// the missing re-normalize on a fine mesh, the specular gate with no light
// grazing a surface) the two halves are the same and a student concludes
// the mistake does not matter. So each mistake switched on is measured:
// the scene as it is drawn, small, with that mistake alone against without
// it. Where it does not show, the window says why in one line and offers a
// demonstration scene where it does (scenes/demos/).
// The sentences and demonstration scenes are in app/pitfall_demos.hpp.
// See also tests/gl/test_gl_pitfall_demos.cpp, docs/lab-maths.md.
#pragma once

#include "app/pitfall_demos.hpp"  // shown beside a measurement: what a mistake needs, its demonstration
#include "gpu/renderer.hpp"
#include "scene/enum_names.hpp"
#include "scene/scene.hpp"
#include "ui/strings.hpp"

#include <string>
#include <vector>

namespace lightlab {

struct PitfallShown {
    std::string_view name;   // "normal_with_world" (scene/enum_names.hpp)
    bool visible = false;    // enough pixels differ by more than kVisibleLevels
    double mean = 0.0;       // mean difference over all pixels, levels
    int max = 0;             // the largest
    int pixels_over = 0;     // pixels differing by more than kVisibleLevels
};

constexpr int kVisibleLevels = 8;         // 8-bit levels of the largest channel
constexpr double kVisibleFraction = 0.002;  // of the image's pixels (40 at 160x120)
constexpr int kMeasureWidth = 160, kMeasureHeight = 120;

// Every pitfall of `base.pitfalls` that the shaders have, measured alone on
// `scene` (drawn with `renderer`, which must hold its geometry) from the
// scene's camera. Needs a current GL context; binds the default framebuffer after.
std::vector<PitfallShown> measure_pitfalls(Renderer& renderer, const Scene& scene, const ViewSettings& base,
                                           int width = kMeasureWidth, int height = kMeasureHeight);

}  // namespace lightlab
