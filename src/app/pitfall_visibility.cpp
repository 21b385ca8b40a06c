// Does the scene show a classic mistake (see pitfall_visibility.hpp).
#include "app/pitfall_visibility.hpp"

#include "app/render_job.hpp"
#include "scene/image_compare.hpp"

namespace lightlab {

std::vector<PitfallShown> measure_pitfalls(Renderer& renderer, const Scene& scene, const ViewSettings& base,
                                           int width, int height) {
    std::vector<PitfallShown> out;
    ViewSettings correct = base;
    correct.pitfalls = {};
    Image right;  // drawn once, when a mistake is on
    for (const NamedPitfall& p : pitfall_names()) {
        if (!p.in_shaders || !(base.pitfalls.*p.flag)) continue;
        if (right.empty()) right = render_view(renderer, scene, correct, width, height, 0);
        ViewSettings wrong = correct;
        wrong.pitfalls.*p.flag = true;
        const Image mistaken = render_view(renderer, scene, wrong, width, height, 0);
        const ImageDifference d = compare_images(right, mistaken);
        PitfallShown shown{p.name};
        shown.mean = d.mean;  // over all pixels: no mask
        shown.max = d.max;
        shown.pixels_over = d.over(kVisibleLevels);
        shown.visible = shown.pixels_over >= int(kVisibleFraction * double(d.compared));
        out.push_back(shown);
    }
    return out;
}

}  // namespace lightlab
