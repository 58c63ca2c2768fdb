// A BVH over a scene's objects (the mesh's BVH, accel/bvh.h, built over the objects' world
// bounds, scene/bounds.h): a ray asks only the objects whose box it may meet, nearest box
// first, and stops when no box left can hold a hit before the best one. The box test is the
// conservative one in every tier, so no object a ray meets in exact arithmetic is skipped.
// Objects without bounds (planes, quadrics, …) are asked on every ray.
#pragma once

#include <cstdint>
#include <vector>

#include "raycert/accel/bvh.h"
#include "raycert/scene/shape.h"

namespace raycert {

struct SceneIndex {
  Bvh bvh;                               // over the bounded objects
  std::vector<std::uint32_t> bounded;    // bvh primitive k is object bounded[k]
  std::vector<std::uint32_t> unbounded;  // asked on every ray
};

inline constexpr std::size_t scene_index_min_objects = 8;

// Builds s.index over s.objects (replacing any); a scene of fewer than two bounded objects
// gets none.
void index_scene(Scene& s);

}  // namespace raycert
