// Which light casts shadows in a view, and the light's view-projection for
// its shadow map: pure maths, shared by the GPU renderer and the CPU
// reference (which traces shadow rays instead of reading a map).
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

namespace lightlab {

// The first enabled directional or spot light with cast_shadows, when the
// view has shadows on; -1 otherwise. One light per view keeps GLSL 3.30's
// sampler rules simple (samplers cannot be indexed by a loop variable).
int shadow_light_index(const Scene& scene, const ViewSettings& view);

// World -> light clip space. Directional: an orthographic box around the
// scene's bounding sphere, looking along the light; spot: a perspective
// frustum of the outer cone from the light's position.
glm::mat4 shadow_view_projection(const Light& light, const glm::vec3& scene_centre, float scene_radius);

// Clip space -> [0, 1]^3, the shadow map's texture coordinates and depth.
glm::mat4 shadow_texture_matrix(const glm::mat4& view_projection);

}  // namespace lightlab
