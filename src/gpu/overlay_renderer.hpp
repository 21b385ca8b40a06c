// Draws overlay lines and triangles (scene/overlay_geometry.hpp, built by
// ui/overlay.hpp's build_overlay(): normals, wireframe, lights, the probe's
// arrows) over a view the Renderer has just drawn, with the same camera and
// depth-tested against the scene's depth, so they sit in it.
//
// Use, per view and frame, into the same framebuffer and viewport:
//     renderer.draw(scene, view, viewport);
//     overlays.draw(build_overlay(scene, geometry, view, settings, probe), scene.camera, viewport);
// draw() does not clear; it leaves depth testing on.
#pragma once

#include "gpu/renderer.hpp"
#include "gpu/shader_program.hpp"
#include "scene/overlay_geometry.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace lightlab {

class OverlayRenderer {
public:
    // Pulls overlay lines towards the viewer by this much normalized device
    // depth: enough to win against the surface they lie on, small enough
    // (~5 mm at 3 m with the default camera) not to show through objects.
    static constexpr float kDepthBias = 2e-4f;

    // Compiles overlay.vert/.frag from `shader_dir`; throws ShaderError.
    explicit OverlayRenderer(std::string shader_dir);
    ~OverlayRenderer();
    OverlayRenderer(const OverlayRenderer&) = delete;
    OverlayRenderer& operator=(const OverlayRenderer&) = delete;

    void draw(const OverlayGeometry& lists, const Camera& camera, const Viewport& viewport);

    // Recompile from disk; on error keep the last good program, return false
    // with the log in `error`.
    bool reload_shaders(std::string* error);
    std::vector<std::string> shader_files() const { return program_.files(); }

private:
    ShaderProgram build() const;
    void upload_and_draw(const std::vector<OverlayVertex>& vertices, GLenum mode);

    std::string shader_dir_;
    ShaderProgram program_;
    GLuint vao_ = 0, vbo_ = 0;
    std::size_t capacity_ = 0;  // bytes in vbo_: grown, never shrunk, so no allocation per frame
};

}  // namespace lightlab
