// The scene renderer.
#include "gpu/renderer.hpp"

#include "scene/shadows.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace lightlab {

namespace {

// Texture units: 0 the surface's texture, then the light data and the
// cluster lists (texture buffers), the shadow map and the lighting maps.
constexpr GLint kUnitLights = 1, kUnitClusterLists = 2, kUnitClusterLights = 3, kUnitShadowMap = 4;
constexpr GLint kUnitDiffuseMap = 5, kUnitSpecularMap = 6, kUnitEmissionMap = 7, kUnitNormalMap = 8;
constexpr GLuint kLightsBinding = 0;
const std::string kBlack = "\x01black";  // texture cache key of the default emission map

// The passes: flat, Gouraud, Phong, Phong with clustered lights.
enum Pass { kFlat, kGouraud, kPhong, kPhongClustered };

std::vector<ShaderSource> pass_sources(int pass) {
    switch (pass) {
        case kFlat: return {{GL_VERTEX_SHADER, "flat.vert"}, {GL_GEOMETRY_SHADER, "flat.geom"}, {GL_FRAGMENT_SHADER, "flat.frag"}};
        case kGouraud: return {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "gouraud.frag"}};
        case kPhong: return {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}};
        default: return {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong_clustered.frag"}};
    }
}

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

std::uint32_t key_field(std::uint64_t key, KeyBit bit, int width = 1) {
    return std::uint32_t((key >> bit) & ((std::uint64_t(1) << width) - 1u));
}

// The #defines that fix every switch to the key's values.
std::string program_defines(std::uint64_t key) {
    std::string d = "#define FIXED_SWITCHES\n";
    auto define = [&d](const char* name, int value) {
        d += "#define ";
        d += name;
        d += ' ';
        d += std::to_string(value);
        d += '\n';
    };
    auto define_bool = [&d](const char* name, std::uint32_t value) {  // GLSL has no int -> bool conversion
        d += "#define ";
        d += name;
        d += value ? " true\n" : " false\n";
    };
    define("FIXED_TERMS", int(key_field(key, kKeyTerms, 2)));
    define("FIXED_SPECULAR_MODEL", int(key_field(key, kKeyModel, 2)));
    define("FIXED_DEBUG_VIEW", int(key_field(key, kKeyDebug, 2)));
    define_bool("FIXED_SRGB_OUTPUT", key_field(key, kKeySrgb));
    define("FIXED_SHADOW_TYPE", int(key_field(key, kKeyShadow, 2)) - 1);
    define_bool("FIXED_PITFALL_GATE", key_field(key, kKeyPitfallGate));
    define_bool("FIXED_PITFALL_WORLD", key_field(key, kKeyPitfallWorld));
    define_bool("FIXED_PITFALL_W1", key_field(key, kKeyPitfallW1));
    define_bool("FIXED_PITFALL_RENORMALIZE", key_field(key, kKeyPitfallRenormalize));
    define_bool("FIXED_UNLIT", key_field(key, kKeyUnlit));
    define_bool("FIXED_HAS_TEXTURE", key_field(key, kKeyTexture));
    define_bool("FIXED_HAS_DIFFUSE_MAP", key_field(key, kKeyDiffuseMap));
    define_bool("FIXED_HAS_SPECULAR_MAP", key_field(key, kKeySpecularMap));
    define_bool("FIXED_HAS_EMISSION_MAP", key_field(key, kKeyEmissionMap));
    define_bool("FIXED_HAS_NORMAL_MAP", key_field(key, kKeyNormalMap));
    if (key_field(key, kKeyUniformBlock)) d += "#define LIGHTS_IN_UNIFORM_BLOCK\n";
    if (key_field(key, kKeyFixedKinds)) {
        d += "#define FIXED_LIGHT_KINDS\n";
        define_bool("FIXED_HAS_POINT_LIGHTS", key_field(key, kKeyPoints));
        define_bool("FIXED_HAS_SPOT_LIGHTS", key_field(key, kKeySpots));
        define_bool("FIXED_HAS_DIRECTIONAL_LIGHTS", key_field(key, kKeyDirectionals));
        define_bool("FIXED_HAS_LIGHT_RANGES", key_field(key, kKeyRanges));
    }
    if (key_field(key, kKeyFixedEnds)) {
        d += "#define FIXED_LIGHT_ENDS ";
        for (int k = 0; k < 4; ++k) {
            d += std::to_string(key_field(key, KeyBit(kKeyEnds + 4 * k), 4));
            d += k < 3 ? ", " : "\n";
        }
    }
    return d;
}

