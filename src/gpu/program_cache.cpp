// The renderer's compiled programs.
#include "gpu/program_cache.hpp"

#include <algorithm>

namespace lightlab {

ProgramUniforms ProgramUniforms::of(GLuint program) {
    auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    ProgramUniforms u;
    u.MVP = at("MVP");
    u.world = at("world");
    u.worldIT = at("worldIT");
    u.eye_world = at("eye_world");
    u.light_ends = at("light_ends");
    u.ambient_light = at("ambient_light");
    u.terms = at("terms");
    u.specular_model = at("specular_model");
    u.pitfall_specular_without_gate = at("pitfall_specular_without_gate");
    u.pitfall_normal_with_world = at("pitfall_normal_with_world");
    u.pitfall_normal_w1 = at("pitfall_normal_w1");
    u.pitfall_no_renormalize = at("pitfall_no_renormalize");
    u.material_ambient = at("material_ambient");
    u.material_diffuse = at("material_diffuse");
    u.material_specular = at("material_specular");
    u.material_shininess = at("material_shininess");
    u.material_emission = at("material_emission");
    u.material_unlit = at("material_unlit");
    u.material_opacity = at("material_opacity");
    u.has_normal_map = at("has_normal_map");
    u.srgb_output = at("srgb_output");
    u.debug_view = at("debug_view");
    u.shadow_type = at("shadow_type");
    u.shadow_matrix = at("shadow_matrix");
    u.shadow_texel = at("shadow_texel");
    u.cluster_viewport_origin = at("cluster_viewport_origin");
    u.cluster_tile_size = at("cluster_tile_size");
    u.cluster_view_z = at("cluster_view_z");
    u.cluster_depth = at("cluster_depth");
    return u;
}

ProgramCache::ProgramCache(std::string shader_dir, bool build_now) : dir_(std::move(shader_dir)) {
    if (build_now) generics_ = build_all();
}

std::unique_ptr<LightingProgram> ProgramCache::build(int pass, const std::string& defines) const {
    auto lp = std::make_unique<LightingProgram>();
    ShaderProgram& p = lp->program;
    p = ShaderProgram(dir_, pass_sources(pass), shader_constant_defines() + defines);
    p.bind_uniform_block("Lights", kLightsBinding);
    p.use();
    p.set("texImage", int(kUnitTexture));
    p.set("light_data", int(kUnitLights));
    p.set("cluster_lists", int(kUnitClusterLists));
    p.set("cluster_lights", int(kUnitClusterLights));
    p.set("shadow_map", int(kUnitShadowMap));
    p.set("diffuse_map", int(kUnitDiffuseMap));
    p.set("specular_map", int(kUnitSpecularMap));
    p.set("emission_map", int(kUnitEmissionMap));
    p.set("normal_map", int(kUnitNormalMap));
    lp->u = ProgramUniforms::of(p.id());
    return lp;
}

void ProgramCache::build_shadow(Generics& g) const {
    g.shadow = std::make_unique<ShaderProgram>(dir_, shadow_sources());
    g.shadow_light_MVP = glGetUniformLocation(g.shadow->id(), "light_MVP");
}

ProgramCache::Generics ProgramCache::build_all() const {
    Generics g;
    for (int pass = 0; pass < kPassCount; ++pass) g.pass[std::size_t(pass)] = build(pass, "");
    build_shadow(g);
    return g;
}

LightingProgram& ProgramCache::generic(int pass) {
    std::unique_ptr<LightingProgram>& slot = generics_.pass[std::size_t(pass)];
    if (!slot) slot = build(pass, "");
    return *slot;
}

ShaderProgram& ProgramCache::shadow() {
    if (!generics_.shadow) build_shadow(generics_);
    return *generics_.shadow;
}

LightingProgram* ProgramCache::variant(std::uint64_t key) {
    auto it = variants_.find(key);
    if (it != variants_.end()) return it->second.get();
    std::unique_ptr<LightingProgram> v;
    try {
        v = build(key_pass(key), program_defines(key));
    } catch (const ShaderError&) {
        v.reset();  // the generic program still draws it
    }
    return variants_.emplace(key, std::move(v)).first->second.get();
}

bool ProgramCache::reload(std::string* error) {
    try {
        generics_ = build_all();
        variants_.clear();  // recompiled from the new files on first use
        return true;
    } catch (const ShaderError& e) {
        if (error) *error = e.what();
        return false;
    }
}

std::size_t ProgramCache::generics_built() const {
    return std::size_t(std::count_if(generics_.pass.begin(), generics_.pass.end(),
                                     [](const auto& g) { return g != nullptr; })) +
           (generics_.shadow ? 1 : 0);
}

std::vector<std::string> ProgramCache::files() const {
    // From the sources, not the built programs: some may not be built, and a
    // file that cannot be read now is still one to watch.
    std::vector<std::string> all;
    std::vector<ShaderSource> sources = shadow_sources();
    for (int pass = 0; pass < kPassCount; ++pass)
        for (const ShaderSource& s : pass_sources(pass)) sources.push_back(s);
    for (const ShaderSource& s : sources) {
        std::vector<std::string> files;
        try {
            expand_includes(dir_, s.path, files);
        } catch (const ShaderError&) {
            files = {s.path};  // the include it names is missing: the file itself still counts
        }
        for (const std::string& f : files)
            if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
    }
    return all;
}

}  // namespace lightlab
