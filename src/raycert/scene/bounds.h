// An object's world-space bounding box, for the scene's BVH (scene/scene_bvh.h): every point
// of the object, as exact arithmetic has it, lies in the box (each bound rounded outward).
// Unbounded objects (planes, families of planes, convex polyhedra, quadrics, algebraic
// surfaces, cylinders and cones without both caps) have none.
#pragma once

#include <optional>

#include "raycert/accel/bvh.h"
#include "raycert/scene/shape.h"

namespace raycert {

[[nodiscard]] std::optional<Aabb> world_bounds(const Object& o);
// A CSG node's: a union's children's hull, an intersection's overlap, a difference's first
// child's.
[[nodiscard]] std::optional<Aabb> csg_bounds(const Csg& c);

}  // namespace raycert
