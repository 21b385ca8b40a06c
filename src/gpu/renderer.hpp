// Draws a Scene with OpenGL: the only place that knows how scene structs
// become GL state. GPU copies of the meshes and images of an AssetCache
// (scene/asset_cache.hpp, where the files are read) are kept and uploaded
// again only when an object's geometry changes (scene/geometry.hpp's key).
#pragma once

#include "gpu/light_culling.hpp"
#include "gpu/mesh_buffer.hpp"
#include "gpu/shader_program.hpp"
#include "gpu/texture.hpp"
#include "scene/draw_order.hpp"
#include "scene/asset_cache.hpp"
#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <unordered_map>
#include <string>
#include <vector>

namespace lightlab {

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;  // GL convention: y from the bottom
};

// When the Phong pass culls lights by cluster (gpu/light_culling.hpp).
// Auto: from kCullingMinLights lights on; with fewer the plain loop is cheaper.
enum class LightCulling { Auto, Off, On };

class Renderer {
public:
    static constexpr int kMaxLights = 1024;  // = MAX_LIGHTS in shaders/lighting.glsl (a texture buffer)
    static constexpr int kMaxUniformLights = 128;  // fewer: a uniform block, read faster than a texture buffer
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
    ~Renderer();

    // Bring the GPU copies up to date with `assets`, which update(scene)
    // has just brought up to date with `scene` (scene/asset_cache.hpp: the
    // files are read and decoded there; this only uploads). Meshes are
    // uploaded where an object's geometry key changed, materials and
    // textures taken every time. Returns warnings, one line each (a
    // texture larger than the GPU allows is scaled down). Textures no
    // object uses any more are freed.
    std::vector<std::string> sync(const Scene& scene, const AssetCache& assets);

    // Clear the viewport to the background and draw the scene into the
    // bound framebuffer. sync() must have seen this scene's objects.
    void draw(const Scene& scene, const ViewSettings& view, const Viewport& viewport);

    // Recompile from disk. On error keep the last good programs and return
    // false with the mapped log in `error`.
    bool reload_shaders(std::string* error);

    // The files the programs are built from (for watching them).
    std::vector<std::string> shader_files() const;
    const std::string& shader_dir() const { return shader_dir_; }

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
    static constexpr int kMaxFixedLights = 8;
    // Off: every draw uses the generic programs (all switches uniforms), for
    // comparing them with the specialised ones (tests).
    void set_specialised_programs(bool on) { specialised_ = on; }
    // Specialised programs compiled so far (failed ones included).
    std::size_t compiled_programs() const { return variants_.size(); }
    // Generic programs built so far, the shadow pass's included (tests).
    std::size_t generic_programs_built() const;
    // Whether the last draw() looped over cluster lists (false: over all lights).
    bool last_draw_culled() const { return last_draw_culled_; }

    // The last shadow map drawn, as a grey image (near white, far black):
    // the lab's view of what the light sees. Empty if none was drawn.
    Image shadow_map_image();
    static constexpr int kShadowMapSize = 2048;
    // 16-bit depth: 8 MiB instead of 16 for the 2048x2048 map; over the
    // scene's bounding sphere that is still far finer than the slope-scaled
    // bias (tests/gl/test_gl_shadows.cpp).
    static constexpr GLenum kShadowDepthFormat = GL_DEPTH_COMPONENT16;

private:
    struct GpuPart {
        MeshBuffer mesh;
        Material material;
        const TexturePair* texture = nullptr;  // linear (the sheet's pipeline) or decoded from sRGB
        // Lighting maps: colour maps in both decodings, data maps linear.
        const TexturePair* diffuse_map = nullptr;
        const TexturePair* emission_map = nullptr;
        const Texture* specular_map = nullptr;
        const Texture* normal_map = nullptr;  // null: none
    };
    struct GpuObject {
        std::string key;
        std::vector<GpuPart> parts;
        std::vector<glm::vec3> centres;  // per part, object space
        std::vector<std::pair<glm::vec3, glm::vec3>> bounds;  // per part: object-space box
    };
    void assign_maps(GpuPart& gp, const MaterialMaps& maps, const AssetCache& assets,
                     std::vector<std::string>& warnings);
    // Uniform locations resolved once per program, so a frame builds no
    // string and looks nothing up (-1: not in this program; GL ignores it).
    struct Uniforms {
        GLint MVP, world, worldIT, eye_world;
        GLint light_ends, ambient_light, terms, specular_model;
        GLint pitfall_specular_without_gate, pitfall_normal_with_world, pitfall_normal_w1, pitfall_no_renormalize;
        GLint material_ambient, material_diffuse, material_specular, material_shininess;
        GLint material_emission, material_unlit, material_opacity, has_normal_map;
        GLint srgb_output, debug_view, shadow_type, shadow_matrix, shadow_texel;
        GLint cluster_viewport_origin, cluster_tile_size, cluster_view_z, cluster_depth;
        static Uniforms of(GLuint program);
    };
    struct Generic {
        ShaderProgram program;
        Uniforms u{};
    };
    struct Programs {
        // By pass (flat, Gouraud, Phong, Phong with culled lights); null
        // until built (GenericPrograms::OnDemand).
        std::array<std::unique_ptr<Generic>, 4> pass;
        std::unique_ptr<ShaderProgram> shadow_depth;  // the shadow map pass
        GLint shadow_light_MVP = -1;
    };

