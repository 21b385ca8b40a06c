// The CPU reference renderer: rasterizes the same meshes as the GPU, with
// OpenGL's conventions (pixel centres, perspective-correct interpolation,
// near/far clipping, GL_LESS depth), and evaluates the lab's equations
// (lighting/lighting.hpp) per pixel, per vertex or per face exactly as the
// shaders do. The image tests compare the GPU against it; it needs no GL.
// One code path, rasterize(), walks the fragments: render_reference() keeps
// the last one per pixel as the image, the pixel probe (ui/probe.hpp) keeps
// the one at a single pixel with every intermediate value.
// Keep in sync with shaders/*.vert, *.geom, *.frag.
#pragma once

#include "scene/asset_cache.hpp"
#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace lightlab {

struct ReferenceImage {
    int width = 0, height = 0;
    // Rows top first, as the PNGs.
    std::vector<glm::vec3> color;          // clamped to [0, 1], not yet quantized
    std::vector<std::uint8_t> covered;     // a triangle covers the pixel centre
    std::vector<int> triangle;             // which (counting all parts of all objects); -1: none
    std::vector<std::uint8_t> ambiguous;   // a pixel centre within `edge_margin` of a triangle edge:
                                           // GPU and CPU may pick different triangles there
    Image to_image() const;                // round(c * 255), RGB
};

struct ReferenceOptions {
    int width = 64, height = 64;
    float edge_margin = 1.0f / 32.0f;  // pixels; llvmpipe snaps vertices to 1/256 px
    TextureCache* textures = nullptr;  // null: decode this call's textures afresh (scene/asset_cache.hpp)
    // Added to the xyz of worldIT's fourth column for every object: a
    // matrix that a normal with w = 0 ignores and one with w = 1 does not,
    // so the normal_w1 pitfall shows (the exercise checker, docs/exercise.md).
    glm::vec3 normal_matrix_column3{0.0f};
};

// A vertex after the vertex stage: clip position plus everything interpolated.
struct RasterVertex {
    glm::vec4 clip{0.0f};
    glm::vec3 position_world{0.0f};
    glm::vec3 normal{0.0f};   // world, as the vertex shader outputs it (not unit)
    glm::vec2 uv{0.0f};
    glm::vec3 gouraud{0.0f};  // Gouraud only: the vertex's lit (or false) colour
    glm::vec3 corner{0.0f};   // weights of the triangle's own three vertices; clipping mixes them
    glm::vec4 tangent{0.0f};  // world tangent, w the handedness (normal mapping)
};

// One fragment that passed the depth test: which triangle, where on it, and
// what the fragment stage made of it.
struct Fragment {
    int x = 0, y = 0;          // window pixel, GL convention: y from the bottom
    float depth = 1.0f;        // window z in [0, 1]
    std::size_t object = 0;    // index into scene.objects
    std::size_t part = 0;      // index into geometry[object].parts
    int triangle = 0;          // within the part
    int triangle_global = 0;   // counting all parts of all objects (ReferenceImage::triangle)
    std::array<RasterVertex, 3> corners;  // the triangle's vertices as the vertex stage left them
    glm::vec3 weights{0.0f};   // perspective-correct weights of `corners` at the pixel centre (sum 1)
    RasterVertex interpolated; // every attribute at the pixel centre, as the fragment shader sees it
    glm::vec3 face_normal{0.0f}, face_centre{0.0f};  // Flat only: the geometry stage's inputs to shade()
    glm::vec3 lit{0.0f};       // the mode's colour before the texture (or the false colour)
    glm::vec3 texel{1.0f};     // the texture's sample (white in the false-colour views)
    glm::vec3 color{0.0f};     // clamp(lit * texel, 0, 1), sRGB-encoded in that pipeline: the fragment's output
    bool translucent = false;  // blended over what is behind (drawn after every opaque part)
    float opacity = 1.0f;      // its alpha
};

// The pixels to rasterize: a rectangle, GL convention (y from the bottom),
// inclusive bounds; the default is the whole target.
struct PixelRegion {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // x1 or y1 < 0: up to width-1 / height-1
};

// The one rasterization code path. Calls `on_fragment` for every fragment
// inside `region` that passes the depth test (cleared to 1, GL_LESS), in draw
// order (scene/draw_order.hpp): for opaque surfaces the last call for a pixel
// is the fragment the pixel shows; translucent ones blend over it. Where
// `ambiguous` is given (width*height, top row first) it marks pixel centres
// within options.edge_margin of a triangle's edge.
// `geometry[i]` is build_geometry(scene, scene.objects[i]).
void rasterize(const Scene& scene, const std::vector<ObjectGeometry>& geometry, const ViewSettings& view,
               const ReferenceOptions& options, const PixelRegion& region,
               const std::function<void(const Fragment&)>& on_fragment,
               std::vector<std::uint8_t>* ambiguous = nullptr);

// The vertex stage's normal: world inverse transpose (or the pitfalls'
// `world`, w = 1) times the object-space normal, not normalized.
// Mirrors normal_to_world() in shaders/transform.glsl.
glm::vec3 normal_to_world(const glm::mat4& world, const glm::mat4& world_it, const glm::vec3& normal,
                          const Pitfalls& pitfalls);

// The inputs every evaluation of the equation shares for this scene and view.
LightingInputs lighting_inputs(const Scene& scene, const ViewSettings& view);

// `geometry[i]` is build_geometry(scene, scene.objects[i]).
ReferenceImage render_reference(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                const ViewSettings& view, const ReferenceOptions& options);


}  // namespace lightlab
