// The scene renderer's programs, compiled from the files and kept: the
// generic program of each pass (every switch a uniform) and of the shadow
// map, and the specialised variants by key (gpu/program_variants.hpp),
// compiled on first use. Every lighting program gets the constants shared
// with C++ (shader_constant_defines()) and its samplers bound to the
// texture units below.
#pragma once

#include "gpu/program_variants.hpp"
#include "gpu/shader_program.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace lightlab {

// Texture units: 0 the surface's texture, then the light data and the
// cluster lists (texture buffers), the shadow map and the lighting maps.
enum TextureUnit : GLint {
    kUnitTexture = 0,
    kUnitLights = 1,
    kUnitClusterLists = 2,
    kUnitClusterLights = 3,
    kUnitShadowMap = 4,
    kUnitDiffuseMap = 5,
    kUnitSpecularMap = 6,
    kUnitEmissionMap = 7,
    kUnitNormalMap = 8,
};
inline constexpr GLuint kLightsBinding = 0;  // the Lights uniform block

// Uniform locations resolved once per program, so a frame builds no
// string and looks nothing up (-1: not in this program; GL ignores it).
struct ProgramUniforms {
    GLint MVP, world, worldIT, eye_world;
    GLint light_ends, ambient_light, terms, specular_model;
    GLint pitfall_specular_without_gate, pitfall_normal_with_world, pitfall_normal_w1, pitfall_no_renormalize;
    GLint material_ambient, material_diffuse, material_specular, material_shininess;
    GLint material_emission, material_unlit, material_opacity, has_normal_map;
    GLint srgb_output, debug_view, shadow_type, shadow_matrix, shadow_texel;
    GLint cluster_viewport_origin, cluster_tile_size, cluster_view_z, cluster_depth;
    static ProgramUniforms of(GLuint program);
};

struct LightingProgram {
    ShaderProgram program;
    ProgramUniforms u{};
    std::uint64_t draw_uniforms_set = 0;  // the draw whose shared uniforms it has (Renderer's count)
};

class ProgramCache {
public:
    // `build_now`: the generic programs compiled at once (throws ShaderError
    // for a broken file); otherwise each when first asked for.
    ProgramCache(std::string shader_dir, bool build_now);

    // The pass's generic program, built on first use; throws ShaderError.
    LightingProgram& generic(int pass);
    // The specialised program of `key`, compiled on first use; null if it
    // failed (a shader file broken since the last good build: the generic
    // program draws instead).
    LightingProgram* variant(std::uint64_t key);
    // The shadow map's depth program and its one uniform; throws ShaderError.
    ShaderProgram& shadow();
    GLint shadow_light_MVP() const { return generics_.shadow_light_MVP; }

    // Recompile the generic programs from disk and forget the variants. On
    // error keep the last good programs and return false with the mapped
    // log in `error`.
    bool reload(std::string* error);

    std::size_t variants_compiled() const { return variants_.size(); }  // failed ones included
    std::size_t generics_built() const;                                 // the shadow program's included
    // The files the programs are built from, includes too (for watching them).
    std::vector<std::string> files() const;
    const std::string& dir() const { return dir_; }

private:
    struct Generics {
        std::array<std::unique_ptr<LightingProgram>, kPassCount> pass;  // null until built
        std::unique_ptr<ShaderProgram> shadow;
        GLint shadow_light_MVP = -1;
    };
    Generics build_all() const;
    std::unique_ptr<LightingProgram> build(int pass, const std::string& defines) const;
    void build_shadow(Generics& g) const;

    std::string dir_;
    Generics generics_;
    std::unordered_map<std::uint64_t, std::unique_ptr<LightingProgram>> variants_;  // null: failed
};

}  // namespace lightlab
