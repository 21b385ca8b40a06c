// The scene renderer.
#include "gpu/renderer.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace lightlab {

namespace {

// Texture units: 0 the surface's texture, then the light data and the
// cluster lists (texture buffers).
constexpr GLint kUnitLights = 1, kUnitClusterLists = 2, kUnitClusterLights = 3;
constexpr GLuint kLightsBinding = 0;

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

ShaderProgram build(const std::string& dir, std::vector<ShaderSource> sources, const std::string& defines = "") {
    ShaderProgram p(dir, sources, defines);
    p.bind_uniform_block("Lights", kLightsBinding);
    p.use();
    p.set("texImage", 0);
    p.set("light_data", kUnitLights);
    p.set("cluster_lists", kUnitClusterLists);
    p.set("cluster_lights", kUnitClusterLights);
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

Renderer::Renderer(std::string shader_dir)
    : shader_dir_(std::move(shader_dir)), clusters_(kMaxLights, max_cluster_indices()) {
    programs_ = std::make_unique<Programs>(build_programs());
    glGenBuffers(1, &lights_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, lights_ubo_);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(kMaxUniformLights * sizeof(PackedLight)), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    make_texture_buffer(lights_buffer_, lights_texture_, GL_RGBA32F, sizeof(packed_));
    make_texture_buffer(cluster_lists_buffer_, cluster_lists_texture_, GL_RG32UI,
                        clusters_.lists().size() * sizeof(std::uint32_t));
    cluster_lights_capacity_ = 1 << 16;
    make_texture_buffer(cluster_lights_buffer_, cluster_lights_texture_, GL_R32UI,
                        cluster_lights_capacity_ * sizeof(std::uint32_t));
    Image white(1, 1, 4);
    std::fill(white.pixels.begin(), white.pixels.end(), 255);
    textures_.emplace("", Texture(white));
}

Renderer::~Renderer() {
    const GLuint textures[] = {lights_texture_, cluster_lists_texture_, cluster_lights_texture_};
    const GLuint buffers[] = {lights_buffer_, cluster_lists_buffer_, cluster_lights_buffer_};
    glDeleteTextures(3, textures);
    glDeleteBuffers(3, buffers);
    glDeleteBuffers(1, &lights_ubo_);
}

Renderer::Uniforms Renderer::Uniforms::of(GLuint program) {
    auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    Uniforms u;
    u.MVP = at("MVP");
    u.world = at("world");
    u.worldIT = at("worldIT");
    u.eye_world = at("eye_world");
    u.light_count = at("light_count");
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
    u.cluster_viewport_origin = at("cluster_viewport_origin");
    u.cluster_tile_size = at("cluster_tile_size");
    u.cluster_view_z = at("cluster_view_z");
    u.cluster_depth = at("cluster_depth");
    return u;
}

Renderer::Programs Renderer::build_programs() const {
    Programs p;
    p.flat = build(shader_dir_, {{GL_VERTEX_SHADER, "flat.vert"},
                                 {GL_GEOMETRY_SHADER, "flat.geom"},
                                 {GL_FRAGMENT_SHADER, "flat.frag"}});
    p.gouraud = build(shader_dir_, {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "gouraud.frag"}});
    p.phong = build(shader_dir_, {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}});
    p.flat_u = Uniforms::of(p.flat.id());
    p.gouraud_u = Uniforms::of(p.gouraud.id());
    p.phong_clustered =
        build(shader_dir_, {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong_clustered.frag"}});
    p.phong_u = Uniforms::of(p.phong.id());
    p.phong_clustered_u = Uniforms::of(p.phong_clustered.id());
    return p;
}

bool Renderer::reload_shaders(std::string* error) {
    try {
        auto fresh = std::make_unique<Programs>(build_programs());
        programs_ = std::move(fresh);
        for (auto& v : variants_) v.reset();  // recompiled from the new files on first use
        variant_failed_.fill(false);
        return true;
    } catch (const ShaderError& e) {
        if (error) *error = e.what();
        return false;
    }
}

Renderer::Variant* Renderer::variant(int pass, TermSet terms, SpecularModel model, int storage) {
    const int i = ((pass * 3 + int(terms)) * 2 + int(model)) * kStorages + storage;
    if (variant_failed_[i]) return nullptr;
    if (!variants_[i]) {
        char defines[200];
        int n = std::snprintf(defines, sizeof defines, "#define FIXED_TERMS %d\n#define FIXED_SPECULAR_MODEL %d\n",
                              int(terms), int(model));
        if (storage >= 1) n += std::snprintf(defines + n, sizeof defines - std::size_t(n), "#define LIGHTS_IN_UNIFORM_BLOCK\n");
        if (storage >= 2) std::snprintf(defines + n, sizeof defines - std::size_t(n), "#define FIXED_LIGHT_COUNT %d\n", storage - 2);
        try {
            auto v = std::make_unique<Variant>();
            v->program = build(shader_dir_, pass_sources(pass), defines);
            v->u = Uniforms::of(v->program.id());
            variants_[i] = std::move(v);
        } catch (const ShaderError&) {
            variant_failed_[i] = true;  // the generic program still draws it
            return nullptr;
        }
    }
    return variants_[i].get();
}

std::vector<std::string> Renderer::shader_files() const {
    std::vector<std::string> all;
    for (const ShaderProgram* p : {&programs_->flat, &programs_->gouraud, &programs_->phong, &programs_->phong_clustered})
        for (const std::string& f : p->files())
            if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
    return all;
}

const Texture* Renderer::texture_for(const std::string& path, std::vector<std::string>& warnings) {
    auto it = textures_.find(path);
    if (it != textures_.end()) return &it->second;
    Image img;
    try {
        img = load_image(path);
    } catch (const ImageError& e) {
        warnings.push_back(std::string(e.what()) + " (showing a checker instead)");
        img = checker_image();
    }
    return &textures_.emplace(path, Texture(img)).first->second;
}

std::vector<std::string> Renderer::sync(const Scene& scene) {
    std::vector<std::string> warnings;
    // Build all changed geometry on the CPU first: a failure leaves us as we were.
    std::vector<std::string> keys(scene.objects.size());
    std::vector<std::unique_ptr<ObjectGeometry>> fresh(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        keys[i] = geometry_key(scene, scene.objects[i]);
        bool same = i < objects_.size() && objects_[i].key == keys[i];
        if (!same) fresh[i] = std::make_unique<ObjectGeometry>(build_geometry(scene, scene.objects[i]));
    }
    objects_.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        GpuObject& o = objects_[i];
        if (fresh[i]) {
            o.key = keys[i];
            o.parts.clear();
            for (Part& part : fresh[i]->parts) {
                GpuPart gp;
                gp.mesh = MeshBuffer(part.mesh);
                gp.material = part.material;
                gp.texture = texture_for(part.texture, warnings);
                o.parts.push_back(std::move(gp));
            }
        } else if (scene.objects[i].shape != ShapeKind::Mesh || scene.objects[i].has_material) {
            // Same geometry; the material may have been edited.
            for (GpuPart& gp : o.parts) {
                gp.material = scene.objects[i].material.lighting;
                gp.texture = texture_for(scene.resolve(scene.objects[i].material.texture), warnings);
            }
        }
    }
    return warnings;
}

std::size_t Renderer::triangle_count() const {
    std::size_t n = 0;
    for (const GpuObject& o : objects_)
        for (const GpuPart& p : o.parts) n += std::size_t(p.mesh.index_count()) / 3;
    return n;
}

bool Renderer::upload_clusters(const Scene& scene, int light_count, const glm::mat4& projection,
                               const Viewport& vp) {
    ClusterView cv;
    cv.view = scene.camera.view();
    cv.projection = projection;
    cv.near_plane = scene.camera.near_plane;
    cv.far_plane = scene.camera.far_plane;
    cv.width = vp.width;
    cv.height = vp.height;
    if (!clusters_.build(std::span<const Light>(scene.lights.data(), std::size_t(light_count)), cv)) return false;

    glBindBuffer(GL_TEXTURE_BUFFER, cluster_lists_buffer_);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(clusters_.lists().size() * sizeof(std::uint32_t)),
                    clusters_.lists().data());
    glBindBuffer(GL_TEXTURE_BUFFER, cluster_lights_buffer_);
    if (clusters_.index_count() > cluster_lights_capacity_) {  // grows only: no reallocation in the steady state
        cluster_lights_capacity_ = std::max(clusters_.index_count(), 2 * cluster_lights_capacity_);
        glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(cluster_lights_capacity_ * sizeof(std::uint32_t)), nullptr,
                     GL_DYNAMIC_DRAW);
    }
    if (clusters_.index_count() > 0)
        glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(clusters_.index_count() * sizeof(std::uint32_t)),
                        clusters_.indices().data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    bind_texture_buffer(kUnitClusterLists, cluster_lists_texture_);
    bind_texture_buffer(kUnitClusterLights, cluster_lights_texture_);
    return true;
}

