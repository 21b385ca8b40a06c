// The scene renderer.
#include "gpu/renderer.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "scene/shadows.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstring>

namespace lightlab {

namespace {

constexpr GLuint kLightsBinding = 0;

ShaderProgram build(const std::string& dir, std::vector<ShaderSource> sources) {
    ShaderProgram p(dir, sources);
    p.bind_uniform_block("Lights", kLightsBinding);
    p.use();
    p.set("texImage", 0);
    return p;
}

void copy3(float* dst, const glm::vec3& v, float w) {
    dst[0] = v.x;
    dst[1] = v.y;
    dst[2] = v.z;
    dst[3] = w;
}

}  // namespace

Renderer::Renderer(std::string shader_dir) : shader_dir_(std::move(shader_dir)) {
    programs_ = std::make_unique<Programs>(build_programs());
    glGenBuffers(1, &lights_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, lights_ubo_);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(packed_), nullptr, GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lights_ubo_);
    Image white(1, 1, 4);
    std::fill(white.pixels.begin(), white.pixels.end(), 255);
    textures_.emplace("", std::make_pair(Texture(white), Texture(white, true)));

    // The shadow map: depth compared in the sampler (sampler2DShadow), no
    // filtering (the shader does 3x3 PCF), lit beyond its border.
    glGenTextures(1, &shadow_depth_);
    glBindTexture(GL_TEXTURE_2D, shadow_depth_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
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
    if (lights_ubo_) glDeleteBuffers(1, &lights_ubo_);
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
                glm::vec3 corner(c & 1 ? b.x : a.x, c & 2 ? b.y : a.y, c & 4 ? b.z : a.z);
                glm::vec3 w = glm::vec3(world * glm::vec4(corner, 1.0f));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
    }
    glm::vec3 centre = (lo + hi) * 0.5f;
    float radius = glm::length(hi - lo) * 0.5f;
    const glm::mat4 light_vp = shadow_view_projection(light, centre, radius);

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
    ShaderProgram& depth = programs_->shadow_depth;
    depth.use();
    for (std::size_t i = 0; i < objects_.size() && i < scene.objects.size(); ++i) {
        depth.set("light_MVP", light_vp * scene.objects[i].transform.world());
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

Renderer::Programs Renderer::build_programs() const {
    Programs p;
    p.flat = build(shader_dir_, {{GL_VERTEX_SHADER, "flat.vert"},
                                 {GL_GEOMETRY_SHADER, "flat.geom"},
                                 {GL_FRAGMENT_SHADER, "flat.frag"}});
    p.gouraud = build(shader_dir_, {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "gouraud.frag"}});
    p.phong = build(shader_dir_, {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}});
    p.shadow_depth = ShaderProgram(shader_dir_, {{GL_VERTEX_SHADER, "shadow_depth.vert"},
                                                 {GL_FRAGMENT_SHADER, "shadow_depth.frag"}});
    for (ShaderProgram* prog : {&p.flat, &p.gouraud, &p.phong}) {
        prog->use();
        prog->set("shadow_map", 1);  // texture unit 1; texImage is 0
    }
    return p;
}

bool Renderer::reload_shaders(std::string* error) {
    try {
        auto fresh = std::make_unique<Programs>(build_programs());
        programs_ = std::move(fresh);
        return true;
    } catch (const ShaderError& e) {
        if (error) *error = e.what();
        return false;
    }
}

std::vector<std::string> Renderer::shader_files() const {
    std::vector<std::string> all;
    for (const ShaderProgram* p : {&programs_->flat, &programs_->gouraud, &programs_->phong})
        for (const std::string& f : p->files())
            if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
    return all;
}

std::pair<const Texture*, const Texture*> Renderer::textures_for(const std::string& path,
                                                                 std::vector<std::string>& warnings) {
    auto it = textures_.find(path);
    if (it != textures_.end()) return {&it->second.first, &it->second.second};
    Image img;
    try {
        img = load_image(path);
    } catch (const ImageError& e) {
        warnings.push_back(std::string(e.what()) + " (showing a checker instead)");
        img = checker_image();
    }
    auto& pair = textures_.emplace(path, std::make_pair(Texture(img), Texture(img, true))).first->second;
    return {&pair.first, &pair.second};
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
            o.centres.clear();
            o.bounds.clear();
            for (Part& part : fresh[i]->parts) {
                o.centres.push_back(bounding_box_centre(part.mesh));
                glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
                for (const Vertex& v : part.mesh.vertices) {
                    lo = glm::min(lo, v.position);
                    hi = glm::max(hi, v.position);
                }
                o.bounds.emplace_back(lo, hi);
                GpuPart gp;
                gp.mesh = MeshBuffer(part.mesh);
                gp.material = part.material;
                std::tie(gp.texture, gp.texture_srgb) = textures_for(part.texture, warnings);
                o.parts.push_back(std::move(gp));
            }
        } else if (scene.objects[i].shape != ShapeKind::Mesh || scene.objects[i].has_material) {
            // Same geometry; the material may have been edited.
            for (GpuPart& gp : o.parts) {
                gp.material = scene.objects[i].material.lighting;
                std::tie(gp.texture, gp.texture_srgb) =
                    textures_for(scene.resolve(scene.objects[i].material.texture), warnings);
            }
        }
    }
    centres_.resize(objects_.size());
    opacity_.resize(objects_.size());
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        centres_[i] = objects_[i].centres;
        opacity_[i].resize(objects_[i].parts.size());
        for (std::size_t p = 0; p < objects_[i].parts.size(); ++p)
            opacity_[i][p] = objects_[i].parts[p].material.opacity;
    }
    return warnings;
}

