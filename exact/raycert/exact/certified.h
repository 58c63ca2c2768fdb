// The certified tier: the double-double filter of raycert::certified::filter decides
// almost every ray; what it cannot decide (hit or miss, an edge, t against tmin/tmax,
// which face or plane comes first, the rounding of t, of the point or of [u,v]) goes to
// the exact tier. The answer is the exact classification and the correctly rounded t.
// Stats counts the fallbacks.
#pragma once

#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/registry.h"

namespace raycert::certified {

struct Stats {
  long long rays = 0;
  long long fallbacks = 0;
};

// Every shape S has the same two entry points:
//   intersect: mode first or any; `prim` receives, on a hit, the plane of a family, the
//     face of a polyhedron or the triangle of a mesh (for a shape without primitives, or
//     on a miss, its value is unspecified: the scene-level raycert::intersect sets −1);
//   crossings: mode all, the filter's events, or exact's when one is undecided (counted).
// A shape's filter is raycert::certified::filter / filter_crossings in its header under
// src/raycert/intersect/; these are defined in its exact file, exact/raycert/exact/
// P_exact.cpp (most through the one generic body of certified_impl.h).
//
// The triangle mesh (mesh_exact.cpp): certified::intersect per triangle through the
// BVH with the conservative slab test. first: the least exact t, ties at the same exact t
// to the lower prim (rounded t's that tie are compared exactly). all: one event per
// distinct exact t, the lowest prim's hit, `cross` or `touch` by the exact rule of
// mesh_exact.cpp (a ray through a shared edge or vertex crosses once, or touches
// where it grazes), event for event exact's. Stats count rays; a ray falls back when a
// triangle test, a comparison of tied t's or the edge/vertex rule needed the exact tier.
#define RAYCERT_CERTIFIED_TIER(S)                                                                       \
  [[nodiscard]] std::optional<Hit> intersect(const S& s, const Ray& r, Query q, Stats* st = nullptr,    \
                                             long* prim = nullptr);                                     \
  [[nodiscard]] Crossings crossings(const S& s, const Ray& r, Query q, Stats* st = nullptr);
RAYCERT_FOR_EACH_SHAPE(RAYCERT_CERTIFIED_TIER)
#undef RAYCERT_CERTIFIED_TIER

}  // namespace raycert::certified
