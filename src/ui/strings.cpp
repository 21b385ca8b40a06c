// The UI string table (see strings.hpp).
#include "ui/strings.hpp"

#include <array>

namespace lightlab {

namespace {

struct Entry {
    const char* name;
    const char* english;
    const char* hungarian;
};

constexpr std::array<Entry, kStringCount> kTable{{
#define LIGHTLAB_STRING_ENTRY(id, en, hu) {#id, en, hu},
    LIGHTLAB_STRINGS(LIGHTLAB_STRING_ENTRY)
#undef LIGHTLAB_STRING_ENTRY
}};

Language g_language = Language::English;  // the UI runs on one thread

}  // namespace

Language current_language() { return g_language; }
void set_language(Language language) { g_language = language; }

const char* language_name(Language language) { return language == Language::Hungarian ? "Magyar" : "English"; }

const char* tr(StringId id, Language language) {
    std::size_t i = std::size_t(id);
    if (i >= kStringCount) return "?";
    return language == Language::Hungarian ? kTable[i].hungarian : kTable[i].english;
}

const char* tr(StringId id) { return tr(id, g_language); }

const char* string_id_name(StringId id) {
    std::size_t i = std::size_t(id);
    return i < kStringCount ? kTable[i].name : "?";
}

std::optional<StringId> string_id_named(std::string_view name) {
    for (std::size_t i = 0; i < kStringCount; ++i)
        if (name == kTable[i].name) return StringId(i);
    return std::nullopt;
}

const std::uint16_t* ui_glyph_ranges() {
    static constexpr std::uint16_t kRanges[] = {0x0020, 0x00FF, 0x0100, 0x017F, 0x2010, 0x205E, 0};
    return kRanges;
}

const char* tr(ShadingMode mode) {
    switch (mode) {
        case ShadingMode::Flat: return tr(StringId::ShadingFlat);
        case ShadingMode::Gouraud: return tr(StringId::ShadingGouraud);
        case ShadingMode::Phong: return tr(StringId::ShadingPhong);
    }
    return "?";
}

const char* tr(TermSet terms) {
    switch (terms) {
        case TermSet::A: return tr(StringId::TermsA);
        case TermSet::AD: return tr(StringId::TermsAD);
        case TermSet::ADS: return tr(StringId::TermsADS);
    }
    return "?";
}

const char* tr(SpecularModel model) {
    switch (model) {
        case SpecularModel::Phong: return tr(StringId::SpecularPhong);
        case SpecularModel::Blinn: return tr(StringId::SpecularBlinn);
        case SpecularModel::BlinnNormalized: return tr(StringId::SpecularBlinnNormalized);
    }
    return "?";
}

const char* tr(LightType type) {
    switch (type) {
        case LightType::Point: return tr(StringId::PointLight);
        case LightType::Directional: return tr(StringId::DirectionalLight);
        case LightType::Spot: return tr(StringId::SpotLight);
    }
    return "?";
}

const char* tr(ShapeKind shape) {
    switch (shape) {
        case ShapeKind::Plane: return tr(StringId::ShapePlane);
        case ShapeKind::Sphere: return tr(StringId::ShapeSphere);
        case ShapeKind::Torus: return tr(StringId::ShapeTorus);
        case ShapeKind::Cube: return tr(StringId::ShapeCube);
        case ShapeKind::Teapot: return tr(StringId::ShapeTeapot);
        case ShapeKind::Mesh: return tr(StringId::ShapeMesh);
    }
    return "?";
}

const char* tr(DebugView view) {
    switch (view) {
        case DebugView::Shaded: return tr(StringId::FalseShaded);
        case DebugView::Di: return tr(StringId::FalseDi);
        case DebugView::Si: return tr(StringId::FalseSi);
        case DebugView::Normal: return tr(StringId::FalseNormal);
    }
    return "?";
}

}  // namespace lightlab
