// Triangle V0 V1 V2 as R(u,v) = V0 + u·(V1 − V0) + v·(V2 − V0), 0 ≤ u, v, u + v ≤ 1
// (SEED-NOTES §4). A surface; a ray through an edge or a vertex hits.
// fast: the seed's method, 14± 14* 3/ and 3 comparisons for a hit (plus the parallel
//   test and the two comparisons against tmin/tmax).
// robust: watertight classification (Woop, Benthin, Wald, JCGT 2(1), 2013) with exact
//   signs where the 2D edge functions are too close to zero to trust; t from the plane
//   through V0 with a running error bound, and a conservative check against tmin
//   (a hit needs t − bound ≥ tmin). A ray lying in the plane is a miss in robust.
// certified: double-double barycentric numerators with derived bounds; exact fallback.
#pragma once

#include <optional>

#include "raycert/intersect/fast_planar.h"
#include "raycert/intersect/verdict.h"

namespace raycert {

namespace fast {
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect_triangle(const PatchT<T>& s, const RayT<T>& r, Query q) {
  return intersect_patch<true>(s, r, q);
}
}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q);
}

namespace certified {
[[nodiscard]] Filtered filter(const Triangle& s, const Ray& r, Query q);
[[nodiscard]] Filtered filter(const Triangle& s, const BRay& r, Query q);  // a transformed object
}

}  // namespace raycert