std::size_t Renderer::triangle_count() const {
    std::size_t n = 0;
    for (const GpuObject& o : objects_)
        for (const GpuPart& p : o.parts) n += std::size_t(p.mesh.index_count()) / 3;
    return n;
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

    // --- Lights ---
    int count = 0;
    for (const Light& l : scene.lights) {
        if (count == kMaxLights) break;
        PackedLight& p = packed_[count++];
        copy3(p.position_type, l.position, float(int(l.type)));  // = LIGHT_* in lighting.glsl
        copy3(p.direction_enabled, l.direction, l.enabled ? 1.0f : 0.0f);
        copy3(p.diffuse, l.diffuse, 1.0f);
        copy3(p.specular, l.specular, 1.0f);
        copy3(p.attenuation, l.attenuation, 0.0f);
        // The same expressions as spot_cone() in src/lighting/lighting.cpp, so both get the same floats.
        copy3(p.cone, {std::cos(glm::radians(l.inner_cone_degrees)), std::cos(glm::radians(l.outer_cone_degrees)), 0.0f},
              0.0f);
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lights_ubo_);
    if (count > 0) glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(count * sizeof(PackedLight)), packed_.data());

    // --- Program and per-view uniforms ---
    ShaderProgram& prog = view.shading == ShadingMode::Flat      ? programs_->flat
                          : view.shading == ShadingMode::Gouraud ? programs_->gouraud
                                                                 : programs_->phong;
    prog.use();
    prog.set("light_count", count);
    prog.set("ambient_light", scene.ambient);
    prog.set("terms", int(view.terms));
    prog.set("specular_model", int(view.specular_model));
    prog.set("eye_world", scene.camera.eye);
    prog.set("pitfall_specular_without_gate", view.pitfalls.specular_without_gate);
    prog.set("pitfall_normal_with_world", view.pitfalls.normal_with_world);
    prog.set("pitfall_normal_w1", view.pitfalls.normal_w1);
    prog.set("pitfall_no_renormalize", view.pitfalls.no_renormalize);
    prog.set("srgb_output", srgb);
    prog.set("debug_view", int(view.debug_view));
    prog.set("shadow_light", shadow_light);
    prog.set("shadow_matrix", shadow_matrix);
    prog.set("shadow_texel", 1.0f / float(kShadowMapSize));
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, shadow_depth_);  // always a depth texture on the shadow sampler
    glActiveTexture(GL_TEXTURE0);
    const glm::mat4 view_proj =
        scene.camera.projection(float(vp.width) / float(vp.height)) * scene.camera.view();

    // --- Surfaces: opaque first, then translucent back to front (scene/draw_order.hpp) ---
    draw_order(scene, centres_, opacity_, order_);
    std::size_t current_object = std::size_t(-1);
    bool blending = false;
    for (const DrawItem& item : order_) {
        if (item.translucent && !blending) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);  // see what is behind, whatever the order inside one part
            blending = true;
        }
        if (item.object != current_object) {
            current_object = item.object;
            const glm::mat4 world = scene.objects[item.object].transform.world();
            prog.set("MVP", view_proj * world);
            prog.set("world", world);
            prog.set("worldIT", normal_matrix(world));  // the sheet: inverse transpose with GLM on the CPU
        }
        const GpuPart& part = objects_[item.object].parts[item.part];
        prog.set("material_ambient", part.material.ambient);
        prog.set("material_diffuse", part.material.diffuse);
        prog.set("material_specular", part.material.specular);
        prog.set("material_shininess", part.material.shininess);
        prog.set("material_emission", part.material.emission);
        prog.set("material_unlit", part.material.unlit);
        prog.set("material_opacity", part.material.opacity);
        (srgb ? part.texture_srgb : part.texture)->bind(0);
        part.mesh.draw();
    }
    if (blending) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    glBindVertexArray(0);
}

}  // namespace lightlab
