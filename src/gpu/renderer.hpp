// Draws a Scene with OpenGL: the only place that knows how scene structs
// become GL state. GPU copies of the meshes and images of an AssetCache
// (scene/asset_cache.hpp, where the files are read) are kept and uploaded
// again only when an object's geometry changes (scene/geometry.hpp's key).
// Its parts, one job each: the programs (gpu/program_cache.hpp, their
// variants gpu/program_variants.hpp), the lights (gpu/light_buffer.hpp),
// the shadow map (gpu/shadow_pass.hpp) and the cluster lists
// (gpu/cluster_upload.hpp).
#pragma once

#include "gpu/cluster_upload.hpp"
#include "gpu/gpu_objects.hpp"
#include "gpu/light_buffer.hpp"
#include "gpu/program_cache.hpp"
#include "gpu/shadow_pass.hpp"
#include "scene/asset_cache.hpp"
#include "scene/draw_order.hpp"
#include "scene/scene.hpp"

#include <array>
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace lightlab {

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;  // GL convention: y from the bottom
};

// When the Phong pass culls lights by cluster (lighting/light_culling.hpp).
// Auto: from kCullingMinLights lights on; with fewer the plain loop is cheaper.
enum class LightCulling { Auto, Off, On };

class Renderer {
public:
    static constexpr int kMaxLights = lightlab::kMaxLights;                // MAX_LIGHTS in the shaders
    static constexpr int kMaxUniformLights = lightlab::kMaxUniformLights;  // MAX_UNIFORM_LIGHTS
    static constexpr int kCullingMinLights = 8;

    // When the generic programs (every switch a uniform) are compiled. The
    // window wants them all at start: a light change draws at once with
    // one, and a failed shader reload keeps them as the last good build.
    // render, grid and bench rarely need one (the specialised programs
    // draw), and llvmpipe holds about 3 MiB for each: built when first
    // needed there, from the files as they are then.
    enum class GenericPrograms { AtStart, OnDemand };

    // Reads the programs from `shader_dir`; AtStart compiles them now and
    // throws ShaderError for a broken file (OnDemand: the first draw that
    // needs a broken one throws it).
    explicit Renderer(std::string shader_dir, GenericPrograms generics = GenericPrograms::AtStart);

    // Bring the GPU copies up to date with `assets`, which update(scene)
    // has just brought up to date with `scene` (scene/asset_cache.hpp: the
    // files are read and decoded there; this only uploads). Meshes are
    // uploaded where an object's geometry key changed, materials and
    // textures taken every time; the shadow map is redrawn only where the
    // geometry or which parts are opaque changed. Returns warnings, one
    // line each (a texture larger than the GPU allows is scaled down).
    // Textures no object uses any more are freed.
    std::vector<std::string> sync(const Scene& scene, const AssetCache& assets);

    // Clear the viewport to the background and draw the scene into the
    // bound framebuffer. sync() must have seen this scene's objects.
    void draw(const Scene& scene, const ViewSettings& view, const Viewport& viewport);

    // Recompile from disk. On error keep the last good programs and return
    // false with the mapped log in `error`. The shadow map is redrawn (its
    // depth pass may have changed).
    bool reload_shaders(std::string* error) {
        shadow_.invalidate();
        return programs_.reload(error);
    }

    // The files the programs are built from (for watching them).
    std::vector<std::string> shader_files() const { return programs_.files(); }
    const std::string& shader_dir() const { return programs_.dir(); }

    std::size_t triangle_count() const;

    void set_light_culling(LightCulling mode) { culling_ = mode; }