void Renderer::draw(const Scene& scene, const ViewSettings& view, const Viewport& vp) {
    // --- Clear this viewport only (the grid shares one framebuffer) ---
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // planes are seen from both sides, as in the lab

    // --- Lights: packed, five vec4 each (uniform block or texture buffer) ---
    int count = 0;
    for (const Light& l : scene.lights) {
        if (count == kMaxLights) break;
        PackedLight& p = packed_[count++];
        const bool point = l.type == LightType::Point;
        copy3(p.position_type, l.position, float(point ? 0 : 1));
        copy3(p.direction_enabled, l.direction, l.enabled ? 1.0f : 0.0f);
        copy3(p.diffuse, l.diffuse, 1.0f);
        copy3(p.specular, l.specular, 1.0f);
        copy3(p.attenuation, l.attenuation, point ? l.range : 0.0f);
    }

    // --- Program: the specialised variant, else the generic one ---
    const glm::mat4 projection = scene.camera.projection(float(vp.width) / float(vp.height));
    const glm::mat4 view_proj = projection * scene.camera.view();
    const bool phong = view.shading == ShadingMode::Phong;
    const bool cull = phong && view.terms != TermSet::A &&
                      (culling_ == LightCulling::On ||
                       (culling_ == LightCulling::Auto && count >= kCullingMinLights));
    last_draw_culled_ = cull && upload_clusters(scene, count, projection, vp);
    const int pass = view.shading == ShadingMode::Flat ? kFlat
                     : !phong                         ? kGouraud
                     : last_draw_culled_              ? kPhongClustered
                                                      : kPhong;
    // The clustered pass reads lights by an index from its list: a texture
    // buffer is faster for that on llvmpipe than a uniform block (measured).
    const bool uniform_block = pass != kPhongClustered && count <= kMaxUniformLights;
    const int storage = !uniform_block ? 0 : count <= kMaxFixedLightCount ? 2 + count : 1;
    Variant* special = variant(pass, view.terms, view.specular_model, storage);
    ShaderProgram& prog = special               ? special->program
                          : pass == kFlat       ? programs_->flat
                          : pass == kGouraud    ? programs_->gouraud
                          : pass == kPhong      ? programs_->phong
                                                : programs_->phong_clustered;
    const Uniforms& u = special               ? special->u
                        : pass == kFlat       ? programs_->flat_u
                        : pass == kGouraud    ? programs_->gouraud_u
                        : pass == kPhong      ? programs_->phong_u
                                              : programs_->phong_clustered_u;

    // --- Light data where this program reads it ---
    const GLsizeiptr light_bytes = GLsizeiptr(count * sizeof(PackedLight));
    if (special && uniform_block) {
        glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lights_ubo_);
        if (count > 0) glBufferSubData(GL_UNIFORM_BUFFER, 0, light_bytes, packed_.data());
    } else {
        glBindBuffer(GL_TEXTURE_BUFFER, lights_buffer_);
        if (count > 0) glBufferSubData(GL_TEXTURE_BUFFER, 0, light_bytes, packed_.data());
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
        bind_texture_buffer(kUnitLights, lights_texture_);
    }

    prog.use();
    glUniform1i(u.light_count, count);
    uniform3(u.ambient_light, scene.ambient);
    glUniform1i(u.terms, int(view.terms));
    glUniform1i(u.specular_model, int(view.specular_model));
    uniform3(u.eye_world, scene.camera.eye);
    glUniform1i(u.pitfall_specular_without_gate, view.pitfalls.specular_without_gate);
    glUniform1i(u.pitfall_normal_with_world, view.pitfalls.normal_with_world);
    glUniform1i(u.pitfall_normal_w1, view.pitfalls.normal_w1);
    glUniform1i(u.pitfall_no_renormalize, view.pitfalls.no_renormalize);
    if (last_draw_culled_) {
        const glm::mat4 v = scene.camera.view();
        glUniform2f(u.cluster_viewport_origin, float(vp.x), float(vp.y));
        glUniform2f(u.cluster_tile_size, clusters_.tile_size().x, clusters_.tile_size().y);
        glUniform4f(u.cluster_view_z, v[0][2], v[1][2], v[2][2], v[3][2]);  // row 2 (GLM is column-major)
        glUniform2f(u.cluster_depth, clusters_.near_plane(), clusters_.depth_scale());
    }

    // --- Objects ---
    for (std::size_t i = 0; i < objects_.size() && i < scene.objects.size(); ++i) {
        const glm::mat4 world = scene.objects[i].transform.world();
        uniform_matrix(u.MVP, view_proj * world);
        uniform_matrix(u.world, world);
        uniform_matrix(u.worldIT, normal_matrix(world));  // the sheet: inverse transpose with GLM on the CPU
        for (const GpuPart& part : objects_[i].parts) {
            uniform3(u.material_ambient, part.material.ambient);
            uniform3(u.material_diffuse, part.material.diffuse);
            uniform3(u.material_specular, part.material.specular);
            glUniform1f(u.material_shininess, part.material.shininess);
            part.texture->bind(0);
            part.mesh.draw();
        }
    }
    glBindVertexArray(0);
}

}  // namespace lightlab