    // A specialised program: every switch of shaders/switches.glsl fixed at
    // compile time for one combination of view and part (the KeyBit key in
    // renderer.cpp), compiled on first use and kept. If one fails to compile
    // (a shader file broken since the last good build) the generic program
    // draws instead. The light count is not part of it.
    struct Variant {
        ShaderProgram program;
        Uniforms u{};
        std::uint64_t frame_uniforms_set = 0;  // draw_count_ when the per-draw uniforms were last set
    };
    Variant* variant(std::uint64_t key);  // null: failed to compile

    Programs build_programs() const;  // all of them; throws ShaderError
    std::unique_ptr<Generic> build_generic(int pass) const;  // one; throws ShaderError
    void build_shadow_program(Programs& p) const;           // into `p`; throws ShaderError
    Generic& generic(int pass);        // built on first use; throws ShaderError
    ShaderProgram& shadow_program();   // likewise
    // Clusters of the packed point lights (point_lights_), uploaded; false: too many to list.
    bool upload_clusters(const Scene& scene, int point_count, const glm::mat4& projection, const Viewport& vp);
    // A texture in both decodings (linear, sRGB-decoded), uploaded once from `assets`.
    const TexturePair* textures_for(const std::string& path, const AssetCache& assets,
                                    std::vector<std::string>& warnings);
    // Draws the opaque parts' depth from `light` into the shadow map and
    // returns world -> shadow map coordinates. Restores framebuffer and viewport.
    glm::mat4 draw_shadow_map(const Scene& scene, const Light& light);

    std::string shader_dir_;
    std::unique_ptr<Programs> programs_;
    std::unordered_map<std::uint64_t, std::unique_ptr<Variant>> variants_;  // null: failed
    std::array<int, 4> last_ends_{-1, -1, -1, -1};  // light_ends of the last draw
    bool last_ranged_ = false;                       // and whether a light had a finite range
    std::chrono::steady_clock::time_point ends_changed_at_{};
    std::chrono::milliseconds specialisation_delay_{0};
    bool last_draw_fixed_ends_ = false;
    bool specialised_ = true;
    std::uint64_t draw_count_ = 0;
    const TexturePair* white_ = nullptr;  // the texture and map of parts without one
    const TexturePair* black_ = nullptr;  // the emission map of parts without one
    std::vector<GpuObject> objects_;
    std::map<std::string, TexturePair> textures_;  // by resolved path; "" is white
    GLuint shadow_fbo_ = 0, shadow_depth_ = 0;
    bool shadow_drawn_ = false;
    bool shadow_allocated_ = false;  // the map has its full size
    // What the shadow map was last drawn for: redrawn only when the light's
    // matrix or an object's world matrix changes, or after sync() (the grid's
    // nine views and still scenes draw it once).
    glm::mat4 shadow_light_vp_{0.0f};
    std::vector<glm::mat4> shadow_worlds_;
    bool shadow_valid_ = false;
    // Reused every frame for the draw order (no allocation once warm).
    std::vector<std::vector<glm::vec3>> centres_;
    std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>> bounds_;  // per object and part, object space
    std::vector<std::vector<float>> opacity_;
    std::vector<DrawItem> order_;
    GLuint lights_ubo_ = 0;                                            // the first kMaxUniformLights lights
    GLuint lights_buffer_ = 0, lights_texture_ = 0;                    // texture buffer, 6 RGBA32F per light
    GLuint cluster_lists_buffer_ = 0, cluster_lists_texture_ = 0;      // RG32UI per cluster
    GLuint cluster_lights_buffer_ = 0, cluster_lights_texture_ = 0;    // R32UI light indices
    std::size_t cluster_lights_capacity_ = 0;                          // entries the GPU buffer holds
    // Built by the first culled draw, with its GPU lists: a scene of a few
    // lights never pays their ~3 MiB.
    std::unique_ptr<LightClusters> clusters_;
    LightCulling culling_ = LightCulling::Auto;
    bool last_draw_culled_ = false;
    struct PackedLight {
        float position_type[4];
        float direction_enabled[4];
        float diffuse[4];
        float specular[4];
        float attenuation[4];  // w: range, 0 = unlimited
        float cone[4];         // spot: cos(inner), cos(outer)
    };
    std::array<PackedLight, kMaxLights> packed_{};  // in shading order; reused: no allocation per frame
    std::vector<Light> point_lights_;                // the packed point lights, for the clusters (reused)
    // What the cluster lists on the GPU were built for (reused when nothing changed).
    bool clusters_valid_ = false;
    ClusterView clusters_view_;
    int clusters_points_ = 0;
    std::vector<Light> clustered_lights_;
};

}  // namespace lightlab