    // Programs are specialised (shaders/switches.glsl), and for up to
    // kMaxFixedLights lights also to how many of each kind there are: a
    // compile on first use. With a delay, a change in the lights never waits
    // for one: the draw uses the program that reads the counts from a
    // uniform (always compiled beside the other), and the fixed-count one is
    // compiled only once the lights have stayed as they are for `delay`.
    // 0 (the default, for headless renders): compile at once.
    void set_specialisation_delay(std::chrono::milliseconds delay) { specialisation_delay_ = delay; }
    // Whether the last draw() used a program with the light counts fixed.
    bool last_draw_fixed_light_counts() const { return last_draw_fixed_ends_; }
    static constexpr int kMaxFixedLights = lightlab::kMaxFixedLights;
    // Off: every draw uses the generic programs (all switches uniforms), for
    // comparing them with the specialised ones (tests).
    void set_specialised_programs(bool on) { specialised_ = on; }
    // Specialised programs compiled so far (failed ones included).
    std::size_t compiled_programs() const { return programs_.variants_compiled(); }
    // Generic programs built so far, the shadow pass's included (tests).
    std::size_t generic_programs_built() const { return programs_.generics_built(); }
    // Whether the last draw() looped over cluster lists (false: over all lights).
    bool last_draw_culled() const { return last_draw_culled_; }

    // The last shadow map drawn, as a grey image (near white, far black):
    // the lab's view of what the light sees. Empty if none was drawn.
    // Throws ShaderError when shadow_map_view.frag does not build.
    Image shadow_map_image() { return shadow_.image(programs_.dir()); }
    // How many times the shadow map has been drawn (tests).
    int shadow_map_draws() const { return shadow_.draws(); }
    static constexpr int kShadowMapSize = ShadowPass::kMapSize;
    static constexpr GLenum kShadowDepthFormat = ShadowPass::kDepthFormat;

private:
    // What one draw() shares between its parts.
    struct Frame {
        const Scene& scene;
        const ViewSettings& view;
        Viewport viewport;
        LightLayout lights;
        int pass = kPhong;
        std::uint64_t view_key = 0, layout_key = 0;  // gpu/program_variants.hpp
        glm::mat4 view_proj{1.0f}, shadow_matrix{1.0f};
    };
    void clear_viewport(const Scene& scene, const ViewSettings& view, const Viewport& vp) const;
    // The pass for this view and these lights; builds and uploads the
    // clusters when it culls (last_draw_culled_).
    int choose_pass(const Frame& f, const glm::mat4& projection);
    // The lights' layout in the key, unless it changed a moment ago and
    // specialisation is deferred (set_specialisation_delay()); 0 then.
    std::uint64_t settled_layout_key(const LightLayout& lights);
    void draw_parts(const Frame& f);
    // The program that draws `part`: its variant, else the pass's generic program.
    LightingProgram& program_for(const Frame& f, const GpuPart& part, bool normal_mapped);
    void set_draw_uniforms(const Frame& f, const ProgramUniforms& u) const;
    void set_part_uniforms(const ProgramUniforms& u, const GpuPart& part, bool srgb, bool normal_mapped) const;

    void upload_part_textures(GpuPart& gp, const Part& part, const AssetCache& assets,
                              std::vector<std::string>& warnings);
    // A texture in both decodings (linear, sRGB-decoded), uploaded once from `assets`.
    const TexturePair* textures_for(const std::string& path, const AssetCache& assets,
                                    std::vector<std::string>& warnings);
    void free_unused_textures();

    ProgramCache programs_;
    LightBuffer lights_;
    ShadowPass shadow_;
    ClusterUpload clusters_;
    std::array<int, 4> last_ends_{-1, -1, -1, -1};  // light_ends of the last draw
    bool last_ranged_ = false;                       // and whether a light had a finite range
    std::chrono::steady_clock::time_point ends_changed_at_{};
    std::chrono::milliseconds specialisation_delay_{0};
    bool last_draw_fixed_ends_ = false;
    bool specialised_ = true;
    std::uint64_t draw_count_ = 0;
    LightCulling culling_ = LightCulling::Auto;
    bool last_draw_culled_ = false;

    std::vector<GpuObject> objects_;
    std::map<std::string, TexturePair> textures_;  // by resolved path; "" is white
    const TexturePair* white_ = nullptr;  // the texture and map of parts without one
    const TexturePair* black_ = nullptr;  // the emission map of parts without one
    // Reused every frame for the draw order (no allocation once warm).
    std::vector<std::vector<glm::vec3>> centres_;
    std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>> bounds_;  // per object and part, object space
    std::vector<std::vector<float>> opacity_;
    std::vector<DrawItem> order_;
};

}  // namespace lightlab
