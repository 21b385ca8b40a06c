// pitfall_needs() and pitfall_demo() (app/pitfall_demos.hpp): each of the
// shaders' mistakes has its own sentence and demonstration; any other name
// is an error rather than some other mistake's.
#include "app/pitfall_demos.hpp"

#include "scene/enum_names.hpp"
#include "ui/strings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace lightlab;

TEST(PitfallDemos, EachShaderMistakeHasItsOwnSentenceAndScene) {
    std::set<std::string> sentences;
    for (const NamedPitfall& p : pitfall_names()) {
        if (!p.in_shaders) continue;
        SCOPED_TRACE(std::string(p.name));
        sentences.insert(pitfall_needs(p.name));
        const PitfallDemo demo = pitfall_demo(p.name);
        EXPECT_TRUE(demo.pitfalls.*p.flag) << "the demonstration switches its mistake on";
        EXPECT_TRUE(std::filesystem::exists(demo.scene_path)) << demo.scene_path;
    }
    EXPECT_EQ(sentences.size(), 4u);
    EXPECT_STREQ(pitfall_needs("specular_without_gate"), tr(StringId::PitfallNeedsSpecularGate));
    const PitfallDemo gate = pitfall_demo("specular_without_gate");
    EXPECT_TRUE(gate.pitfalls.specular_without_gate);
    EXPECT_FALSE(gate.pitfalls.normal_with_world || gate.pitfalls.no_renormalize || gate.pitfalls.normal_w1);
}

TEST(PitfallDemos, AnUnknownNameIsAnErrorNotTheSpecularGate) {
    for (const char* name : {"", "specular", "reflect_sign", "normal_with_world "}) {
        SCOPED_TRACE(name);
        EXPECT_THROW(pitfall_needs(name), UnknownPitfall);
        EXPECT_THROW(pitfall_demo(name), UnknownPitfall);
    }
    try {
        pitfall_demo("reflect_sign");
        FAIL() << "no exception";
    } catch (const UnknownPitfall& e) {
        EXPECT_STREQ(e.what(), "no demonstration for pitfall 'reflect_sign'");
    }
}