ShaderProgram build(const std::string& dir, std::vector<ShaderSource> sources, const std::string& defines = "") {
    ShaderProgram p(dir, sources, defines);
    p.bind_uniform_block("Lights", kLightsBinding);
    p.use();
    p.set("texImage", 0);
    p.set("light_data", kUnitLights);
    p.set("cluster_lists", kUnitClusterLists);
    p.set("cluster_lights", kUnitClusterLights);
    p.set("shadow_map", kUnitShadowMap);
    p.set("diffuse_map", kUnitDiffuseMap);
    p.set("specular_map", kUnitSpecularMap);
    p.set("emission_map", kUnitEmissionMap);
    p.set("normal_map", kUnitNormalMap);
    return p;
}

// A buffer and the buffer texture that reads it as `format`.
void make_texture_buffer(GLuint& buffer, GLuint& texture, GLenum format, std::size_t bytes) {
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_TEXTURE_BUFFER, buffer);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_DRAW);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

// The cluster index list is capped by the texture buffer size the driver
// allows (GL guarantees 65536 texels; llvmpipe has far more) and by 16 MiB.
std::size_t max_cluster_indices() {
    GLint texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    return std::min<std::size_t>(std::size_t(std::max(texels, 65536)), std::size_t(1) << 22);
}

void bind_texture_buffer(GLint unit, GLuint texture) {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glActiveTexture(GL_TEXTURE0);
}

void uniform3(GLint location, const glm::vec3& v) { glUniform3f(location, v.x, v.y, v.z); }
void uniform_matrix(GLint location, const glm::mat4& m) { glUniformMatrix4fv(location, 1, GL_FALSE, &m[0][0]); }

void copy3(float* dst, const glm::vec3& v, float w) {
    dst[0] = v.x;
    dst[1] = v.y;
    dst[2] = v.z;
    dst[3] = w;
}

}  // namespace

