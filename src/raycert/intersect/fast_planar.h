// The fast tier's planar kernel, shared by parallelogram and triangle: the seed's
// method (SEED-NOTES §1–4), generic in the scalar T. Ray–plane t, the point, then [u,v]
// by the 2×2 system on the dominant projection, then the bounds on u, v.
// Per-shape data that may be precomputed (and is, in PatchT): the normal n = U × V,
// D = −n·V0, the projection axes and which projected coordinate gives v.
#pragma once

#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/shapes/planar.h"

namespace raycert::fast {

template <class T>
struct PatchT {
  Vec3<T> v0, e1, e2, n, unit_normal;
  T d{};
  int px = 0, py = 1;
  bool v_on_x = true;
};

template <class T>
[[nodiscard]] PatchT<T> prepare(const PlanarPatch& s) {
  using std::abs;
  return {Vec3<T>(s.v0), Vec3<T>(s.e1), Vec3<T>(s.e2), Vec3<T>(s.n), Vec3<T>(s.unit_normal),
          T(s.d),        s.proj_x,       s.proj_y,       s.solve_v_on_x};
}

template <class T>
[[nodiscard]] RayT<T> convert(const Ray& r) {
  return {Vec3<T>(r.origin), Vec3<T>(r.dir), T(r.tmin), T(r.tmax)};
}

template <bool IsTriangle, class T>
[[nodiscard]] std::optional<HitT<T>> intersect_patch(const PatchT<T>& s, const RayT<T>& r, Query q) {
  // Ray–plane: a ray parallel to the plane is rejected after 2± 3*.
  const T den = dot(s.n, r.dir);
  if (den == T(0)) return std::nullopt;
  const T t = -(dot(s.n, r.origin) + s.d) / den;
  if (!in_range(t, r.tmin, r.tmax)) return std::nullopt;
  // The point, then [u,v] on the projection (seed §2).
  const Vec3<T> p = r.origin + t * r.dir;
  const T dx = p[s.px] - s.v0[s.px];
  const T dy = p[s.py] - s.v0[s.py];
  const T det = s.e1[s.px] * s.e2[s.py] - s.e2[s.px] * s.e1[s.py];
  const T u = (dx * s.e2[s.py] - dy * s.e2[s.px]) / det;
  if (u < T(0)) return std::nullopt;
  if constexpr (!IsTriangle)
    if (u > T(1)) return std::nullopt;
  const T v = s.v_on_x ? (dx - u * s.e1[s.px]) / s.e2[s.px] : (dy - u * s.e1[s.py]) / s.e2[s.py];
  if (v < T(0)) return std::nullopt;
  if constexpr (IsTriangle) {
    if (u + v > T(1)) return std::nullopt;
  } else {
    if (v > T(1)) return std::nullopt;
  }
  HitT<T> h;
  h.t = t;
  h.has = out::t;
  if (q.wants(out::point)) { h.point = p; h.has |= out::point; }
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (q.wants(out::uv)) { h.u = u; h.v = v; h.has |= out::uv; }
  return h;
}

}  // namespace raycert::fast
