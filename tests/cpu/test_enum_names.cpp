// The enums' name tables (scene/enum_names.hpp): every value has one name,
// names round-trip, and the scene file writes what it reads.
#include "scene/enum_names.hpp"
#include "scene/scene.hpp"
#include "scene/scene_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

using namespace lightlab;

namespace {

// Every value of E from 0 to `count - 1` is named once, and the name reads back.
template <class E>
void expect_complete(int count) {
    std::set<std::string> names;
    ASSERT_EQ(name_table(E{}).size(), std::size_t(count));
    for (int i = 0; i < count; ++i) {
        const E value = static_cast<E>(i);
        const std::string name = to_string(value);
        EXPECT_NE(name, "?") << i;
        EXPECT_TRUE(names.insert(name).second) << "twice: " << name;
        EXPECT_EQ(from_name<E>(name), value) << name;
    }
    EXPECT_EQ(from_name<E>("no such name"), std::nullopt);
}

TEST(EnumNames, EveryValueHasOneName) {
    expect_complete<LightType>(3);
    expect_complete<ShadingMode>(3);
    expect_complete<TermSet>(3);
    expect_complete<SpecularModel>(3);
    expect_complete<DebugView>(4);
    expect_complete<Gamma>(2);
    expect_complete<ShapeKind>(6);
    expect_complete<ViewLayout>(4);
}

TEST(EnumNames, SpelledAsTheSceneFileSpellsThem) {
    EXPECT_STREQ(to_string(ShadingMode::Gouraud), "gouraud");
    EXPECT_STREQ(to_string(TermSet::ADS), "ads");
    EXPECT_STREQ(to_string(SpecularModel::BlinnNormalized), "blinn_normalized");
    EXPECT_STREQ(to_string(LightType::Directional), "directional");
    EXPECT_STREQ(to_string(DebugView::Normal), "normal");
    EXPECT_STREQ(to_string(Gamma::Srgb), "srgb");
    EXPECT_STREQ(to_string(ShapeKind::Teapot), "teapot");
    EXPECT_EQ(spoken_list<ShadingMode>(), "flat, gouraud or phong");
    EXPECT_EQ(spoken_list<Gamma>(), "linear or srgb");
    EXPECT_EQ(names_in_order<ViewLayout>(), (std::vector<std::string>{"single", "grid", "row", "pitfall-split"}));
}

// "mesh" is the table's last name but not a value of the "shape" key.
TEST(EnumNames, ShapeKeyNamesLeaveOutMesh) {
    auto keys = shape_key_names();
    ASSERT_EQ(keys.size(), 5u);
    for (const Named<ShapeKind>& n : keys) EXPECT_NE(n.value, ShapeKind::Mesh);
    EXPECT_EQ(from_name<ShapeKind>("mesh", keys), std::nullopt);
}

// Each flag once, and every flag of Pitfalls (all bools) has a name.
TEST(EnumNames, PitfallsNameEachFlagOnce) {
    std::vector<bool Pitfalls::*> flags;
    for (const NamedPitfall& p : pitfall_names()) {
        EXPECT_EQ(std::count(flags.begin(), flags.end(), p.flag), 0) << p.name;
        flags.push_back(p.flag);
    }
    EXPECT_EQ(flags.size() * sizeof(bool), sizeof(Pitfalls));
}

// The writer writes each value by its table name and the parser reads it back.
TEST(EnumNames, SceneFileRoundTripsEveryValue) {
    for (const auto& shading : name_table(ShadingMode{}))
        for (const auto& model : name_table(SpecularModel{})) {
            Scene s;
            s.shading = shading.value;
            s.specular_model = model.value;
            s.gamma = Gamma::Srgb;
            s.terms = TermSet::AD;
            Scene back = parse_scene(scene_to_json(s), "t.json", "").scene;
            EXPECT_EQ(back.shading, shading.value);
            EXPECT_EQ(back.specular_model, model.value);
            EXPECT_EQ(back.gamma, Gamma::Srgb);
            EXPECT_EQ(back.terms, TermSet::AD);
        }
}

}  // namespace
