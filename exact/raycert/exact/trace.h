// One entry point for every tier and shape, and the scene-level queries (fast and robust
// are raycert::floating's, src/raycert/scene/trace.h; certified and exact are here).
// first: the nearest hit at or after tmin; ties at the same exact t go to the lower
// object index, then the lower prim (certified and exact compare the exact t's when the
// rounded ones tie). any: the first object found that is hit. all: every crossing of
// every object, sorted by t, and for each solid whether P(tmin) lies inside it.
#pragma once

#include <optional>
#include <vector>

#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"
#include "raycert/scene/trace.h"

namespace raycert {

// `prim`: the triangle of a mesh, the plane of a family, the face of a solid (else −1).
[[nodiscard]] std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier,
                                           certified::Stats* st = nullptr, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st = nullptr);

[[nodiscard]] std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier,
                                                  certified::Stats* st = nullptr);

[[nodiscard]] SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier,
                                    certified::Stats* st = nullptr);

}  // namespace raycert
