// Parallel planes, convex polyhedron and box in the fast, robust and certified tiers.
//
// Parallel planes n·X + d_i = 0 (SEED-NOTES §6): t_i = −(n·P0 + d_i)/(n·p1). The first
// plane costs 5± 6* 1/, each further one 1± 1/ (n·P0 and n·p1 are shared).
// Convex polyhedron ∩ {n_k·X + d_k ≤ 0} (§7): each half-space clips the ray's interval,
// starting at [tmin, tmax]: entering (n_k·p1 < 0) raises tin, leaving lowers tout; stop as
// soon as tin > tout. The first hit is the entry, or — from inside — the exit.
// Box: three slab pairs sharing 1/p1_i.
// robust: t from compensated dot products with a bound (as the plane); no promise on
// classification. certified: double-double intervals for every t, exact fallback when an
// order, a comparison with tmin/tmax or a rounding is undecided.
#pragma once

#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/polyhedral.h"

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

// The clipped interval [tin, tout] and the planes that set its ends (−1: tmin/tmax).
template <class T>
struct Clip {
  T tin, tout;
  long kin = -1, kout = -1;
  long on_face = -1;  // the ray lies in this face's plane: every point of [tin, tout] is on the boundary
};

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
[[nodiscard]] std::optional<HitT<T>> solid_hit(const Clip<T>& c, const std::vector<Vec3<T>>& unit_normal,
                                               const RayT<T>& r, Query q, long* prim) {
  long k = c.kin;
  T t = c.tin;
  bool in_face = false;
  if (c.on_face >= 0) {  // the ray lies in a face: the first point of the overlap
    k = c.on_face;
    in_face = true;
  } else if (k < 0) {  // origin inside: the first boundary point is the exit
    if (c.kout < 0) return std::nullopt;
    k = c.kout;
    t = c.tout;
  }
  HitT<T> h;
  h.t = t;
  h.degenerate = in_face;
  h.has = out::t;
  if (prim) *prim = k;
  if (q.wants(out::point)) { h.point = r.origin + t * r.dir; h.has |= out::point; }
  if (q.wants(out::normal)) { h.normal = unit_normal[std::size_t(k)]; h.has |= out::normal; }
  return h;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const ConvexPolyhedronT<T>& s, const RayT<T>& r, Query q,
                                               long* prim = nullptr) {
  const auto c = clip(s, r);
  if (!c) return std::nullopt;
  return solid_hit(*c, s.unit_normal, r, q, prim);
}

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

// Mode all for the solids: enter/leave (or one touch) and whether P(tmin) is inside.
template <class T>
[[nodiscard]] Crossings solid_crossings(const std::optional<Clip<T>>& c, const std::vector<Vec3<T>>& unit_normal,
                                        const RayT<T>& r, Query q) {
  Crossings x;
  x.solid = true;
  if (!c) return x;
  x.inside_at_tmin = c->kin < 0;
  auto add = [&](T t, long k, EventKind kind) {
    Event e;
    e.hit.t = double(t);
    e.hit.has = out::t;
    if (q.wants(out::point)) { e.hit.point = Vec3d(r.origin + t * r.dir); e.hit.has |= out::point; }
    if (q.wants(out::normal)) { e.hit.normal = Vec3d(unit_normal[std::size_t(k)]); e.hit.has |= out::normal; }
    e.kind = kind;
    e.prim = k;
    x.events.push_back(e);
  };
  if (c->on_face >= 0) {  // along a face: one touch at the first point of the overlap
    add(c->tin, c->on_face, EventKind::touch);
    return x;
  }
  if (c->kin >= 0 && c->kout >= 0 && !(c->tin < c->tout)) {
    add(c->tin, c->kin, EventKind::touch);
    return x;
  }
  if (c->kin >= 0) add(c->tin, c->kin, EventKind::enter);
  if (c->kout >= 0) add(c->tout, c->kout, EventKind::leave);
  return x;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const ParallelPlanes& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const ConvexPolyhedron& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Box& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const ParallelPlanes& s, const Ray& r, Query q);
[[nodiscard]] Crossings crossings(const ConvexPolyhedron& s, const Ray& r, Query q);
[[nodiscard]] Crossings crossings(const Box& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const ParallelPlanes& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const ConvexPolyhedron& s, const Ray& r, Query q, long* prim = nullptr);
// On a transformed object's mapped ray.
[[nodiscard]] Filtered filter(const ParallelPlanes& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const ConvexPolyhedron& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const ParallelPlanes& s, const Ray& r, Query q);
[[nodiscard]] FilteredCrossings filter_crossings(const ConvexPolyhedron& s, const Ray& r, Query q);
// A box is its six half-spaces.
[[nodiscard]] inline Filtered filter(const Box& s, const Ray& r, Query q, long* prim = nullptr) {
  return filter(s.planes, r, q, prim);
}
[[nodiscard]] inline Filtered filter(const Box& s, const BRay& r, Query q, long* prim = nullptr) {
  return filter(s.planes, r, q, prim);
}
[[nodiscard]] inline FilteredCrossings filter_crossings(const Box& s, const Ray& r, Query q) {
  return filter_crossings(s.planes, r, q);
}
}  // namespace certified

}  // namespace raycert
