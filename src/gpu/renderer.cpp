// The scene renderer: sync() uploads, draw() draws a frame from its parts.
#include "gpu/renderer.hpp"

#include "scene/shadows.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace lightlab {

namespace {

const std::string kBlack = "\x01black";  // texture cache key of the default emission map

void uniform3(GLint location, const glm::vec3& v) { glUniform3f(location, v.x, v.y, v.z); }
void uniform_matrix(GLint location, const glm::mat4& m) { glUniformMatrix4fv(location, 1, GL_FALSE, &m[0][0]); }

}  // namespace

Renderer::Renderer(std::string shader_dir, GenericPrograms generics)
    : programs_(std::move(shader_dir), generics == GenericPrograms::AtStart) {
    Image white(1, 1, 4);
    std::fill(white.pixels.begin(), white.pixels.end(), 255);
    textures_.emplace("", TexturePair(white));
    Image black(1, 1, 4);
    black.pixels = {0, 0, 0, 255};
    textures_.emplace(kBlack, TexturePair(black));
    white_ = &textures_.find("")->second;
    black_ = &textures_.find(kBlack)->second;
}

// --- sync(): upload what the AssetCache holds ---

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
    const std::vector<ObjectGeometry>& geometry = assets.geometry();
    if (geometry.size() != scene.objects.size())
        throw std::invalid_argument("Renderer::sync: the assets were not updated for this scene");
    // The window syncs every frame (the panel edits materials live): the
    // shadow map is redrawn only when what casts shadows changed, the
    // geometry or which parts are opaque (translucent ones cast none). A
    // map redrawn every frame cost the default scene a quarter of its frame
    // on llvmpipe (docs/performance.md).
    bool casters_changed = objects_.size() != geometry.size();
    objects_.resize(geometry.size());
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        GpuObject& o = objects_[i];
        const std::vector<Part>& parts = geometry[i].parts;
        if (o.key != assets.keys()[i]) {  // new geometry: upload it
            casters_changed = true;
            o.key = assets.keys()[i];
            o.parts.clear();
            o.parts.resize(parts.size());
            o.centres.clear();
            o.bounds.clear();
            for (std::size_t p = 0; p < parts.size(); ++p) {
                o.centres.push_back(bounding_box_centre(parts[p].mesh));
                const Box box = bounds(parts[p].mesh);
                o.bounds.emplace_back(box.lo, box.hi);
                o.parts[p].mesh = MeshBuffer(parts[p].mesh);
            }
        }
        for (std::size_t p = 0; p < parts.size(); ++p) {  // materials every time: they are edited live
            casters_changed = casters_changed || casts_shadow(o.parts[p].material) != casts_shadow(parts[p].material);
            o.parts[p].material = parts[p].material;
            upload_part_textures(o.parts[p], parts[p], assets, warnings);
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
    free_unused_textures();
    if (casters_changed) shadow_.invalidate();
    return warnings;
}

void Renderer::upload_part_textures(GpuPart& gp, const Part& part, const AssetCache& assets,
                                    std::vector<std::string>& warnings) {
    const MaterialMaps& maps = part.maps;
    gp.texture = textures_for(part.texture, assets, warnings);
    gp.diffuse_map = textures_for(maps.diffuse, assets, warnings);  // "" is white
    gp.specular_map = &textures_for(maps.specular, assets, warnings)->linear();
    gp.emission_map = maps.emission.empty() ? black_ : textures_for(maps.emission, assets, warnings);
    gp.normal_map = maps.normal.empty() ? nullptr : &textures_for(maps.normal, assets, warnings)->linear();
}

void Renderer::free_unused_textures() {
    // Nothing draws with them any more (the white and black ones stay).
    for (auto it = textures_.begin(); it != textures_.end();) {
        bool used = it->first.empty() || it->first == kBlack;
        const TexturePair* t = &it->second;
        for (const GpuObject& o : objects_)
            for (const GpuPart& p : o.parts)
                used = used || p.texture == t || p.diffuse_map == t || p.specular_map == &t->linear() ||
                       p.emission_map == t || p.normal_map == &t->linear();
        it = used ? std::next(it) : textures_.erase(it);
    }
}

std::size_t Renderer::triangle_count() const {
    std::size_t n = 0;
    for (const GpuObject& o : objects_)
        for (const GpuPart& p : o.parts) n += std::size_t(p.mesh.index_count()) / 3;
    return n;
}

// --- draw(): one view of the scene ---

