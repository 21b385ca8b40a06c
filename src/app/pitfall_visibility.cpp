// Does the scene show a classic mistake (see pitfall_visibility.hpp).
#include "app/pitfall_visibility.hpp"

#include "app/data_dir.hpp"
#include "app/render_job.hpp"

#include <algorithm>
#include <cstdlib>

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
        PitfallShown shown{p.name};
        double sum = 0.0;
        const std::size_t pixels = std::size_t(width) * std::size_t(height);
        const std::size_t ch = std::size_t(right.channels);
        for (std::size_t i = 0; i < pixels; ++i) {
            int d = 0;
            for (std::size_t c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(right.pixels[i * ch + c]) - int(mistaken.pixels[i * ch + c])));
            sum += d;
            shown.max = std::max(shown.max, d);
            shown.pixels_over += d > kVisibleLevels;
        }
        shown.mean = sum / double(pixels);
        shown.visible = shown.pixels_over >= int(kVisibleFraction * double(pixels));
        out.push_back(shown);
    }
    return out;
}

const char* pitfall_needs(std::string_view name) {
    if (name == "normal_with_world") return tr(StringId::PitfallNeedsNormalWithWorld);
    if (name == "normal_w1") return tr(StringId::PitfallNeedsNormalW1);
    if (name == "no_renormalize") return tr(StringId::PitfallNeedsNoRenormalize);
    return tr(StringId::PitfallNeedsSpecularGate);
}

PitfallDemo pitfall_demo(std::string_view name) {
    PitfallDemo demo;
    const std::string dir = data_dir() + "/scenes/demos/";
    if (name == "normal_with_world" || name == "normal_w1") {
        demo.scene_path = dir + "normal-with-world.json";
        demo.pitfalls.normal_with_world = true;
        demo.pitfalls.normal_w1 = name == "normal_w1";  // w = 1 shows only beside world (pitfall_needs)
    } else if (name == "no_renormalize") {
        demo.scene_path = dir + "no-renormalize.json";
        demo.pitfalls.no_renormalize = true;
    } else {
        demo.scene_path = dir + "specular-without-gate.json";
        demo.pitfalls.specular_without_gate = true;
    }
    return demo;
}

}  // namespace lightlab
