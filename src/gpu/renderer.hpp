// Draws a Scene with OpenGL: the only place that knows how scene structs
// become GL state. GPU copies of meshes and textures are cached and rebuilt
// only when an object's geometry changes (scene/geometry.hpp's key).
#pragma once

#include "gpu/mesh_buffer.hpp"
#include "gpu/shader_program.hpp"
#include "gpu/texture.hpp"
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
    // (a texture that cannot be read is shown as a checker, one larger than
    // the GPU allows is scaled down; a model's clean-up is reported).
    // `progress` hears about model files while they load. Textures no object
    // uses any more are freed.
    std::vector<std::string> sync(const Scene& scene, const GeometryProgress& progress = {});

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

private:
    struct GpuPart {
        MeshBuffer mesh;
        Material material;
        const Texture* texture = nullptr;
    };
    struct GpuObject {
        std::string key;
        std::vector<GpuPart> parts;
    };
    struct Programs {
        ShaderProgram flat, gouraud, phong;
    };

    Programs build_programs() const;
    const Texture* texture_for(const std::string& path, std::vector<std::string>& warnings);

    std::string shader_dir_;
    std::unique_ptr<Programs> programs_;
    std::vector<GpuObject> objects_;
    std::map<std::string, Texture> textures_;  // by resolved path; "" is white
    GLuint lights_ubo_ = 0;
    struct PackedLight {
        float position_type[4];
        float direction_enabled[4];
        float diffuse[4];
        float specular[4];
        float attenuation[4];
    };
    std::array<PackedLight, kMaxLights> packed_{};  // reused: no allocation per frame
};

}  // namespace lightlab
