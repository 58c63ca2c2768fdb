// Plane n·X + d = 0, two-sided (SEED-NOTES §1), and the inverse mapping to the plane's
// [u,v] for the frame X = origin + u·U + v·V (§2).
//   t = −(n·P0 + d) / (n·p1)
// fast: a parallel ray is rejected with 2± 3*; a hit costs 5± 6* 1/; the point 3± 3*;
// [u,v] 5± 5* 2/ (2×2 system on the projection where U × V is largest).
// robust: the same formula with a running error bound (docs/guarantees.md).
// certified: double-double with a derived bound; falls back to exact when undecided.
// A ray lying in the plane hits at tmin, flagged degenerate (robust, certified, exact).
#pragma once

#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"
#include "raycert/intersect/fast_planar.h"
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/triangle.h"

namespace raycert {

namespace fast {

template <class T>
struct PlaneT {
  Vec3<T> n, unit_normal;
  T d{};
  bool has_frame = false;
  Vec3<T> fo, fu, fv;  // frame origin, U, V
  int px = 0, py = 1;
  bool v_on_x = true;
};

template <class T>
[[nodiscard]] PlaneT<T> prepare(const Plane& p) {
  PlaneT<T> s;
  s.n = Vec3<T>(p.normal);
  s.unit_normal = Vec3<T>(p.unit_normal);
  s.d = T(p.d);
  if (p.frame) {
    s.has_frame = true;
    s.fo = Vec3<T>(p.frame->origin);
    s.fu = Vec3<T>(p.frame->u);
    s.fv = Vec3<T>(p.frame->v);
  }
  s.px = p.proj_x;
  s.py = p.proj_y;
  s.v_on_x = p.solve_v_on_x;
  return s;
}

// Inverse mapping in a plane (seed §2): 5± 5* 2/.
template <class T>
void plane_uv(const PlaneT<T>& s, const Vec3<T>& p, T& u, T& v) {
  const T dx = p[s.px] - s.fo[s.px];
  const T dy = p[s.py] - s.fo[s.py];
  const T det = s.fu[s.px] * s.fv[s.py] - s.fv[s.px] * s.fu[s.py];
  u = (dx * s.fv[s.py] - dy * s.fv[s.px]) / det;
  v = s.v_on_x ? (dx - u * s.fu[s.px]) / s.fv[s.px] : (dy - u * s.fu[s.py]) / s.fv[s.py];
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const PlaneT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  const T den = dot(s.n, r.dir);
  if (den == T(0)) return std::nullopt;  // parallel: 2± 3*
  const T num = -(dot(s.n, r.origin) + s.d);
  T t;
  if (usual_range(r.tmin, r.tmax)) {
    // seed §1, the division deferred: a plane behind the origin costs 5± 6* and no division
    if (!nonnegative_quotient(num, den)) return std::nullopt;
    t = num / den;
  } else {
    t = num / den;
    if (!in_range(t, r.tmin, r.tmax)) return std::nullopt;
  }
  HitT<T> h;
  h.t = t;
  h.has = out::t;
  if (q.wants(out::point) || (q.wants(out::uv) && s.has_frame)) {
    h.point = r.origin + t * r.dir;
    h.has |= out::point;
  }
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (q.wants(out::uv) && s.has_frame) { plane_uv(s, h.point, h.u, h.v); h.has |= out::uv; }
  return h;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q, long* prim = nullptr);
// mode all: the one crossing, if any
[[nodiscard]] inline Crossings crossings(const Plane& s, const Ray& r, Query q) {
  return single_crossing(intersect(s, r, Query{Mode::first, q.outputs | out::t}));
}
}

namespace certified {
[[nodiscard]] Filtered filter(const Plane& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Plane& s, const BRay& r, Query q, long* prim = nullptr);  // a transformed object
}

}  // namespace raycert
