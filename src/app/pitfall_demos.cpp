// The mistakes' sentences and demonstration scenes (see pitfall_demos.hpp).
#include "app/pitfall_demos.hpp"

#include "app/data_dir.hpp"
#include "ui/strings.hpp"

namespace lightlab {

namespace {

[[noreturn]] void unknown(std::string_view name) {
    throw UnknownPitfall("no demonstration for pitfall '" + std::string(name) + "'");
}

}  // namespace

const char* pitfall_needs(std::string_view name) {
    if (name == "normal_with_world") return tr(StringId::PitfallNeedsNormalWithWorld);
    if (name == "normal_w1") return tr(StringId::PitfallNeedsNormalW1);
    if (name == "no_renormalize") return tr(StringId::PitfallNeedsNoRenormalize);
    if (name == "specular_without_gate") return tr(StringId::PitfallNeedsSpecularGate);
    unknown(name);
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
    } else if (name == "specular_without_gate") {
        demo.scene_path = dir + "specular-without-gate.json";
        demo.pitfalls.specular_without_gate = true;
    } else {
        unknown(name);
    }
    return demo;
}

}  // namespace lightlab
