// The exact tier in doubles: the public face of exact/raycert/exact/P_exact.cpp for a
// user who wants the reference answer of one shape (no GMP in sight). Every input double
// is the exact rational it denotes; every output is correctly rounded (nearest, ties to
// even). Conventions (DESIGN.md): closed shapes, a ray through an edge or vertex hits
// (boundary = true), a ray lying in the surface hits at the first t of the overlap
// (degenerate = true). Exact values themselves (rationals, quadratic-field numbers) are
// internal to exact/ (exact.h, not installed).
#pragma once

#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/registry.h"

namespace raycert::exact {

// intersect: mode first or any; `prim` receives, on a hit, the plane of a family, the
// face of a polyhedron or the triangle of a mesh (otherwise its value is unspecified).
// crossings: mode all, every event in order of exact t.
#define RAYCERT_EXACT_IN_DOUBLES(S)                                                                     \
  [[nodiscard]] std::optional<Hit> intersect(const S& s, const Ray& r, Query q, long* prim = nullptr); \
  [[nodiscard]] Crossings crossings(const S& s, const Ray& r, Query q);
RAYCERT_FOR_EACH_SHAPE(RAYCERT_EXACT_IN_DOUBLES)
#undef RAYCERT_EXACT_IN_DOUBLES

}  // namespace raycert::exact