void Renderer::draw(const Scene& scene, const ViewSettings& view, const Viewport& vp) {
    // --- Shadow map first: it has its own framebuffer and viewport ---
    const int shadow_light = shadow_light_index(scene, view);
    Frame f{scene, view, vp, {}};
    if (shadow_light >= 0) {
        // The program first: built on demand, and only then is its uniform's
        // location known (as arguments of one call the two may be evaluated
        // in either order).
        ShaderProgram& shadow_program = programs_.shadow();
        const GLint light_mvp = programs_.shadow_light_MVP();
        f.shadow_matrix = shadow_.draw(scene, scene.lights[std::size_t(shadow_light)], objects_, shadow_program, light_mvp);
    }
    clear_viewport(scene, view, vp);

    // --- Lights in shading order; the pass (and its clusters); the program keys ---
    f.lights = lights_.pack(scene.lights, shadow_light);
    const glm::mat4 projection = scene.camera.projection(float(vp.width) / float(vp.height));
    f.view_proj = projection * scene.camera.view();
    f.pass = choose_pass(f, projection);
    // The clustered pass reads lights by an index from its list: a texture
    // buffer is faster for that on llvmpipe than a uniform block (docs/performance.md).
    const bool uniform_block = f.pass != kPhongClustered && f.lights.count <= kMaxUniformLights;
    f.view_key = view_key(f.pass, view, f.lights.shadow_type, uniform_block);
    f.layout_key = settled_layout_key(f.lights);
    last_draw_fixed_ends_ = key_fixes_ends(f.layout_key);

    // --- Light data and shadow map where the programs read them ---
    lights_.upload(uniform_block);
    shadow_.bind(kUnitShadowMap);

    // --- Surfaces: opaque first (nearest first), then translucent back to front ---
    ++draw_count_;
    draw_parts(f);
}

void Renderer::clear_viewport(const Scene& scene, const ViewSettings& view, const Viewport& vp) const {
    // This viewport only: the grid shares one framebuffer.
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    // The background is a colour like any other: encoded in the sRGB pipeline.
    const glm::vec3 clear = view.gamma == Gamma::Srgb ? linear_to_srgb(glm::clamp(scene.background, 0.0f, 1.0f))
                                                      : scene.background;
    glClearColor(clear.r, clear.g, clear.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // planes are seen from both sides, as in the lab
}

int Renderer::choose_pass(const Frame& f, const glm::mat4& projection) {
    const ViewSettings& view = f.view;
    const bool phong = view.shading == ShadingMode::Phong;
    // (The false-colour views are phong.frag's alone: no culling there.)
    const bool cull = phong && view.terms != TermSet::A && view.debug_view == DebugView::Shaded &&
                      (culling_ == LightCulling::On ||
                       (culling_ == LightCulling::Auto && f.lights.points >= kCullingMinLights));
    last_draw_culled_ = false;
    if (cull) {
        ClusterView cv;
        cv.view = f.scene.camera.view();
        cv.projection = projection;
        cv.near_plane = f.scene.camera.near_plane;
        cv.far_plane = f.scene.camera.far_plane;
        cv.width = f.viewport.width;
        cv.height = f.viewport.height;
        last_draw_culled_ = clusters_.upload(lights_.point_lights(), cv);
    }
    if (view.shading == ShadingMode::Flat) return kFlat;
    if (!phong) return kGouraud;
    return last_draw_culled_ ? kPhongClustered : kPhong;
}

std::uint64_t Renderer::settled_layout_key(const LightLayout& lights) {
    const auto now = std::chrono::steady_clock::now();
    if (lights.ends != last_ends_ || lights.ranged != last_ranged_) {
        last_ends_ = lights.ends;
        last_ranged_ = lights.ranged;
        ends_changed_at_ = now;
    }
    return specialised_ && now - ends_changed_at_ >= specialisation_delay_ ? layout_key(lights) : 0;
}

void Renderer::draw_parts(const Frame& f) {
    draw_order(f.scene, centres_, opacity_, order_);  // scene/draw_order.hpp
    sort_opaque_front_to_back(f.scene, bounds_, order_);
    const bool phong = f.view.shading == ShadingMode::Phong;
    const bool srgb = f.view.gamma == Gamma::Srgb;
    std::size_t current_object = std::size_t(-1);
    GLuint current_program = 0;
    bool blending = false;
    for (const DrawItem& item : order_) {
        if (item.translucent && !blending) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);  // see what is behind, whatever the order inside one part
            blending = true;
        }
        const GpuPart& part = objects_[item.object].parts[item.part];
        const bool normal_mapped = part.normal_map && f.view.normal_maps && phong;
        LightingProgram& lp = program_for(f, part, normal_mapped);
        if (lp.program.id() != current_program) {
            current_program = lp.program.id();
            lp.program.use();
            if (lp.draw_uniforms_set != draw_count_) {
                set_draw_uniforms(f, lp.u);
                lp.draw_uniforms_set = draw_count_;
            }
            current_object = std::size_t(-1);  // matrices are per program
        }
        if (item.object != current_object) {
            current_object = item.object;
            const glm::mat4 world = f.scene.objects[item.object].transform.world();
            uniform_matrix(lp.u.MVP, f.view_proj * world);
            uniform_matrix(lp.u.world, world);
            uniform_matrix(lp.u.worldIT, normal_matrix(world));  // the sheet: inverse transpose with GLM on the CPU
        }
        set_part_uniforms(lp.u, part, srgb, normal_mapped);
        part.mesh.draw(f.view.shading == ShadingMode::Flat);
    }
    if (blending) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(0);
}

