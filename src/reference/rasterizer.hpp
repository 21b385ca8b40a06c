// The CPU reference renderer: rasterizes the same meshes as the GPU, with
// OpenGL's conventions (pixel centres, perspective-correct interpolation,
// near/far clipping, GL_LESS depth), and evaluates the lab's equations
// (lighting/lighting.hpp) per pixel, per vertex or per face exactly as the
// shaders do. The image tests compare the GPU against it; it needs no GL.
// Keep in sync with shaders/*.vert, *.geom, *.frag.
#pragma once

#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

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
};

// `geometry[i]` is build_geometry(scene, scene.objects[i]).
ReferenceImage render_reference(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                const ViewSettings& view, const ReferenceOptions& options);


}  // namespace lightlab
