// The shadow map: the opaque parts' depth as the shadow light sees it,
// drawn into a depth texture that the lighting programs sample
// (sampler2DShadow, 3x3 PCF in shaders/lighting.glsl). Redrawn only when
// the light's matrix or an object's world matrix changes, or after
// invalidate() (the grid's nine views and still scenes draw it once).
#pragma once

#include "gpu/gpu_objects.hpp"
#include "gpu/shader_program.hpp"
#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace lightlab {

class ShadowPass {
public:
    static constexpr int kMapSize = 2048;
    // 16-bit depth: 8 MiB instead of 16 for the 2048x2048 map; over the
    // scene's bounding sphere that is still far finer than the slope-scaled
    // bias (tests/gl/test_gl_shadows.cpp).
    static constexpr GLenum kDepthFormat = GL_DEPTH_COMPONENT16;

    // 1x1 until a light casts shadows: the sampler always has a depth
    // texture, and scenes without shadows do not pay the map's memory.
    ShadowPass();
    ~ShadowPass();
    ShadowPass(const ShadowPass&) = delete;
    ShadowPass& operator=(const ShadowPass&) = delete;

    // Draws the opaque parts of `objects` (scene.objects[i]'s world matrix)
    // from `light` with `program` (its light_MVP at `light_mvp`), unless
    // nothing changed, and returns world -> shadow map coordinates.
    // Restores framebuffer and viewport.
    glm::mat4 draw(const Scene& scene, const Light& light, const std::vector<GpuObject>& objects,
                   ShaderProgram& program, GLint light_mvp);
    // The next draw() draws (geometry or materials may have changed).
    void invalidate() { valid_ = false; }
    // The depth texture on `unit`; GL_TEXTURE0 active afterwards.
    void bind(GLint unit) const;

    // The last map drawn, as a 512x512 grey image (near white, far black);
    // empty if none was drawn. Drawn through shadow_map_view.frag from
    // `shader_dir` (built on first use; throws ShaderError), the same
    // route on desktop GL and on ES, which has no depth read-back.
    Image image(const std::string& shader_dir);
    // How many times draw() has drawn the map (tests: it is not redrawn
    // while nothing that casts shadows changed).
    int draws() const { return draws_; }

private:
    GLuint fbo_ = 0, depth_ = 0;
    std::unique_ptr<ShaderProgram> view_program_;  // image()'s
    GLuint view_vao_ = 0;                          // its draw has no attributes
    int draws_ = 0;  // draw() calls that drew the map
    bool allocated_ = false;  // the map has its full size
    // What the map was last drawn for.
    glm::mat4 light_vp_{0.0f};
    std::vector<glm::mat4> worlds_;
    bool valid_ = false;
};

}  // namespace lightlab