LightingProgram& Renderer::program_for(const Frame& f, const GpuPart& part, bool normal_mapped) {
    // The part's switches; the maps only matter in Phong shading.
    const bool phong = f.view.shading == ShadingMode::Phong;
    const std::uint64_t key =
        f.view_key | part_key({.texture = part.texture != white_,
                               .diffuse_map = phong && part.diffuse_map != white_,
                               .specular_map = phong && part.specular_map != &white_->linear(),
                               .emission_map = phong && part.emission_map != black_,
                               .normal_map = normal_mapped,
                               .unlit = part.material.unlit});
    // Deferring: the program with the ends a uniform is always ready, for
    // the moment the lights change.
    LightingProgram* lp = nullptr;
    if (specialised_) {
        if (specialisation_delay_.count() > 0 || !f.layout_key) lp = programs_.variant(key);
        if (f.layout_key) lp = programs_.variant(key | f.layout_key);
    }
    return lp ? *lp : programs_.generic(f.pass);
}

// The uniforms one draw shares, set once per program per draw.
void Renderer::set_draw_uniforms(const Frame& f, const ProgramUniforms& u) const {
    const ViewSettings& view = f.view;
    const auto& e = f.lights.ends;
    glUniform4i(u.light_ends, e[0], e[1], e[2], e[3]);
    uniform3(u.ambient_light, f.scene.ambient);
    glUniform1i(u.terms, int(view.terms));
    glUniform1i(u.specular_model, int(view.specular_model));
    uniform3(u.eye_world, f.scene.camera.eye);
    glUniform1i(u.pitfall_specular_without_gate, view.pitfalls.specular_without_gate);
    glUniform1i(u.pitfall_normal_with_world, view.pitfalls.normal_with_world);
    glUniform1i(u.pitfall_normal_w1, view.pitfalls.normal_w1);
    glUniform1i(u.pitfall_no_renormalize, view.pitfalls.no_renormalize);
    glUniform1i(u.srgb_output, view.gamma == Gamma::Srgb);
    glUniform1i(u.debug_view, int(view.debug_view));
    glUniform1i(u.shadow_type, f.lights.shadow_type);
    uniform_matrix(u.shadow_matrix, f.shadow_matrix);
    glUniform1f(u.shadow_texel, 1.0f / float(kShadowMapSize));
    if (last_draw_culled_)
        clusters_.set_uniforms(u, {float(f.viewport.x), float(f.viewport.y)}, f.scene.camera.view());
}

void Renderer::set_part_uniforms(const ProgramUniforms& u, const GpuPart& part, bool srgb, bool normal_mapped) const {
    uniform3(u.material_ambient, part.material.ambient);
    uniform3(u.material_diffuse, part.material.diffuse);
    uniform3(u.material_specular, part.material.specular);
    glUniform1f(u.material_shininess, part.material.shininess);
    uniform3(u.material_emission, part.material.emission);
    glUniform1i(u.material_unlit, part.material.unlit);
    glUniform1f(u.material_opacity, part.material.opacity);
    // Colour textures in the view's decoding (the sRGB one is made on first use).
    const auto decoded = [srgb](const TexturePair* t) -> const Texture& { return srgb ? t->srgb() : t->linear(); };
    decoded(part.texture).bind(kUnitTexture);
    decoded(part.diffuse_map).bind(kUnitDiffuseMap);
    part.specular_map->bind(kUnitSpecularMap);
    decoded(part.emission_map).bind(kUnitEmissionMap);
    if (normal_mapped) part.normal_map->bind(kUnitNormalMap);
    glUniform1i(u.has_normal_map, normal_mapped);
}

}  // namespace lightlab
