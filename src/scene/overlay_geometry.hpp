// Coloured lines and triangles in world space: what the overlays are made
// of (ui/overlay.hpp builds them: normals, wireframe, lights, the probe's
// arrows) and what gpu/overlay_renderer.hpp draws. Plain data here, so the
// gpu layer needs nothing from ui.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace lightlab {

struct OverlayVertex {
    glm::vec3 position_world;
    glm::vec3 colour;
};

struct OverlayGeometry {
    std::vector<OverlayVertex> lines;      // pairs: GL_LINES
    std::vector<OverlayVertex> triangles;  // triples: GL_TRIANGLES (spheres, arrow heads)
};

}  // namespace lightlab
