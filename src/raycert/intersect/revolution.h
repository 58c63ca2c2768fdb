// Surface of revolution (shapes/revolution.h) in the fast, robust and certified tiers
// (SEED-NOTES §16). Every tier moves the ray's origin to its point nearest the origin first
// (t = t0 + t'), then per piece solves K*(s) = 0 for s ∈ [0, 1] (degree 6) and maps each
// root to t = t0 + (z(s) − z0)/z1, or, for a horizontal ray (z1 = 0), to the roots of
// b·t² + 2e·t + f − r(s)² = 0.
// fast: K*'s real roots by the polynomial solver on its double coefficients taken as exact.
// robust: K* with running error bounds (RunErr) and the certified solver; t's bound from
// s's bracket through |z'| (or, horizontally, the robust quadratic solver with r(s)²'s
// bound). A root within its bound of a joint (s = 0 or 1) is taken on the one piece whose
// range it is in.
// certified: K* in double-double, each simple root in (0, 1) (not within its enclosure of
// 0 or 1) narrowed by Newton's iteration and the mean-value bound, t = (z(S) − z0)/z1 on that
// enclosure S, rounded when decided; a horizontal ray, a cluster, a root near a joint or two
// t's the enclosures cannot order go to the exact tier. Shared with the torus:
// intersect/polynomial_surface.cpp.
#pragma once

#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/polynomial_along.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/revolution.h"

namespace raycert {

namespace fast {

template <class T>
struct RevolutionT {
  SurfaceOfRevolution s;
};

template <class T>
[[nodiscard]] RevolutionT<T> prepare(const SurfaceOfRevolution& s) {
  return {s};
}

[[nodiscard]] std::optional<Hit> intersect(const RevolutionT<double>& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const RevolutionT<double>& s, const Ray& r, Query q);

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const SurfaceOfRevolution& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const SurfaceOfRevolution& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const SurfaceOfRevolution& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const SurfaceOfRevolution& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const SurfaceOfRevolution& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