Renderer::Renderer(std::string shader_dir, GenericPrograms generics)
    : shader_dir_(std::move(shader_dir)) {
    programs_ = std::make_unique<Programs>(generics == GenericPrograms::AtStart ? build_programs() : Programs{});
    glGenBuffers(1, &lights_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, lights_ubo_);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(kMaxUniformLights * sizeof(PackedLight)), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    make_texture_buffer(lights_buffer_, lights_texture_, GL_RGBA32F, sizeof(packed_));
    // Empty until the first culled draw (upload_clusters) sizes them.
    make_texture_buffer(cluster_lists_buffer_, cluster_lists_texture_, GL_RG32UI, 0);
    make_texture_buffer(cluster_lights_buffer_, cluster_lights_texture_, GL_R32UI, 0);
    Image white(1, 1, 4);
    std::fill(white.pixels.begin(), white.pixels.end(), 255);
    textures_.emplace("", TexturePair(white));
    Image black(1, 1, 4);
    black.pixels = {0, 0, 0, 255};
    textures_.emplace(kBlack, TexturePair(black));
    white_ = &textures_.find("")->second;
    black_ = &textures_.find(kBlack)->second;
    point_lights_.resize(kMaxLights);
    clustered_lights_.resize(kMaxLights);

    // The shadow map: depth compared in the sampler (sampler2DShadow), no
    // filtering (the shader does 3x3 PCF), lit beyond its border. 1x1 until
    // a light casts shadows (draw_shadow_map() gives it its size): the
    // sampler always has a depth texture, and scenes without shadows do not
    // pay its memory.
    glGenTextures(1, &shadow_depth_);
    glBindTexture(GL_TEXTURE_2D, shadow_depth_);
    glTexImage2D(GL_TEXTURE_2D, 0, kShadowDepthFormat, 1, 1, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &shadow_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_depth_, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

Renderer::~Renderer() {
    const GLuint textures[] = {lights_texture_, cluster_lists_texture_, cluster_lights_texture_};
    const GLuint buffers[] = {lights_buffer_, cluster_lists_buffer_, cluster_lights_buffer_};
    glDeleteTextures(3, textures);
    glDeleteBuffers(3, buffers);
    glDeleteBuffers(1, &lights_ubo_);
    if (shadow_fbo_) glDeleteFramebuffers(1, &shadow_fbo_);
    if (shadow_depth_) glDeleteTextures(1, &shadow_depth_);
}

glm::mat4 Renderer::draw_shadow_map(const Scene& scene, const Light& light) {
    // The scene's bounding sphere, from every part's box in world space.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < objects_.size() && i < scene.objects.size(); ++i) {
        const glm::mat4 world = scene.objects[i].transform.world();
        for (const auto& [a, b] : objects_[i].bounds)
            for (int c = 0; c < 8; ++c) {
                glm::vec3 w = glm::vec3(world * glm::vec4(box_corner(a, b, c), 1.0f));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
    }
    glm::vec3 centre = (lo + hi) * 0.5f;
    float radius = glm::length(hi - lo) * 0.5f;
    const glm::mat4 light_vp = shadow_view_projection(light, centre, radius);
    bool same = shadow_valid_ && light_vp == shadow_light_vp_ && shadow_worlds_.size() == objects_.size();
    for (std::size_t i = 0; same && i < objects_.size() && i < scene.objects.size(); ++i)
        same = shadow_worlds_[i] == scene.objects[i].transform.world();
    if (same) return shadow_texture_matrix(light_vp);
    shadow_light_vp_ = light_vp;
    shadow_worlds_.resize(objects_.size());
    for (std::size_t i = 0; i < objects_.size() && i < scene.objects.size(); ++i)
        shadow_worlds_[i] = scene.objects[i].transform.world();
    shadow_valid_ = true;

    if (!shadow_allocated_) {
        glBindTexture(GL_TEXTURE_2D, shadow_depth_);
        glTexImage2D(GL_TEXTURE_2D, 0, kShadowDepthFormat, kShadowMapSize, kShadowMapSize, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_SHORT, nullptr);
        glBindTexture(GL_TEXTURE_2D, 0);
        shadow_allocated_ = true;
    }
    GLint previous_fbo = 0, previous_viewport[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
    glGetIntegerv(GL_VIEWPORT, previous_viewport);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
    glViewport(0, 0, kShadowMapSize, kShadowMapSize);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);  // slope-scaled bias against shadow acne
    shadow_program().use();
    for (std::size_t i = 0; i < objects_.size() && i < scene.objects.size(); ++i) {
        uniform_matrix(programs_->shadow_light_MVP, light_vp * scene.objects[i].transform.world());
        for (const GpuPart& part : objects_[i].parts)
            if (part.material.opacity >= 1.0f) part.mesh.draw();  // translucent surfaces cast no shadow
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fbo));
    glViewport(previous_viewport[0], previous_viewport[1], previous_viewport[2], previous_viewport[3]);
    shadow_drawn_ = true;
    return shadow_texture_matrix(light_vp);
}

Image Renderer::shadow_map_image() {
    if (!shadow_drawn_) return {};
    std::vector<float> depth(std::size_t(kShadowMapSize) * kShadowMapSize);
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, shadow_fbo_);
    glReadPixels(0, 0, kShadowMapSize, kShadowMapSize, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
    const int out = 512, step = kShadowMapSize / out;  // a 512x512 view is plenty
    Image img(out, out, 3);
    for (int y = 0; y < out; ++y)
        for (int x = 0; x < out; ++x) {
            float d = depth[std::size_t((out - 1 - y) * step) * kShadowMapSize + std::size_t(x * step)];
            std::uint8_t v = std::uint8_t(std::lround((1.0f - d) * 255.0f));
            std::uint8_t* p = img.at(x, y);
            p[0] = p[1] = p[2] = v;
        }
    return img;
}



Renderer::Uniforms Renderer::Uniforms::of(GLuint program) {
    auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    Uniforms u;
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

namespace {
const std::vector<ShaderSource> kShadowSources{{GL_VERTEX_SHADER, "shadow_depth.vert"},
                                               {GL_FRAGMENT_SHADER, "shadow_depth.frag"}};
}  // namespace

std::unique_ptr<Renderer::Generic> Renderer::build_generic(int pass) const {
    auto g = std::make_unique<Generic>();
    g->program = build(shader_dir_, pass_sources(pass));
    g->u = Uniforms::of(g->program.id());
    return g;
}

void Renderer::build_shadow_program(Programs& p) const {
    p.shadow_depth = std::make_unique<ShaderProgram>(shader_dir_, kShadowSources);
    p.shadow_light_MVP = glGetUniformLocation(p.shadow_depth->id(), "light_MVP");
}

Renderer::Programs Renderer::build_programs() const {
    Programs p;
    for (int pass = kFlat; pass <= kPhongClustered; ++pass) p.pass[std::size_t(pass)] = build_generic(pass);
    build_shadow_program(p);
    return p;
}

Renderer::Generic& Renderer::generic(int pass) {
    std::unique_ptr<Generic>& slot = programs_->pass[std::size_t(pass)];
    if (!slot) slot = build_generic(pass);
    return *slot;
}

std::size_t Renderer::generic_programs_built() const {
    return std::size_t(std::count_if(programs_->pass.begin(), programs_->pass.end(),
                                     [](const auto& g) { return g != nullptr; })) +
           (programs_->shadow_depth ? 1 : 0);
}

ShaderProgram& Renderer::shadow_program() {
    if (!programs_->shadow_depth) build_shadow_program(*programs_);
    return *programs_->shadow_depth;
}

bool Renderer::reload_shaders(std::string* error) {
    try {
        auto fresh = std::make_unique<Programs>(build_programs());
        programs_ = std::move(fresh);
        variants_.clear();  // recompiled from the new files on first use
        return true;
    } catch (const ShaderError& e) {
        if (error) *error = e.what();
        return false;
    }
}

Renderer::Variant* Renderer::variant(std::uint64_t key) {
    auto it = variants_.find(key);
    if (it != variants_.end()) return it->second.get();
    std::unique_ptr<Variant> v;
    try {
        v = std::make_unique<Variant>();
        v->program = build(shader_dir_, pass_sources(int(key_field(key, kKeyPass, 2))), program_defines(key));
        v->u = Uniforms::of(v->program.id());
    } catch (const ShaderError&) {
        v.reset();  // the generic program still draws it
    }
    return variants_.emplace(key, std::move(v)).first->second.get();
}

std::vector<std::string> Renderer::shader_files() const {
    // From the sources, not the built programs: with OnDemand some are not
    // built, and a file that cannot be read now is still one to watch.
    std::vector<std::string> all;
    std::vector<ShaderSource> sources = kShadowSources;
    for (int pass = kFlat; pass <= kPhongClustered; ++pass)
        for (const ShaderSource& s : pass_sources(pass)) sources.push_back(s);
    for (const ShaderSource& s : sources) {
        std::vector<std::string> files;
        try {
            expand_includes(shader_dir_, s.path, files);
        } catch (const ShaderError&) {
            files = {s.path};  // the include it names is missing: the file itself still counts
        }
        for (const std::string& f : files)
            if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
    }
    return all;
}

const TexturePair* Renderer::textures_for(const std::string& path, const AssetCache& assets,
                                         std::vector<std::string>& warnings) {
    auto it = textures_.find(path);
    if (it != textures_.end()) return &it->second;
    const Image& img = assets.image(path);
    const int limit = Texture::max_side();
    if (img.width > limit || img.height > limit) {
        warnings.push_back(path + ": " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                           " is larger than this GPU's limit of " + std::to_string(limit) + " (scaled down)");
        return &textures_.emplace(path, TexturePair(resize_to_fit(img, limit))).first->second;
    }
    return &textures_.emplace(path, TexturePair(img)).first->second;
}

std::vector<std::string> Renderer::sync(const Scene& scene, const AssetCache& assets) {
    std::vector<std::string> warnings;
    shadow_valid_ = false;  // geometry or materials (opacity) may have changed
    const std::vector<ObjectGeometry>& geometry = assets.geometry();
    if (geometry.size() != scene.objects.size())
        throw std::invalid_argument("Renderer::sync: the assets were not updated for this scene");
    objects_.resize(geometry.size());
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        GpuObject& o = objects_[i];
        const std::vector<Part>& parts = geometry[i].parts;
        if (o.key != assets.keys()[i]) {  // new geometry: upload it
            o.key = assets.keys()[i];
            o.parts.clear();
            o.parts.resize(parts.size());
            o.centres.clear();
            o.bounds.clear();
            for (std::size_t p = 0; p < parts.size(); ++p) {
                o.centres.push_back(bounding_box_centre(parts[p].mesh));
                glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
                for (const Vertex& v : parts[p].mesh.vertices) {
                    lo = glm::min(lo, v.position);
                    hi = glm::max(hi, v.position);
                }
                o.bounds.emplace_back(lo, hi);
                o.parts[p].mesh = MeshBuffer(parts[p].mesh);
            }
        }
        for (std::size_t p = 0; p < parts.size(); ++p) {  // materials every time: they are edited live
            GpuPart& gp = o.parts[p];
            gp.material = parts[p].material;
            gp.texture = textures_for(parts[p].texture, assets, warnings);
            assign_maps(gp, parts[p].maps, assets, warnings);
        }
    }
    centres_.resize(objects_.size());
    bounds_.resize(objects_.size());
    opacity_.resize(objects_.size());
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        centres_[i] = objects_[i].centres;
        bounds_[i] = objects_[i].bounds;
        opacity_[i].resize(objects_[i].parts.size());
        for (std::size_t p = 0; p < objects_[i].parts.size(); ++p)
            opacity_[i][p] = objects_[i].parts[p].material.opacity;
    }
    // Free textures nothing draws with any more (the white and black ones stay).
    for (auto it = textures_.begin(); it != textures_.end();) {
        bool used = it->first.empty() || it->first == kBlack;
        const TexturePair* t = &it->second;
        for (const GpuObject& o : objects_)
            for (const GpuPart& p : o.parts)
                used = used || p.texture == t || p.diffuse_map == t || p.specular_map == &t->linear() ||
                       p.emission_map == t || p.normal_map == &t->linear();
        it = used ? std::next(it) : textures_.erase(it);
    }
    return warnings;
}

