// The overlay renderer (see overlay_renderer.hpp).
#include "gpu/overlay_renderer.hpp"

#include <cstddef>

namespace lightlab {

OverlayRenderer::OverlayRenderer(std::string shader_dir) : shader_dir_(std::move(shader_dir)) {
    program_ = build();
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                          reinterpret_cast<void*>(offsetof(OverlayVertex, position_world)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                          reinterpret_cast<void*>(offsetof(OverlayVertex, colour)));
    glBindVertexArray(0);
}

OverlayRenderer::~OverlayRenderer() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

ShaderProgram OverlayRenderer::build() const {
    return ShaderProgram(shader_dir_, {{GL_VERTEX_SHADER, "overlay.vert"}, {GL_FRAGMENT_SHADER, "overlay.frag"}});
}

bool OverlayRenderer::reload_shaders(std::string* error) {
    try {
        program_ = build();
        return true;
    } catch (const ShaderError& e) {
        if (error) *error = e.what();
        return false;
    }
}

void OverlayRenderer::upload_and_draw(const std::vector<OverlayVertex>& vertices, GLenum mode) {
    if (vertices.empty()) return;
    std::size_t bytes = vertices.size() * sizeof(OverlayVertex);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    if (bytes > capacity_) {
        capacity_ = bytes * 2;
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), vertices.data());
    glDrawArrays(mode, 0, GLsizei(vertices.size()));
}

void OverlayRenderer::draw(const OverlayGeometry& lists, const Camera& camera, const Viewport& vp) {
    if (vp.width <= 0 || vp.height <= 0) return;  // a minimized window: no aspect, nothing to see
    if (lists.lines.empty() && lists.triangles.empty()) return;

    // --- State: the scene's camera and viewport, its depth buffer kept ---
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    program_.use();
    program_.set("view_proj", camera.projection(float(vp.width) / float(vp.height)) * camera.view());
    glBindVertexArray(vao_);

    // --- Solid markers first, then the lines with the bias ---
    program_.set("depth_bias", 0.0f);
    upload_and_draw(lists.triangles, GL_TRIANGLES);
    program_.set("depth_bias", kDepthBias);
    upload_and_draw(lists.lines, GL_LINES);

    glBindVertexArray(0);
    glDepthFunc(GL_LESS);  // as the Renderer leaves it
}

}  // namespace lightlab
