// ConvexPolyhedron (shapes/convex_polyhedron.h) in the fast, robust and certified tiers. Each half-space clips the ray's
// interval (intersect/clip.h); stop as soon as tin > tout.
// robust: t from compensated dot products with a bound (as the plane); no promise on
// classification. certified: double-double intervals for every t, exact fallback when an
// order, a comparison with tmin/tmax or a rounding is undecided. The robust and
// certified bodies, which parallel planes, the polyhedron and the box share, are
// intersect/polyhedral.cpp; the exact twin is exact/raycert/exact/polyhedral_exact.cpp.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/clip.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/convex_polyhedron.h"

namespace raycert {

namespace fast {

// Half-spaces in groups: a face alone, or a pair of parallel faces whose normals are exact
// negatives (n_m = −n_k, as a slab is written) sharing n·p1 and n·P0 and one division
// (SEED-NOTES §7: "parallel face pairs share work, a box is 3 pairs").
template <class T>
struct ConvexPolyhedronT {
  std::vector<Vec3<T>> n, unit_normal;
  std::vector<T> d;
  std::vector<std::array<long, 2>> groups;  // {k, m}: the pair k, m, or {k, −1}: k alone
};

template <class T>
[[nodiscard]] ConvexPolyhedronT<T> prepare(const ConvexPolyhedron& p) {
  ConvexPolyhedronT<T> s;
  for (std::size_t k = 0; k < p.planes.size(); ++k) {
    s.n.push_back(Vec3<T>(p.planes[k].n));
    s.d.push_back(T(p.planes[k].d));
    s.unit_normal.push_back(Vec3<T>(p.unit_normals[k]));
  }
  std::vector<char> used(p.planes.size(), 0);
  for (std::size_t k = 0; k < p.planes.size(); ++k) {
    if (used[k]) continue;
    used[k] = 1;
    long mate = -1;
    for (std::size_t m = k + 1; m < p.planes.size() && mate < 0; ++m)
      if (!used[m] && p.planes[m].n.x == -p.planes[k].n.x && p.planes[m].n.y == -p.planes[k].n.y &&
          p.planes[m].n.z == -p.planes[k].n.z) {
        mate = long(m);
        used[m] = 1;
      }
    s.groups.push_back({long(k), mate});
  }
  return s;
}

// One face's t on the ray clips [tin, tout]: entering when den < 0.
template <class T>
void clip_face(Clip<T>& c, long k, const T& t, bool entering) {
  if (entering) {
    if (!(t < c.tin)) { c.tin = t; c.kin = k; }
  } else if (!(c.tout < t)) {
    c.tout = t;
    c.kout = k;
  }
}

// A face alone costs 5± 6* 1/ (seed §1); a pair 6± 8* 1/ for both: den = n·p1, num = n·P0,
// 1/den, t_k = −(num + d_k)/den, t_m = (d_m − num)/den.
template <class T>
[[nodiscard]] std::optional<Clip<T>> clip(const ConvexPolyhedronT<T>& s, const RayT<T>& r) {
  Clip<T> c{r.tmin, r.tmax};
  for (const auto& [k, m] : s.groups) {
    const T den = dot(s.n[std::size_t(k)], r.dir);
    const T np = dot(s.n[std::size_t(k)], r.origin);
    if (m < 0) {
      const T num = np + s.d[std::size_t(k)];
      if (den == T(0)) {
        if (num > T(0)) return std::nullopt;  // parallel and outside this half-space
        if (num == T(0) && c.on_face < 0) c.on_face = k;  // in the face's plane
        continue;
      }
      clip_face(c, k, T(-num / den), den < T(0));
    } else {
      const T num_k = np + s.d[std::size_t(k)], num_m = s.d[std::size_t(m)] - np;  // n_m·P0 + d_m = d_m − np
      if (den == T(0)) {
        if (num_k > T(0) || num_m > T(0)) return std::nullopt;
        if (num_k == T(0) && c.on_face < 0) c.on_face = k;
        if (num_m == T(0) && c.on_face < 0) c.on_face = m;
        continue;
      }
      const T inv = T(1) / den;
      // face m's den is −den: it enters where face k leaves
      const bool k_enters = den < T(0);
      clip_face(c, k, T(-(num_k * inv)), k_enters);
      clip_face(c, m, T(num_m * inv), !k_enters);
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