void Renderer::assign_maps(GpuPart& gp, const MaterialMaps& maps, const AssetCache& assets,
                           std::vector<std::string>& warnings) {
    gp.diffuse_map = textures_for(maps.diffuse, assets, warnings);  // "" is white
    gp.specular_map = &textures_for(maps.specular, assets, warnings)->linear();
    gp.emission_map = maps.emission.empty() ? black_ : textures_for(maps.emission, assets, warnings);
    gp.normal_map = maps.normal.empty() ? nullptr : &textures_for(maps.normal, assets, warnings)->linear();
}

std::size_t Renderer::triangle_count() const {
    std::size_t n = 0;
    for (const GpuObject& o : objects_)
        for (const GpuPart& p : o.parts) n += std::size_t(p.mesh.index_count()) / 3;
    return n;
}

bool Renderer::upload_clusters(const Scene& scene, int point_count, const glm::mat4& projection,
                               const Viewport& vp) {
    ClusterView cv;
    cv.view = scene.camera.view();
    cv.projection = projection;
    cv.near_plane = scene.camera.near_plane;
    cv.far_plane = scene.camera.far_plane;
    cv.width = vp.width;
    cv.height = vp.height;
    // The lists of the last build still stand if neither the view nor a
    // point light (position, range: what the lists depend on; the packed
    // lights are the enabled ones, so switching one changes the count)
    // changed: a still scene builds and uploads them once.
    const bool same = clusters_valid_ && cv == clusters_view_ && point_count == clusters_points_ &&
                      std::equal(point_lights_.begin(), point_lights_.begin() + point_count, clustered_lights_.begin(),
                                 [](const Light& a, const Light& b) {
                                     return a.position == b.position && a.range == b.range;
                                 });
    if (same) {
        bind_texture_buffer(kUnitClusterLists, cluster_lists_texture_);
        bind_texture_buffer(kUnitClusterLights, cluster_lights_texture_);
        return true;
    }
    clusters_valid_ = false;
    if (!clusters_) {
        clusters_ = std::make_unique<LightClusters>(kMaxLights, max_cluster_indices());
        glBindBuffer(GL_TEXTURE_BUFFER, cluster_lists_buffer_);
        glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(clusters_->lists().size() * sizeof(std::uint32_t)), nullptr,
                     GL_DYNAMIC_DRAW);
    }
    if (!clusters_->build(std::span<const Light>(point_lights_.data(), std::size_t(point_count)), cv)) return false;

    glBindBuffer(GL_TEXTURE_BUFFER, cluster_lists_buffer_);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(clusters_->lists().size() * sizeof(std::uint32_t)),
                    clusters_->lists().data());
    glBindBuffer(GL_TEXTURE_BUFFER, cluster_lights_buffer_);
    if (clusters_->index_count() > cluster_lights_capacity_) {  // grows only: no reallocation in the steady state
        cluster_lights_capacity_ = std::max({clusters_->index_count(), 2 * cluster_lights_capacity_, std::size_t(1) << 16});
        glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(cluster_lights_capacity_ * sizeof(std::uint32_t)), nullptr,
                     GL_DYNAMIC_DRAW);
    }
    if (clusters_->index_count() > 0)
        glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(clusters_->index_count() * sizeof(std::uint32_t)),
                        clusters_->indices().data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    bind_texture_buffer(kUnitClusterLists, cluster_lists_texture_);
    bind_texture_buffer(kUnitClusterLights, cluster_lights_texture_);
    clusters_valid_ = true;
    clusters_view_ = cv;
    clusters_points_ = point_count;
    std::copy(point_lights_.begin(), point_lights_.begin() + point_count, clustered_lights_.begin());
    return true;
}

