// Box (shapes/box.h) in the fast, robust and certified tiers. Three slab pairs sharing 1/p1_i (fast); the
// other tiers take it as its six half-spaces (intersect/convex_polyhedron.h).
// robust: t of each face with a bound: −(±P0_i + d)/(±p1_i), two roundings (polyhedral.cpp,
// half_space_t); no promise on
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
#include "raycert/intersect/convex_polyhedron.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/box.h"

namespace raycert {

namespace fast {

template <class T>
struct BoxT {
  Vec3<T> min, max;
  std::vector<Vec3<T>> unit_normal;  // faces in the order of box_planes: +x, −x, +y, −y, +z, −z
};

template <class T>
[[nodiscard]] BoxT<T> prepare(const Box& b) {
  BoxT<T> s{Vec3<T>(b.min), Vec3<T>(b.max), {}};
  for (int i = 0; i < 3; ++i)
    for (int sg : {1, -1}) {
      Vec3<T> n{T(0), T(0), T(0)};
      n[i] = T(sg);
      s.unit_normal.push_back(n);
    }
  return s;
}

template <class T>
[[nodiscard]] std::optional<Clip<T>> clip(const BoxT<T>& s, const RayT<T>& r) {
  Clip<T> c{r.tmin, r.tmax};
  for (int i = 0; i < 3; ++i) {
    if (r.dir[i] == T(0)) {
      if (r.origin[i] < s.min[i] || s.max[i] < r.origin[i]) return std::nullopt;
      if (c.on_face < 0 && r.origin[i] == s.max[i]) c.on_face = 2 * i;  // in a face's plane
      else if (c.on_face < 0 && r.origin[i] == s.min[i]) c.on_face = 2 * i + 1;
      continue;
    }
    const T inv = T(1) / r.dir[i];  // shared by the pair
    T t0 = (s.min[i] - r.origin[i]) * inv, t1 = (s.max[i] - r.origin[i]) * inv;
    long k0 = 2 * i + 1, k1 = 2 * i;  // the −x_i face at min, the +x_i face at max
    if (inv < T(0)) {
      std::swap(t0, t1);
      std::swap(k0, k1);
    }
    if (!(t0 < c.tin)) { c.tin = t0; c.kin = k0; }
    if (!(c.tout < t1)) { c.tout = t1; c.kout = k1; }
    if (c.tout < c.tin) return std::nullopt;
  }
  return c;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const BoxT<T>& s, const RayT<T>& r, Query q, long* prim = nullptr) {
  const auto c = clip(s, r);
  if (!c) return std::nullopt;
  return solid_hit(*c, s.unit_normal, r, q, prim);
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Box& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Box& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
// A box is its six half-spaces; on a plain ray a cheap stage in double decides most rays
// first (polyhedral.cpp, box_quick).
[[nodiscard]] Filtered filter(const Box& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] inline Filtered filter(const Box& s, const BRay& r, Query q, long* prim = nullptr) {
  return filter(s.planes, r, q, prim);
}
[[nodiscard]] inline FilteredCrossings filter_crossings(const Box& s, const Ray& r, Query q) {
  return filter_crossings(s.planes, r, q);
}
}  // namespace certified

}  // namespace raycert
