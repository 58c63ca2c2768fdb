// One entry point for every tier and shape, and the scene-level queries.
// first: the nearest hit at or after tmin; ties at the same exact t go to the lower
// object index (certified and exact compare the exact t's when the rounded ones tie).
// any: the first object found that is hit. all: every object's crossing, sorted by t.
#pragma once

#include <optional>
#include <vector>

#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"

namespace raycert {

[[nodiscard]] std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier,
                                           certified::Stats* st = nullptr);

struct SceneHit {
  std::size_t object = 0;
  Hit hit;
};

[[nodiscard]] std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier,
                                                  certified::Stats* st = nullptr);

struct SceneEvent {
  std::size_t object = 0;
  Hit hit;
  const char* kind = "cross";  // surfaces: cross; a ray lying in the surface: touch
};

[[nodiscard]] std::vector<SceneEvent> trace_all(const Scene& s, const Ray& r, Query q, Tier tier,
                                                certified::Stats* st = nullptr);

}  // namespace raycert
