// The enums' name tables (see enum_names.hpp).
#include "scene/enum_names.hpp"

#include "scene/scene.hpp"

namespace lightlab {

namespace {

constexpr Named<LightType> kLightTypes[] = {
    {"point", LightType::Point}, {"directional", LightType::Directional}, {"spot", LightType::Spot}};
constexpr Named<ShadingMode> kShadingModes[] = {
    {"flat", ShadingMode::Flat}, {"gouraud", ShadingMode::Gouraud}, {"phong", ShadingMode::Phong}};
constexpr Named<TermSet> kTermSets[] = {{"a", TermSet::A}, {"ad", TermSet::AD}, {"ads", TermSet::ADS}};
constexpr Named<SpecularModel> kSpecularModels[] = {{"phong", SpecularModel::Phong},
                                                    {"blinn", SpecularModel::Blinn},
                                                    {"blinn_normalized", SpecularModel::BlinnNormalized}};
constexpr Named<DebugView> kDebugViews[] = {
    {"shaded", DebugView::Shaded}, {"di", DebugView::Di}, {"si", DebugView::Si}, {"normal", DebugView::Normal}};
constexpr Named<Gamma> kGammas[] = {{"linear", Gamma::Linear}, {"srgb", Gamma::Srgb}};
constexpr Named<ShapeKind> kShapeKinds[] = {{"plane", ShapeKind::Plane},   {"sphere", ShapeKind::Sphere},
                                            {"torus", ShapeKind::Torus},   {"cube", ShapeKind::Cube},
                                            {"teapot", ShapeKind::Teapot}, {"mesh", ShapeKind::Mesh}};
static_assert(std::size(kShapeKinds) == 6 && kShapeKinds[5].value == ShapeKind::Mesh,
              "shape_key_names() leaves out the last entry");
constexpr Named<ViewLayout> kViewLayouts[] = {{"single", ViewLayout::Single},
                                              {"grid", ViewLayout::Grid},
                                              {"row", ViewLayout::Row},
                                              {"pitfall-split", ViewLayout::PitfallSplit}};
constexpr NamedPitfall kPitfalls[] = {{"normal_with_world", &Pitfalls::normal_with_world, true},
                                      {"normal_w1", &Pitfalls::normal_w1, true},
                                      {"no_renormalize", &Pitfalls::no_renormalize, true},
                                      {"specular_without_gate", &Pitfalls::specular_without_gate, true},
                                      {"reflect_sign", &Pitfalls::reflect_sign, false},
                                      {"to_light_reversed", &Pitfalls::to_light_reversed, false},
                                      {"eye_reversed", &Pitfalls::eye_reversed, false},
                                      {"diffuse_without_clamp", &Pitfalls::diffuse_without_clamp, false},
                                      {"no_texture", &Pitfalls::no_texture, false},
                                      {"texture_added", &Pitfalls::texture_added, false},
                                      {"position_w0", &Pitfalls::position_w0, false},
                                      {"normal_in_model_space", &Pitfalls::normal_in_model_space, false},
                                      {"light_w_ignored", &Pitfalls::light_w_ignored, false},
                                      {"light_always_directional", &Pitfalls::light_always_directional, false},
                                      {"specular_without_clamp", &Pitfalls::specular_without_clamp, false}};

}  // namespace

std::span<const Named<LightType>> name_table(LightType) { return kLightTypes; }
std::span<const Named<ShadingMode>> name_table(ShadingMode) { return kShadingModes; }
std::span<const Named<TermSet>> name_table(TermSet) { return kTermSets; }
std::span<const Named<SpecularModel>> name_table(SpecularModel) { return kSpecularModels; }
std::span<const Named<DebugView>> name_table(DebugView) { return kDebugViews; }
std::span<const Named<Gamma>> name_table(Gamma) { return kGammas; }
std::span<const Named<ShapeKind>> name_table(ShapeKind) { return kShapeKinds; }
std::span<const Named<ShapeKind>> shape_key_names() { return std::span(kShapeKinds).first(5); }
std::span<const Named<ViewLayout>> name_table(ViewLayout) { return kViewLayouts; }
std::span<const NamedPitfall> pitfall_names() { return kPitfalls; }

}  // namespace lightlab
