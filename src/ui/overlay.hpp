// What the overlays draw over a rendered view, as plain line and triangle
// lists in world space: vertex and face normals, a wireframe, the lights
// (point lights as small spheres, directional lights as arrows) and the
// probe's vectors as arrows. Pure C++; gpu/overlay_renderer.hpp uploads and
// draws the lists depth-tested against the scene, and ui/overlay_panel.hpp
// edits the settings.
#pragma once

#include "scene/geometry.hpp"
#include "scene/overlay_geometry.hpp"
#include "scene/scene.hpp"
#include "ui/probe.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace lightlab {

struct OverlaySettings {
    bool vertex_normals = false;  // each vertex's normal as the vertex stage outputs it (pitfalls too)
    bool face_normals = false;    // each triangle's cross-product normal, from its centre
    float normal_length = 0.15f;  // world units
    bool wireframe = false;       // every triangle's edges
    bool lights = true;           // point lights as spheres, directional lights as arrows
    float light_radius = 0.08f;   // the point lights' spheres, world units
    float light_arrow_length = 1.0f;  // directional lights' arrows, world units
    bool probe_arrows = true;     // n, e, and per light toLight and r (or h), at the probed point
    float arrow_length = 0.5f;    // the probe's unit vectors drawn this long, world units

    glm::vec3 vertex_normal_colour{0.2f, 0.85f, 1.0f};
    glm::vec3 face_normal_colour{1.0f, 0.55f, 0.1f};
    glm::vec3 wireframe_colour{0.05f, 0.05f, 0.05f};
};

// The probe arrows' colours (the probe panel's legend uses them too).
inline constexpr glm::vec3 kArrowNormal{1.0f, 1.0f, 0.0f};   // n: yellow
inline constexpr glm::vec3 kArrowToEye{0.0f, 1.0f, 1.0f};    // e: cyan
inline constexpr glm::vec3 kArrowToLight{1.0f, 0.5f, 0.0f};  // toLight: orange
inline constexpr glm::vec3 kArrowMirror{1.0f, 0.0f, 1.0f};   // r or h: magenta

// Build the lists for `scene` (geometry[i] = build_geometry(scene, scene.objects[i])).
// Arrows are a line and a cone head. The probe's arrows start where its
// equation was evaluated (ProbeResult::at_point: the triangle's centre for
// flat shading, the probed point otherwise); a directional light's arrow
// points along its direction and ends `light_arrow_length` short of the
// camera's target.
OverlayGeometry build_overlay(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                              const ViewSettings& view, const OverlaySettings& settings,
                              const std::optional<ProbeResult>& probe);

// One arrow from `from` along `to - from`: a line and a cone head of 8
// triangles, 1/5 of the length (appended to `out`).
void add_arrow(OverlayGeometry& out, const glm::vec3& from, const glm::vec3& to, const glm::vec3& colour);

}  // namespace lightlab
