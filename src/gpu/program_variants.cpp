// Program keys, their #define text, and the constants shared with GLSL.
#include "gpu/program_variants.hpp"

#include "gpu/gl_features.hpp"
#include "gpu/texture_buffer.hpp"

#include "lighting/light_culling.hpp"

namespace lightlab {

namespace {

// A specialised program's switches (shaders/switches.glsl), packed in bits.
enum KeyBit : int {
    kKeyPass = 0,           // 2 bits, Pass
    kKeyTerms = 2,          // 2 bits, TermSet
    kKeyModel = 4,          // 2 bits, SpecularModel
    kKeyDebug = 6,          // 2 bits, DebugView
    kKeySrgb = 8,
    kKeyPitfallGate = 9,
    kKeyPitfallWorld = 10,
    kKeyPitfallW1 = 11,
    kKeyPitfallRenormalize = 12,
    kKeyShadow = 13,        // 2 bits, the shadow light's LightType + 1; 0 none
    kKeyUniformBlock = 15,  // lights in the uniform block, else the texture buffer
    kKeyTexture = 16,
    kKeyDiffuseMap = 17,
    kKeySpecularMap = 18,
    kKeyEmissionMap = 19,
    kKeyNormalMap = 20,
    kKeyUnlit = 21,
    kKeyFixedKinds = 22,    // which kinds of light are present fixed: the next three bits
    kKeyPoints = 23,
    kKeySpots = 24,
    kKeyDirectionals = 25,
    kKeyFixedEnds = 26,     // light_ends fixed too: the next four 4-bit fields
    kKeyEnds = 27,
    kKeyRanges = 43,        // with the kinds: whether a light has a finite range (else range_window() is 1)
};
static_assert(kMaxFixedLights < 16, "light_ends are 4-bit fields of the key");

std::uint32_t key_field(std::uint64_t key, KeyBit bit, int width = 1) {
    return std::uint32_t((key >> bit) & ((std::uint64_t(1) << width) - 1u));
}

std::uint64_t bit(bool on, KeyBit at) { return std::uint64_t(on) << at; }

void define(std::string& d, const char* name, int value) {
    d += "#define ";
    d += name;
    d += ' ';
    d += std::to_string(value);
    d += '\n';
}

void define_bool(std::string& d, const char* name, std::uint32_t value) {  // GLSL has no int -> bool conversion
    d += "#define ";
    d += name;
    d += value ? " true\n" : " false\n";
}

}  // namespace

const std::string& shader_constant_defines() {
    static const std::string rows = [] {
        std::string s;
        define(s, "MAX_LIGHTS", kMaxLights);
        define(s, "MAX_UNIFORM_LIGHTS", kMaxUniformLights);
        define(s, "LIGHT_TEXELS", kLightTexels);
        define(s, "BUFFER_ROW", TextureBuffer::kRow);
        define(s, "BUFFER_ROW_SHIFT", TextureBuffer::kRowShift);
        define(s, "CLUSTER_TILES_X", LightClusters::kTilesX);
        define(s, "CLUSTER_TILES_Y", LightClusters::kTilesY);
        define(s, "CLUSTER_SLICES", LightClusters::kSlices);
        define(s, "LIGHT_POINT", int(LightType::Point));
        define(s, "LIGHT_DIRECTIONAL", int(LightType::Directional));
        define(s, "LIGHT_SPOT", int(LightType::Spot));
        define(s, "TERMS_A", int(TermSet::A));
        define(s, "TERMS_AD", int(TermSet::AD));
        define(s, "TERMS_ADS", int(TermSet::ADS));
        define(s, "SPECULAR_PHONG", int(SpecularModel::Phong));
        define(s, "SPECULAR_BLINN", int(SpecularModel::Blinn));
        define(s, "SPECULAR_BLINN_NORMALIZED", int(SpecularModel::BlinnNormalized));
        define(s, "DEBUG_SHADED", int(DebugView::Shaded));
        define(s, "DEBUG_DI", int(DebugView::Di));
        define(s, "DEBUG_SI", int(DebugView::Si));
        define(s, "DEBUG_NORMAL", int(DebugView::Normal));
        return s;
    }();
    // The lists' route is the context's (gpu/texture_buffer.hpp).
    static const std::string buffers = rows + "#define TEXTURE_BUFFERS\n";
    return gl_has_texture_buffers() ? buffers : rows;
}

std::vector<ShaderSource> pass_sources(int pass) {
    switch (pass) {
        case kFlat:
            // Without geometry shaders (WebGL2) each corner lights its
            // triangle from all three corners (gpu/gl_features.hpp).
            if (!gl_has_geometry_shaders()) return {{GL_VERTEX_SHADER, "flat_corners.vert"}, {GL_FRAGMENT_SHADER, "flat.frag"}};
            return {{GL_VERTEX_SHADER, "flat.vert"}, {kGeometryShaderStage, "flat.geom"}, {GL_FRAGMENT_SHADER, "flat.frag"}};
        case kGouraud: return {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "gouraud.frag"}};
        case kPhong: return {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}};
        default: return {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong_clustered.frag"}};
    }
}

const std::vector<ShaderSource>& shadow_sources() {
    static const std::vector<ShaderSource> s{{GL_VERTEX_SHADER, "shadow_depth.vert"},
                                             {GL_FRAGMENT_SHADER, "shadow_depth.frag"}};
    return s;
}

