// The shadow map pass.
#include "gpu/shadow_pass.hpp"

#include "gpu/framebuffer.hpp"
#include "gpu/gl_state_scope.hpp"
#include "scene/draw_order.hpp"
#include "scene/shadows.hpp"

#include <cmath>
#include <limits>

namespace lightlab {

ShadowPass::ShadowPass() {
    // Depth compared in the sampler (sampler2DShadow), no filtering (the
    // shader does 3x3 PCF), lit beyond its border.
    glGenTextures(1, &depth_);
    glBindTexture(GL_TEXTURE_2D, depth_);
    glTexImage2D(GL_TEXTURE_2D, 0, kDepthFormat, 1, 1, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
    const GLenum no_colour = GL_NONE;
    glDrawBuffers(1, &no_colour);  // glDrawBuffer is desktop GL only
    glReadBuffer(GL_NONE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

ShadowPass::~ShadowPass() {
    if (view_vao_) glDeleteVertexArrays(1, &view_vao_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &depth_);
}

glm::mat4 ShadowPass::draw(const Scene& scene, const Light& light, const std::vector<GpuObject>& objects,
                           ShaderProgram& program, GLint light_mvp) {
    const std::size_t n = std::min(objects.size(), scene.objects.size());
    // The scene's bounding sphere, from every part's box in world space.
    Box box;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::mat4 world = scene.objects[i].transform.world();
        for (const auto& [a, b] : objects[i].bounds)
            for (int c = 0; c < 8; ++c) box.add(glm::vec3(world * glm::vec4(box_corner(a, b, c), 1.0f)));
    }
    const glm::mat4 light_vp = shadow_view_projection(light, box.centre(), glm::length(box.size()) * 0.5f);
    bool same = valid_ && light_vp == light_vp_ && worlds_.size() == objects.size();
    for (std::size_t i = 0; same && i < n; ++i) same = worlds_[i] == scene.objects[i].transform.world();
    if (same) return shadow_texture_matrix(light_vp);
    light_vp_ = light_vp;
    worlds_.resize(objects.size());
    for (std::size_t i = 0; i < n; ++i) worlds_[i] = scene.objects[i].transform.world();
    valid_ = true;

    if (!allocated_) {
        glBindTexture(GL_TEXTURE_2D, depth_);
        glTexImage2D(GL_TEXTURE_2D, 0, kDepthFormat, kMapSize, kMapSize, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT,
                     nullptr);
        glBindTexture(GL_TEXTURE_2D, 0);
        allocated_ = true;
    }
    const TargetStateScope restore_target;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, kMapSize, kMapSize);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);  // slope-scaled bias against shadow acne
    program.use();
    for (std::size_t i = 0; i < n; ++i) {
        const glm::mat4 mvp = light_vp * scene.objects[i].transform.world();
        glUniformMatrix4fv(light_mvp, 1, GL_FALSE, &mvp[0][0]);
        for (const GpuPart& part : objects[i].parts)
            if (casts_shadow(part.material)) part.mesh.draw();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    ++draws_;
    return shadow_texture_matrix(light_vp);
}

void ShadowPass::bind(GLint unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, depth_);  // always a depth texture on the shadow sampler
    glActiveTexture(GL_TEXTURE0);
}

Image ShadowPass::image(const std::string& shader_dir) {
    if (draws_ == 0) return {};
    if (!view_program_) {
        view_program_ = std::make_unique<ShaderProgram>(
            shader_dir, std::vector<ShaderSource>{{GL_VERTEX_SHADER, "fullscreen_triangle.vert"},
                                                  {GL_FRAGMENT_SHADER, "shadow_map_view.frag"}});
        glGenVertexArrays(1, &view_vao_);  // core profile: a draw needs one, even without attributes
    }
    constexpr int kOut = 512;  // a 512x512 view is plenty
    const TargetStateScope restore_target;
    GLint previous_program = 0, previous_vao = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &previous_vao);
    const GLboolean depth_test = glIsEnabled(GL_DEPTH_TEST), blend = glIsEnabled(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);

    Framebuffer target(kOut, kOut, 0);
    target.bind();
    view_program_->use();
    view_program_->set("depth_map", 0);
    view_program_->set("step_texels", kMapSize / kOut);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, depth_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);  // the depth itself, not a comparison
    glBindVertexArray(view_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glBindTexture(GL_TEXTURE_2D, 0);
    Image img = target.read_rgb();  // top row first

    glBindVertexArray(GLuint(previous_vao));
    glUseProgram(GLuint(previous_program));
    if (depth_test) glEnable(GL_DEPTH_TEST);
    if (blend) glEnable(GL_BLEND);
    return img;
}

}  // namespace lightlab
