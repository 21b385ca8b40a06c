// The pixel probe: which surface point a pixel shows and, with numbers, how
// the lab's equation coloured it. Pure C++ (no GL): the pixel is found by the
// CPU reference rasterizer's own code path (reference/rasterizer.hpp,
// rasterize()), so it is the triangle and point the GPU draws there, and the
// numbers come from lighting/lighting.hpp, the mirror of the shaders.
// See also ui/probe_panel.hpp (shows a ProbeResult) and
// gpu/overlay_renderer.hpp (draws its vectors as arrows).
#pragma once

#include "lighting/lighting.hpp"
#include "reference/rasterizer.hpp"
#include "scene/geometry.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace lightlab {

// One light's share at one evaluation: light_contribution()'s numbers.
struct ProbeLight {
    std::size_t index = 0;  // into scene.lights
    LightType type = LightType::Point;
    LightContribution terms;  // to_light, distance, attenuation, di, r or h, si, diffuse, specular
};

// One evaluation of the equation: where, with which n and e, and what it gave.
struct ProbeEvaluation {
    glm::vec3 position_world{0.0f};
    glm::vec3 normal{0.0f};   // n as the equation used it
    glm::vec3 to_eye{0.0f};   // e, surface -> camera
    glm::vec3 ambient{0.0f};  // La * Ka
    std::vector<ProbeLight> lights;  // the enabled lights, in scene order
    glm::vec3 lit{0.0f};      // ambient + sum of (diffuse + specular): shade(), before the texture
};

struct ProbeResult {
    int x = 0, y = 0;          // the pixel, y from the top (as images and mouse positions)
    bool near_edge = false;    // the pixel centre is within 1/32 px of a triangle edge: the
                               // GPU may show the neighbouring triangle there
    std::size_t object = 0;    // index into scene.objects
    std::size_t part = 0;      // index into geometry[object].parts
    int triangle = 0;          // within the part
    float depth = 1.0f;        // window z in [0, 1]
    ViewSettings view;         // what the numbers were computed for

    glm::vec3 position_world{0.0f};  // the surface point at the pixel centre
    glm::vec2 uv{0.0f};
    glm::vec3 weights{0.0f};   // perspective-correct barycentric weights of the triangle's vertices

    // The equation at each of the triangle's vertices, n = the vertex normal
    // the vertex stage outputs, normalized (unless the no-renormalize pitfall).
    // Only Gouraud colours with these; the others show them for comparison.
    std::array<ProbeEvaluation, 3> vertices;

    // The evaluation that coloured the pixel:
    // - Flat: at the triangle's centre with the face normal (cross product).
    // - Gouraud: the vertices' evaluations mixed with `weights`, every number
    //   and vector interpolated as the colour is (vectors not re-normalized).
    // - Phong: at position_world with the interpolated normal, re-normalized.
    ProbeEvaluation at_point;

    glm::vec3 lit{0.0f};    // the fragment's colour before the texture (or its false colour)
    glm::vec3 texel{1.0f};  // the texture's bilinear sample (white in the false-colour views)
    glm::vec3 color{0.0f};  // clamp(lit * texel, 0, 1): the CPU reference's pixel
    std::array<std::uint8_t, 3> color8{};  // round(color * 255), comparable with the GPU's pixel
};

// Probe pixel (x, y) (y from the top) of a width x height view of `scene`
// drawn with `view`; `geometry[i]` is build_geometry(scene, scene.objects[i]).
// Empty where the pixel shows the background or lies outside the view.
// `textures`: keep one across clicks (decoding the default scene's textures
// is most of a probe's time without it); clear it when a texture changes.
std::optional<ProbeResult> probe_pixel(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                       const ViewSettings& view, int width, int height, int x, int y,
                                       TextureCache* textures = nullptr);

}  // namespace lightlab