std::uint64_t view_key(int pass, const ViewSettings& view, int shadow_type, bool uniform_block) {
    return std::uint64_t(pass) << kKeyPass | std::uint64_t(view.terms) << kKeyTerms |
           std::uint64_t(view.specular_model) << kKeyModel | std::uint64_t(view.debug_view) << kKeyDebug |
           bit(view.gamma == Gamma::Srgb, kKeySrgb) | bit(view.pitfalls.specular_without_gate, kKeyPitfallGate) |
           bit(view.pitfalls.normal_with_world, kKeyPitfallWorld) | bit(view.pitfalls.normal_w1, kKeyPitfallW1) |
           bit(view.pitfalls.no_renormalize, kKeyPitfallRenormalize) |
           std::uint64_t(shadow_type + 1) << kKeyShadow | bit(uniform_block, kKeyUniformBlock);
}

std::uint64_t part_key(const PartSwitches& p) {
    return bit(p.texture, kKeyTexture) | bit(p.diffuse_map, kKeyDiffuseMap) | bit(p.specular_map, kKeySpecularMap) |
           bit(p.emission_map, kKeyEmissionMap) | bit(p.normal_map, kKeyNormalMap) | bit(p.unlit, kKeyUnlit);
}

std::uint64_t layout_key(const LightLayout& l) {
    const auto& e = l.ends;
    std::uint64_t key = bit(true, kKeyFixedKinds) | bit(e[1] > e[0], kKeyPoints) | bit(e[2] > e[1], kKeySpots) |
                        bit(e[3] > e[2], kKeyDirectionals) | bit(l.ranged, kKeyRanges);
    if (l.count <= kMaxFixedLights) {
        key |= bit(true, kKeyFixedEnds);
        for (int k = 0; k < 4; ++k) key |= std::uint64_t(e[std::size_t(k)]) << (kKeyEnds + 4 * k);
    }
    return key;
}

bool key_fixes_ends(std::uint64_t key) { return key_field(key, kKeyFixedEnds) != 0; }
int key_pass(std::uint64_t key) { return int(key_field(key, kKeyPass, 2)); }

std::string program_defines(std::uint64_t key) {
    std::string d = "#define FIXED_SWITCHES\n";
    define(d, "FIXED_TERMS", int(key_field(key, kKeyTerms, 2)));
    define(d, "FIXED_SPECULAR_MODEL", int(key_field(key, kKeyModel, 2)));
    define(d, "FIXED_DEBUG_VIEW", int(key_field(key, kKeyDebug, 2)));
    define_bool(d, "FIXED_SRGB_OUTPUT", key_field(key, kKeySrgb));
    define(d, "FIXED_SHADOW_TYPE", int(key_field(key, kKeyShadow, 2)) - 1);
    define_bool(d, "FIXED_PITFALL_GATE", key_field(key, kKeyPitfallGate));
    define_bool(d, "FIXED_PITFALL_WORLD", key_field(key, kKeyPitfallWorld));
    define_bool(d, "FIXED_PITFALL_W1", key_field(key, kKeyPitfallW1));
    define_bool(d, "FIXED_PITFALL_RENORMALIZE", key_field(key, kKeyPitfallRenormalize));
    define_bool(d, "FIXED_UNLIT", key_field(key, kKeyUnlit));
    define_bool(d, "FIXED_HAS_TEXTURE", key_field(key, kKeyTexture));
    define_bool(d, "FIXED_HAS_DIFFUSE_MAP", key_field(key, kKeyDiffuseMap));
    define_bool(d, "FIXED_HAS_SPECULAR_MAP", key_field(key, kKeySpecularMap));
    define_bool(d, "FIXED_HAS_EMISSION_MAP", key_field(key, kKeyEmissionMap));
    define_bool(d, "FIXED_HAS_NORMAL_MAP", key_field(key, kKeyNormalMap));
    if (key_field(key, kKeyUniformBlock)) d += "#define LIGHTS_IN_UNIFORM_BLOCK\n";
    if (key_field(key, kKeyFixedKinds)) {
        d += "#define FIXED_LIGHT_KINDS\n";
        define_bool(d, "FIXED_HAS_POINT_LIGHTS", key_field(key, kKeyPoints));
        define_bool(d, "FIXED_HAS_SPOT_LIGHTS", key_field(key, kKeySpots));
        define_bool(d, "FIXED_HAS_DIRECTIONAL_LIGHTS", key_field(key, kKeyDirectionals));
        define_bool(d, "FIXED_HAS_LIGHT_RANGES", key_field(key, kKeyRanges));
    }
    if (key_field(key, kKeyFixedEnds)) {
        int ends[4];
        d += "#define FIXED_LIGHT_ENDS ";
        for (int k = 0; k < 4; ++k) {
            ends[k] = int(key_field(key, KeyBit(kKeyEnds + 4 * k), 4));
            d += std::to_string(ends[k]);
            d += k < 3 ? ", " : "\n";
        }
        // Each kind's slots written out, `F(1) F(2)`, for lighting.glsl to
        // unroll its loops with (SwiftShader runs a loop to constant ends as
        // a loop, its uniform block read at a variable index).
        const char* slots[3] = {"FIXED_POINT_SLOTS", "FIXED_SPOT_SLOTS", "FIXED_DIRECTIONAL_SLOTS"};
        for (int k = 0; k < 3; ++k) {
            d += "#define " + std::string(slots[k]) + "(F)";
            for (int i = ends[k]; i < ends[k + 1]; ++i) d += " F(" + std::to_string(i) + ")";
            d += "\n";
        }
    }
    return d;
}

}  // namespace lightlab
