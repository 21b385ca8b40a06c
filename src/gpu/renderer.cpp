// The scene renderer.
#include "gpu/renderer.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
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
    textures_.emplace("", Texture(white));
}

Renderer::~Renderer() {
    if (lights_ubo_) glDeleteBuffers(1, &lights_ubo_);
}

Renderer::Programs Renderer::build_programs() const {
    Programs p;
    p.flat = build(shader_dir_, {{GL_VERTEX_SHADER, "flat.vert"},
                                 {GL_GEOMETRY_SHADER, "flat.geom"},
                                 {GL_FRAGMENT_SHADER, "flat.frag"}});
    p.gouraud = build(shader_dir_, {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "gouraud.frag"}});
    p.phong = build(shader_dir_, {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}});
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
    const int limit = Texture::max_side();
    if (img.width > limit || img.height > limit) {
        warnings.push_back(path + ": " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                           " is larger than this GPU's limit of " + std::to_string(limit) + " (scaled down)");
        img = resize_to_fit(img, limit);
    }
    return &textures_.emplace(path, Texture(img)).first->second;
}

std::vector<std::string> Renderer::sync(const Scene& scene, const GeometryProgress& progress) {
    std::vector<std::string> warnings;
    // Build all changed geometry on the CPU first: a failure leaves us as we were.
    std::vector<std::string> keys(scene.objects.size());
    std::vector<std::unique_ptr<ObjectGeometry>> fresh(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        keys[i] = geometry_key(scene, scene.objects[i]);
        bool same = i < objects_.size() && objects_[i].key == keys[i];
        if (!same) fresh[i] = std::make_unique<ObjectGeometry>(build_geometry(scene, scene.objects[i], progress));
    }
    objects_.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        GpuObject& o = objects_[i];
        if (fresh[i]) {
            warnings.insert(warnings.end(), fresh[i]->warnings.begin(), fresh[i]->warnings.end());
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
    // Free textures nothing draws with any more (the white one stays).
    for (auto it = textures_.begin(); it != textures_.end();) {
        bool used = it->first.empty();
        for (const GpuObject& o : objects_)
            for (const GpuPart& p : o.parts) used = used || p.texture == &it->second;
        it = used ? std::next(it) : textures_.erase(it);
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

    // --- Lights ---
    int count = 0;
    for (const Light& l : scene.lights) {
        if (count == kMaxLights) break;
        PackedLight& p = packed_[count++];
        copy3(p.position_type, l.position, float(l.type == LightType::Directional ? 1 : 0));
        copy3(p.direction_enabled, l.direction, l.enabled ? 1.0f : 0.0f);
        copy3(p.diffuse, l.diffuse, 1.0f);
        copy3(p.specular, l.specular, 1.0f);
        copy3(p.attenuation, l.attenuation, 0.0f);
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
    const glm::mat4 view_proj =
        scene.camera.projection(float(vp.width) / float(vp.height)) * scene.camera.view();

    // --- Objects ---
    for (std::size_t i = 0; i < objects_.size() && i < scene.objects.size(); ++i) {
        const glm::mat4 world = scene.objects[i].transform.world();
        prog.set("MVP", view_proj * world);
        prog.set("world", world);
        prog.set("worldIT", normal_matrix(world));  // the sheet: inverse transpose with GLM on the CPU
        for (const GpuPart& part : objects_[i].parts) {
            prog.set("material_ambient", part.material.ambient);
            prog.set("material_diffuse", part.material.diffuse);
            prog.set("material_specular", part.material.specular);
            prog.set("material_shininess", part.material.shininess);
            part.texture->bind(0);
            part.mesh.draw();
        }
    }
    glBindVertexArray(0);
}

}  // namespace lightlab
