// The one name table of each enum the user can spell: the scene file's
// values (docs/scene-format.md), the command line's options (app/cli.cpp,
// app/bench_command.cpp, the window's --view) and the names tests and the
// UI print. The scene
// parser, its writer, the CLI and bench all read these tables; a new value
// is added here once.
// See also tests/cpu/test_enum_names.cpp.
#pragma once

#include "lighting/lighting.hpp"

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace lightlab {

enum class Gamma;
enum class ShapeKind;

// How the window's scene area is split (app/view_layout.hpp draws it).
enum class ViewLayout {
    Single,        // one view
    Grid,          // 3x3: rows flat/Gouraud/Phong, columns a/ad/ads (G)
    Row,           // 1x3: flat/Gouraud/Phong with the scene's terms
    PitfallSplit,  // the right picture beside the one with the pitfalls on
};

template <class E>
struct Named {
    std::string_view name;  // a literal: name.data() is NUL-terminated
    E value;
};

// One table per enum, in the order the values are listed to the user.
// Found by argument-dependent lookup, so a table beside its enum elsewhere
// would work with the functions below as well.
std::span<const Named<LightType>> name_table(LightType);
std::span<const Named<ShadingMode>> name_table(ShadingMode);
std::span<const Named<TermSet>> name_table(TermSet);
std::span<const Named<SpecularModel>> name_table(SpecularModel);
std::span<const Named<DebugView>> name_table(DebugView);
std::span<const Named<Gamma>> name_table(Gamma);
// The last entry, "mesh", is not a value of the scene file's "shape" key
// (a mesh is given by "mesh"): shape_key_names() leaves it out.
std::span<const Named<ShapeKind>> name_table(ShapeKind);
std::span<const Named<ShapeKind>> shape_key_names();
// "single", "grid", "row", "pitfall-split" (the window's --view option).
std::span<const Named<ViewLayout>> name_table(ViewLayout);

// The pitfalls by name, each a flag of Pitfalls: the CLI's --pitfall and
// the window take those the shaders have (`in_shaders`); the exercise
// checker (src/exercise/) all, the CPU reference having every one.
struct NamedPitfall {
    std::string_view name;
    bool Pitfalls::*flag;
    bool in_shaders;
};
std::span<const NamedPitfall> pitfall_names();

// An enum with a name table.
template <class E>
concept Named_enum = std::is_enum_v<E> && requires { name_table(E{}); };

template <Named_enum E>
const char* to_string(E value) {
    for (const Named<E>& n : name_table(E{}))
        if (n.value == value) return n.name.data();
    return "?";
}

template <class E>
std::optional<E> from_name(std::string_view name, std::span<const Named<E>> table = name_table(E{})) {
    for (const Named<E>& n : table)
        if (n.name == name) return n.value;
    return std::nullopt;
}

// For CLI11's IsMember and a lookup by the parsed text.
template <class E>
std::map<std::string, E> name_map() {
    std::map<std::string, E> m;
    for (const Named<E>& n : name_table(E{})) m.emplace(n.name, n.value);
    return m;
}

// The names in the table's order.
template <class E>
std::vector<std::string> names_in_order() {
    std::vector<std::string> v;
    for (const Named<E>& n : name_table(E{})) v.emplace_back(n.name);
    return v;
}

// "flat, gouraud or phong": the values as a help text lists them.
template <class E>
std::string spoken_list() {
    std::string s;
    auto table = name_table(E{});
    for (std::size_t i = 0; i < table.size(); ++i)
        s += (i == 0 ? "" : i + 1 == table.size() ? " or " : ", ") + std::string(table[i].name);
    return s;
}

}  // namespace lightlab
