// Draws a Scene with OpenGL: the only place that knows how scene structs
// become GL state. GPU copies of meshes and textures are cached and rebuilt
// only when an object's geometry changes (scene/geometry.hpp's key).
#pragma once

#include "gpu/mesh_buffer.hpp"
#include "gpu/shader_program.hpp"
#include "gpu/texture.hpp"
#include "scene/draw_order.hpp"
#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lightlab {

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;  // GL convention: y from the bottom
};

class Renderer {
public:
    static constexpr int kMaxLights = 128;  // = MAX_LIGHTS in shaders/lighting.glsl

    // Compiles every shading mode's program from `shader_dir`; throws ShaderError.
    explicit Renderer(std::string shader_dir);
    ~Renderer();

    // Bring the GPU copies up to date with the scene. Builds everything new
    // before replacing anything, so on an error (GeometryError, naming the
    // file) the previous state is intact. Returns warnings, one line each
    // (a texture that cannot be read is shown as a checker).
    std::vector<std::string> sync(const Scene& scene);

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

    // The last shadow map drawn, as a grey image (near white, far black):
    // the lab's view of what the light sees. Empty if none was drawn.
    Image shadow_map_image();
    static constexpr int kShadowMapSize = 2048;

private:
    struct GpuPart {
        MeshBuffer mesh;
        Material material;
        const Texture* texture = nullptr;       // linear: the sheet's pipeline
        const Texture* texture_srgb = nullptr;  // the same image decoded from sRGB
    };
    struct GpuObject {
        std::string key;
        std::vector<GpuPart> parts;
        std::vector<glm::vec3> centres;  // per part, object space
        std::vector<std::pair<glm::vec3, glm::vec3>> bounds;  // per part: object-space box
    };
    struct Programs {
        ShaderProgram flat, gouraud, phong;
        ShaderProgram shadow_depth;  // the shadow map pass
    };

    Programs build_programs() const;
    // Both variants of a texture (linear, sRGB-decoded), loaded once.
    std::pair<const Texture*, const Texture*> textures_for(const std::string& path,
                                                           std::vector<std::string>& warnings);

    std::string shader_dir_;
    std::unique_ptr<Programs> programs_;
    std::vector<GpuObject> objects_;
    std::map<std::string, std::pair<Texture, Texture>> textures_;  // by resolved path; "" is white
    GLuint lights_ubo_ = 0;
    GLuint shadow_fbo_ = 0, shadow_depth_ = 0;
    bool shadow_drawn_ = false;
    // Draws the opaque parts' depth from `light` into the shadow map and
    // returns world -> shadow map coordinates. Restores framebuffer and viewport.
    glm::mat4 draw_shadow_map(const Scene& scene, const Light& light);
    // Reused every frame for the draw order (no allocation once warm).
    std::vector<std::vector<glm::vec3>> centres_;
    std::vector<std::vector<float>> opacity_;
    std::vector<DrawItem> order_;
    struct PackedLight {
        float position_type[4];
        float direction_enabled[4];
        float diffuse[4];
        float specular[4];
        float attenuation[4];
        float cone[4];
    };
    std::array<PackedLight, kMaxLights> packed_{};  // reused: no allocation per frame
};

}  // namespace lightlab
