// The UI string table: complete in both languages, the glossary's Hungarian
// terms, valid UTF-8 inside the font's glyph ranges.
#include "ui/strings.hpp"

#include "scene/shape_params.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

using namespace lightlab;

namespace {

// UTF-8 to code points; an empty result for malformed input.
std::vector<char32_t> decode_utf8(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        unsigned char c = s[i];
        int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
        if (extra < 0 || (extra > 0 && i + extra >= s.size())) return {};
        char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
        for (int k = 1; k <= extra; ++k) {
            unsigned char cc = s[i + k];
            if ((cc >> 6) != 2) return {};
            cp = (cp << 6) | (cc & 0x3F);
        }
        out.push_back(cp);
        i += extra + 1;
    }
    return out;
}

bool in_ranges(char32_t cp) {
    for (const std::uint16_t* r = ui_glyph_ranges(); r[0] != 0; r += 2)
        if (cp >= r[0] && cp <= r[1]) return true;
    return false;
}

}  // namespace

TEST(Strings, EveryIdHasTextInBothLanguages) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < kStringCount; ++i) {
        StringId id = StringId(i);
        SCOPED_TRACE(string_id_name(id));
        EXPECT_TRUE(names.insert(string_id_name(id)).second) << "duplicate id name";
        EXPECT_STRNE(tr(id, Language::English), "");
        EXPECT_STRNE(tr(id, Language::Hungarian), "");
    }
    EXPECT_GT(kStringCount, 150u) << "the table covers the whole UI";
}

TEST(Strings, ByName) {
    EXPECT_EQ(string_id_named("ShadingFlat"), StringId::ShadingFlat);
    EXPECT_EQ(string_id_named("NoSuchString"), std::nullopt);
    EXPECT_EQ(string_id_named(""), std::nullopt);
}

// The panel finds the shapes' labels by name (ui/scene_panel.cpp): each must be an id.
TEST(Strings, EveryShapeParameterLabelIsAnId) {
    for (ShapeKind kind : {ShapeKind::Plane, ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Cube,
                           ShapeKind::Teapot, ShapeKind::Mesh})
        for (const ShapeParam& param : shape_params(kind)) {
            SCOPED_TRACE(param.key);
            if (!param.label) continue;
            std::optional<StringId> id = string_id_named(param.label);
            ASSERT_TRUE(id.has_value()) << param.label;
            EXPECT_STREQ(string_id_name(*id), param.label);
        }
}

TEST(Strings, HungarianUsesTheCourseGlossary) {
    auto hu = [](StringId id) { return std::string(tr(id, Language::Hungarian)); };
    EXPECT_EQ(hu(StringId::PointLight), "Pont fényforrás");
    EXPECT_EQ(hu(StringId::DirectionalLight), "Irány fényforrás");
    EXPECT_EQ(hu(StringId::LightModel), "Fénymodell");
    EXPECT_EQ(hu(StringId::ShadingFlat), "Konstans (flat)");
    EXPECT_EQ(hu(StringId::ShadingGouraud), "Gouraud-árnyalás");
    EXPECT_EQ(hu(StringId::ShadingPhong), "Phong-árnyalás");
    EXPECT_EQ(hu(StringId::Shininess), "Fényesség (spekuláris hatvány)");
    EXPECT_EQ(hu(StringId::TermsADS), "Ambiens + diffúz + spekuláris");
    EXPECT_EQ(hu(StringId::FaceNormal), "Lapnormális");
    EXPECT_EQ(hu(StringId::Texture), "Textúra");
    EXPECT_EQ(hu(StringId::Material), "Anyag");
    EXPECT_EQ(hu(StringId::PanelMaterial), "Anyagjellemzők");
    EXPECT_EQ(hu(StringId::Camera), "Kamera");
    EXPECT_EQ(hu(StringId::View), "Nézet");
    EXPECT_EQ(hu(StringId::PanelComparison), "Összehasonlítás");
    EXPECT_EQ(hu(StringId::WorldMatrix), "Világ-mátrix");
    EXPECT_EQ(hu(StringId::InverseTranspose), "Inverz transzponált");
    EXPECT_EQ(hu(StringId::LightIntensity), "Fényintenzitás");
    EXPECT_NE(hu(StringId::SurfaceNormal).find("felületi normálvektor"), std::string::npos);
}

TEST(Strings, EveryTextIsUtf8InsideTheFontRanges) {
    bool saw_o_double_acute = false, saw_u_double_acute = false;
    for (std::size_t i = 0; i < kStringCount; ++i)
        for (Language l : {Language::English, Language::Hungarian}) {
            std::string text = tr(StringId(i), l);
            SCOPED_TRACE(std::string(string_id_name(StringId(i))) + ": " + text);
            std::vector<char32_t> cps = decode_utf8(text);
            ASSERT_FALSE(cps.empty()) << "not valid UTF-8";
            for (char32_t cp : cps) {
                EXPECT_TRUE(in_ranges(cp)) << "U+" << std::hex << unsigned(cp) << " outside the font's ranges";
                saw_o_double_acute |= cp == 0x0151;  // ő
                saw_u_double_acute |= cp == 0x0171;  // ű
            }
        }
    EXPECT_TRUE(saw_o_double_acute && saw_u_double_acute) << "the Hungarian texts use ő and ű";
}

// The printf conversions of a text ("%s", "%zu", "%.1f"), in order: the
// panel formats either language's text with the same arguments.
std::vector<std::string> conversions(const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') continue;
        const std::size_t end = text.find_first_of("sdzuf%", i + 1);
        if (end == std::string::npos) break;
        const std::size_t last = text[end] == 'z' ? end + 1 : end;  // %zu
        if (text[end] != '%') out.push_back(text.substr(i, last - i + 1));
        i = last;
    }
    return out;
}

TEST(Strings, BothLanguagesFormatTheSameArguments) {
    int formats = 0;
    for (std::size_t i = 0; i < kStringCount; ++i) {
        SCOPED_TRACE(string_id_name(StringId(i)));
        const std::vector<std::string> en = conversions(tr(StringId(i), Language::English));
        EXPECT_EQ(en, conversions(tr(StringId(i), Language::Hungarian)));
        formats += !en.empty();
    }
    EXPECT_GE(formats, 6);  // the panel's and the progress bar's
    EXPECT_EQ(conversions(tr(StringId::RendererTriangles, Language::Hungarian)),
              (std::vector<std::string>{"%s", "%zu"}));
}

TEST(Strings, TrFollowsTheCurrentLanguage) {
    Language before = current_language();
    set_language(Language::Hungarian);
    EXPECT_STREQ(tr(StringId::PanelLights), "Fényforrások");
    EXPECT_STREQ(tr(ShadingMode::Gouraud), "Gouraud-árnyalás");
    EXPECT_STREQ(tr(LightType::Directional), "Irány fényforrás");
    EXPECT_STREQ(tr(DebugView::Di), "di, a diffúz tényező");
    EXPECT_STREQ(language_name(Language::Hungarian), "Magyar");
    set_language(Language::English);
    EXPECT_STREQ(tr(StringId::PanelLights), "Lights");
    EXPECT_STREQ(tr(TermSet::AD), "Ambient + diffuse");
    EXPECT_STREQ(tr(ShapeKind::Teapot), "Teapot");
    set_language(before);
}