void Renderer::draw(const Scene& scene, const ViewSettings& view, const Viewport& vp) {
    // --- Shadow map first: it has its own framebuffer and viewport ---
    const int shadow_light = shadow_light_index(scene, view);
    glm::mat4 shadow_matrix(1.0f);
    if (shadow_light >= 0) shadow_matrix = draw_shadow_map(scene, scene.lights[std::size_t(shadow_light)]);

    // --- Clear this viewport only (the grid shares one framebuffer) ---
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    const bool srgb = view.gamma == Gamma::Srgb;
    // The background is a colour like any other: encoded in the sRGB pipeline.
    const glm::vec3 clear = srgb ? linear_to_srgb(glm::clamp(scene.background, 0.0f, 1.0f)) : scene.background;
    glClearColor(clear.r, clear.g, clear.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // planes are seen from both sides, as in the lab

    // --- Lights: the enabled ones, six vec4 each, in shading order ---
    // (lighting/lighting.hpp: the shadow light, points, spots, directionals;
    // light_ends marks where each kind ends.)
    const std::span<const Light> lights(scene.lights.data(), std::min(scene.lights.size(), std::size_t(kMaxLights)));
    int count = 0, points = 0;
    int ends[4] = {0, 0, 0, 0};
    int shadow_type = -1;
    bool ranged = false;  // some light has a finite range
    for_each_in_shading_order(lights, shadow_light, [&](std::size_t i) {
        const Light& l = lights[i];
        if (int(i) == shadow_light) shadow_type = int(l.type);
        PackedLight& p = packed_[std::size_t(count++)];
        const bool positional = l.type != LightType::Directional;
        copy3(p.position_type, l.position, float(int(l.type)));  // = LIGHT_* in lighting.glsl
        copy3(p.direction_enabled, l.direction, 1.0f);
        copy3(p.diffuse, l.diffuse, 1.0f);
        copy3(p.specular, l.specular, 1.0f);
        copy3(p.attenuation, l.attenuation, positional ? l.range : 0.0f);
        ranged = ranged || (positional && l.range > 0.0f);
        // The same expressions as spot_cone() in src/lighting/lighting.cpp, so both get the same floats.
        copy3(p.cone, {std::cos(glm::radians(l.inner_cone_degrees)), std::cos(glm::radians(l.outer_cone_degrees)), 0.0f},
              0.0f);
        if (int(i) == shadow_light) {
            ends[0] = count;
        } else if (l.type == LightType::Point) {
            point_lights_[std::size_t(points++)] = l;
            ends[1] = count;
        } else if (l.type == LightType::Spot) {
            ends[2] = count;
        }
        ends[3] = count;
    });
    ends[1] = std::max(ends[1], ends[0]);  // an empty kind ends where the one before it does
    ends[2] = std::max(ends[2], ends[1]);

    // --- Which pass; the clusters if it culls ---
    const glm::mat4 projection = scene.camera.projection(float(vp.width) / float(vp.height));
    const glm::mat4 view_proj = projection * scene.camera.view();
    const bool phong = view.shading == ShadingMode::Phong;
    // (The false-colour views are phong.frag's alone: no culling there.)
    const bool cull = phong && view.terms != TermSet::A && view.debug_view == DebugView::Shaded &&
                      (culling_ == LightCulling::On ||
                       (culling_ == LightCulling::Auto && points >= kCullingMinLights));
    last_draw_culled_ = cull && upload_clusters(scene, points, projection, vp);
    const int pass = view.shading == ShadingMode::Flat ? kFlat
                     : !phong                         ? kGouraud
                     : last_draw_culled_              ? kPhongClustered
                                                      : kPhong;
    // The clustered pass reads lights by an index from its list: a texture
    // buffer is faster for that on llvmpipe than a uniform block (measured).
    const bool uniform_block = pass != kPhongClustered && count <= kMaxUniformLights;
    std::uint64_t view_key =
        std::uint32_t(pass) << kKeyPass | std::uint32_t(view.terms) << kKeyTerms |
        std::uint32_t(view.specular_model) << kKeyModel | std::uint32_t(view.debug_view) << kKeyDebug |
        std::uint32_t(view.gamma == Gamma::Srgb) << kKeySrgb |
        std::uint32_t(view.pitfalls.specular_without_gate) << kKeyPitfallGate |
        std::uint32_t(view.pitfalls.normal_with_world) << kKeyPitfallWorld |
        std::uint32_t(view.pitfalls.normal_w1) << kKeyPitfallW1 |
        std::uint32_t(view.pitfalls.no_renormalize) << kKeyPitfallRenormalize |
        std::uint32_t(shadow_type + 1) << kKeyShadow | std::uint32_t(uniform_block) << kKeyUniformBlock;
    // The lights' layout: which kinds are present and, for a few lights,
    // light_ends too; unless they changed a moment ago and specialisation
    // is deferred (set_specialisation_delay()).
    const auto now = std::chrono::steady_clock::now();
    if (!std::equal(ends, ends + 4, last_ends_.begin()) || ranged != last_ranged_) {
        std::copy(ends, ends + 4, last_ends_.begin());
        last_ranged_ = ranged;
        ends_changed_at_ = now;
    }
    std::uint64_t layout = 0;
    if (specialised_ && now - ends_changed_at_ >= specialisation_delay_) {
        layout = std::uint64_t(1) << kKeyFixedKinds | std::uint64_t(ends[1] > ends[0]) << kKeyPoints |
                 std::uint64_t(ends[2] > ends[1]) << kKeySpots | std::uint64_t(ends[3] > ends[2]) << kKeyDirectionals |
                 std::uint64_t(ranged) << kKeyRanges;
        if (count <= kMaxFixedLights) {
            layout |= std::uint64_t(1) << kKeyFixedEnds;
            for (int k = 0; k < 4; ++k) layout |= std::uint64_t(ends[k]) << (kKeyEnds + 4 * k);
        }
    }
    last_draw_fixed_ends_ = (layout >> kKeyFixedEnds) & 1u;

    // --- Light data where the programs read it ---
    const GLsizeiptr light_bytes = GLsizeiptr(count * sizeof(PackedLight));
    if (uniform_block) {
        glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lights_ubo_);
        if (count > 0) glBufferSubData(GL_UNIFORM_BUFFER, 0, light_bytes, packed_.data());
    }
    // The generic programs read the texture buffer: filled too, so a failed
    // variant's fallback sees the lights.
    glBindBuffer(GL_TEXTURE_BUFFER, lights_buffer_);
    if (count > 0) glBufferSubData(GL_TEXTURE_BUFFER, 0, light_bytes, packed_.data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    bind_texture_buffer(kUnitLights, lights_texture_);
    glActiveTexture(GLenum(GL_TEXTURE0 + kUnitShadowMap));
    glBindTexture(GL_TEXTURE_2D, shadow_depth_);  // always a depth texture on the shadow sampler
    glActiveTexture(GL_TEXTURE0);

    // The uniforms one draw shares, set once per program per draw.
    ++draw_count_;
    auto set_draw_uniforms = [&](const Uniforms& u) {
        glUniform4i(u.light_ends, ends[0], ends[1], ends[2], ends[3]);
        uniform3(u.ambient_light, scene.ambient);
        glUniform1i(u.terms, int(view.terms));
        glUniform1i(u.specular_model, int(view.specular_model));
        uniform3(u.eye_world, scene.camera.eye);
        glUniform1i(u.pitfall_specular_without_gate, view.pitfalls.specular_without_gate);
        glUniform1i(u.pitfall_normal_with_world, view.pitfalls.normal_with_world);
        glUniform1i(u.pitfall_normal_w1, view.pitfalls.normal_w1);
        glUniform1i(u.pitfall_no_renormalize, view.pitfalls.no_renormalize);
        glUniform1i(u.srgb_output, srgb);
        glUniform1i(u.debug_view, int(view.debug_view));
        glUniform1i(u.shadow_type, shadow_type);
        uniform_matrix(u.shadow_matrix, shadow_matrix);
        glUniform1f(u.shadow_texel, 1.0f / float(kShadowMapSize));
        if (last_draw_culled_) {
            const glm::mat4 v = scene.camera.view();
            glUniform2f(u.cluster_viewport_origin, float(vp.x), float(vp.y));
            glUniform2f(u.cluster_tile_size, clusters_->tile_size().x, clusters_->tile_size().y);
            glUniform4f(u.cluster_view_z, v[0][2], v[1][2], v[2][2], v[3][2]);  // row 2 (GLM is column-major)
            glUniform2f(u.cluster_depth, clusters_->near_plane(), clusters_->depth_scale());
        }
    };
    Generic* generic = nullptr;  // the pass's generic program, looked up (or built) when a part needs it
    bool generic_set = false;

    // --- Surfaces: opaque first (nearest first), then translucent back to front (scene/draw_order.hpp) ---
    draw_order(scene, centres_, opacity_, order_);
    sort_opaque_front_to_back(scene, bounds_, order_);
    std::size_t current_object = std::size_t(-1);
    GLuint current_program = 0;
    const Uniforms* u = nullptr;
    bool blending = false;
    for (const DrawItem& item : order_) {
        if (item.translucent && !blending) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);  // see what is behind, whatever the order inside one part
            blending = true;
        }
        const GpuPart& part = objects_[item.object].parts[item.part];
        const bool normal_mapped = part.normal_map && view.normal_maps && phong;
        // The part's switches; the maps only matter in Phong shading.
        const std::uint64_t key =
            view_key | std::uint32_t(part.texture != white_) << kKeyTexture |
            std::uint32_t(phong && part.diffuse_map != white_) << kKeyDiffuseMap |
            std::uint32_t(phong && part.specular_map != &white_->linear()) << kKeySpecularMap |
            std::uint32_t(phong && part.emission_map != black_) << kKeyEmissionMap |
            std::uint32_t(normal_mapped) << kKeyNormalMap | std::uint32_t(part.material.unlit) << kKeyUnlit;
        // Deferring: the program with the ends a uniform is always ready,
        // for the moment the lights change.
        Variant* special = nullptr;
        if (specialised_) {
            if (specialisation_delay_.count() > 0 || !layout) special = variant(key);
            if (layout) special = variant(key | layout);
        }
        if (!special && !generic) generic = &this->generic(pass);
        ShaderProgram& prog = special ? special->program : generic->program;
        if (prog.id() != current_program) {
            current_program = prog.id();
            prog.use();
            u = special ? &special->u : &generic->u;
            if (special ? special->frame_uniforms_set != draw_count_ : !generic_set) {
                set_draw_uniforms(*u);
                if (special)
                    special->frame_uniforms_set = draw_count_;
                else
                    generic_set = true;
            }
            current_object = std::size_t(-1);  // matrices are per program
        }
        if (item.object != current_object) {
            current_object = item.object;
            const glm::mat4 world = scene.objects[item.object].transform.world();
            uniform_matrix(u->MVP, view_proj * world);
            uniform_matrix(u->world, world);
            uniform_matrix(u->worldIT, normal_matrix(world));  // the sheet: inverse transpose with GLM on the CPU
        }
        uniform3(u->material_ambient, part.material.ambient);
        uniform3(u->material_diffuse, part.material.diffuse);
        uniform3(u->material_specular, part.material.specular);
        glUniform1f(u->material_shininess, part.material.shininess);
        uniform3(u->material_emission, part.material.emission);
        glUniform1i(u->material_unlit, part.material.unlit);
        glUniform1f(u->material_opacity, part.material.opacity);
        // Colour textures in the view's decoding (the sRGB one is made on first use).
        const auto decoded = [srgb](const TexturePair* t) -> const Texture& { return srgb ? t->srgb() : t->linear(); };
        decoded(part.texture).bind(0);
        decoded(part.diffuse_map).bind(kUnitDiffuseMap);
        part.specular_map->bind(kUnitSpecularMap);
        decoded(part.emission_map).bind(kUnitEmissionMap);
        if (normal_mapped) part.normal_map->bind(kUnitNormalMap);
        glUniform1i(u->has_normal_map, normal_mapped);
        part.mesh.draw();
    }
    if (blending) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(0);
}

}  // namespace lightlab
