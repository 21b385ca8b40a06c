// Scene animation: objects that spin and lights that follow an object, posed
// at a time. Every renderer draws posed(scene, t); t = 0 for still images.
#pragma once

#include "scene/scene.hpp"

namespace lightlab {

// The object's world matrix at time t (its spin applied after its rotate).
glm::mat4 world_at(const Object& object, double t_seconds);

// A copy of `scene` at time t: spins folded into each object's rotation,
// following lights moved to world space.
Scene posed(const Scene& scene, double t_seconds);

// Whether anything in the scene moves (the window then redraws continuously).
bool is_animated(const Scene& scene);

}  // namespace lightlab
