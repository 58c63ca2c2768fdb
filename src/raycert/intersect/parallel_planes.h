// ParallelPlanes (shapes/parallel_planes.h) in the fast, robust and certified tiers. t_i = −(n·P0 + d_i)/(n·p1); the first
// plane costs 5± 6* 1/, each further one 1± 1/ (n·P0 and n·p1 are shared).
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
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/parallel_planes.h"

namespace raycert {

namespace fast {

template <class T>
struct ParallelPlanesT {
  Vec3<T> n, unit_normal;
  std::vector<T> d;
};

template <class T>
[[nodiscard]] ParallelPlanesT<T> prepare(const ParallelPlanes& p) {
  ParallelPlanesT<T> s{Vec3<T>(p.normal), Vec3<T>(p.unit_normal), {}};
  for (double x : p.d) s.d.push_back(T(x));
  return s;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const ParallelPlanesT<T>& s, const RayT<T>& r, Query q,
                                               long* prim = nullptr) {
  const T den = dot(s.n, r.dir);
  if (den == T(0)) return std::nullopt;
  const T np0 = dot(s.n, r.origin);
  std::optional<HitT<T>> best;
  for (std::size_t i = 0; i < s.d.size(); ++i) {
    const T t = -(np0 + s.d[i]) / den;  // 1± 1/ per further plane
    if (!in_range(t, r.tmin, r.tmax)) continue;
    if (best && !(t < best->t)) continue;
    best = HitT<T>{};
    best->t = t;
    best->has = out::t;
    if (prim) *prim = long(i);
    if (q.mode == Mode::any) break;
  }
  if (best) {
    if (q.wants(out::point)) { best->point = r.origin + best->t * r.dir; best->has |= out::point; }
    if (q.wants(out::normal)) { best->normal = s.unit_normal; best->has |= out::normal; }
  }
  return best;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const ParallelPlanes& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const ParallelPlanes& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const ParallelPlanes& s, const Ray& r, Query q, long* prim = nullptr);
// On a transformed object's mapped ray.
[[nodiscard]] Filtered filter(const ParallelPlanes& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const ParallelPlanes& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
