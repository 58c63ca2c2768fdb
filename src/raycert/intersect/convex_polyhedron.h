// ConvexPolyhedron (shapes/convex_polyhedron.h) in the fast, robust and certified tiers. Each half-space clips the ray's
// interval (intersect/clip.h); stop as soon as tin > tout.
// robust: t from compensated dot products with a bound (as the plane); no promise on
// classification. certified: double-double intervals for every t, exact fallback when an
// order, a comparison with tmin/tmax or a rounding is undecided. The robust and
// certified bodies, which parallel planes, the polyhedron and the box share, are
// intersect/polyhedral.cpp; the exact twin is exact/raycert/exact/polyhedral_exact.cpp.
#pragma once

#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/clip.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/convex_polyhedron.h"

namespace raycert {

namespace fast {

template <class T>
struct ConvexPolyhedronT {
  std::vector<Vec3<T>> n, unit_normal;
  std::vector<T> d;
};

template <class T>
[[nodiscard]] ConvexPolyhedronT<T> prepare(const ConvexPolyhedron& p) {
  ConvexPolyhedronT<T> s;
  for (std::size_t k = 0; k < p.planes.size(); ++k) {
    s.n.push_back(Vec3<T>(p.planes[k].n));
    s.d.push_back(T(p.planes[k].d));
    s.unit_normal.push_back(Vec3<T>(p.unit_normals[k]));
  }
  return s;
}

template <class T>
[[nodiscard]] std::optional<Clip<T>> clip(const ConvexPolyhedronT<T>& s, const RayT<T>& r) {
  Clip<T> c{r.tmin, r.tmax};
  for (std::size_t k = 0; k < s.n.size(); ++k) {
    const T den = dot(s.n[k], r.dir);
    const T num = dot(s.n[k], r.origin) + s.d[k];
    if (den == T(0)) {
      if (num > T(0)) return std::nullopt;  // parallel and outside this half-space
      if (num == T(0) && c.on_face < 0) c.on_face = long(k);  // in the face's plane
      continue;
    }
    const T t = -num / den;
    if (den < T(0)) {
      if (!(t < c.tin)) { c.tin = t; c.kin = long(k); }
    } else if (!(c.tout < t)) {
      c.tout = t;
      c.kout = long(k);
    }
    if (c.tout < c.tin) return std::nullopt;  // early exit
  }
  return c;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const ConvexPolyhedronT<T>& s, const RayT<T>& r, Query q,
                                               long* prim = nullptr) {
  const auto c = clip(s, r);
  if (!c) return std::nullopt;
  return solid_hit(*c, s.unit_normal, r, q, prim);
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const ConvexPolyhedron& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const ConvexPolyhedron& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const ConvexPolyhedron& s, const Ray& r, Query q, long* prim = nullptr);
// On a transformed object's mapped ray.
[[nodiscard]] Filtered filter(const ConvexPolyhedron& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const ConvexPolyhedron& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
