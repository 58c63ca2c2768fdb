// The fast tier's planar kernel, shared by parallelogram and triangle: the seed's
// method (SEED-NOTES §1–4), generic in the scalar T. Ray–plane t, the point, then [u,v]
// by the 2×2 system on the dominant projection, then the bounds on u, v.
// Per-shape data that may be precomputed (and is, in PatchT): the normal n = U × V,
// D = −n·V0, the projection axes and which projected coordinate gives v.
#pragma once

#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/triangle.h"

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

// Ray–plane t for n·X + d = 0 (nothing for a parallel ray, after 2± 3*), computed whether
// or not it lies in [tmin, tmax]: `ok` says so,
// and the patch tests it together with its bounds (one branch: a miss, behind the origin
// or beside the patch, costs what a hit costs, without the branch mispredicted on a mix).
template <class T>
[[nodiscard]] std::optional<T> plane_t_ranged(const Vec3<T>& n, const T& d, const RayT<T>& r, bool& ok) {
  const T den = dot(n, r.dir);
  if (den == T(0)) return std::nullopt;
  const T num = -(dot(n, r.origin) + d);
  const T t = num / den;
  ok = usual_range(r.tmin, r.tmax) ? nonnegative_quotient(num, den) : in_range(t, r.tmin, r.tmax);
  return t;
}

// The rest at the plane's t, on the projection (px, py) (seed §2): the 2×2 system for
// [u,v] from the projected offset of the point (dx, dy) and of the edges, by Cramer's rule
// u = (dx·e2y − dy·e2x)/det, v = (e1x·dy − e1y·dx)/det. The bounds on u and v are tested
// on the numerators against det before any division, so a miss divides nothing and a hit
// divides only when [u,v] is asked for. (The seed divides for u, then for v from u, then
// tests: 3/ in all; deferring costs one product more, v's numerator.) `point()` and
// `unit_normal()` give the point and the normal when asked for.
template <bool IsTriangle, class T, class Point, class UnitNormal>
[[nodiscard]] std::optional<HitT<T>> patch_at(const T& t, bool t_ok, const T& dx, const T& dy, const T& e1x,
                                              const T& e1y, const T& e2x, const T& e2y, Point&& point,
                                              UnitNormal&& unit_normal, Query q) {
  const T det = e1x * e2y - e2x * e1y;
  T un = dx * e2y - dy * e2x;  // u·det
  T vn = e1x * dy - e1y * dx;  // v·det
  T dp = det;
  if (det < T(0)) {  // the same for every ray of this patch: predictable
    un = -un;
    vn = -vn;
    dp = -dp;
  }
  // all the bounds at once, one branch (a set of misses that fail on different bounds
  // would otherwise pay a mispredicted branch for each)
  bool inside = t_ok & !(un < T(0)) & !(vn < T(0));
  if constexpr (IsTriangle) inside = inside & !(un + vn > dp);
  else inside = inside & !(un > dp) & !(vn > dp);
  if (!inside) return std::nullopt;
  HitT<T> h;
  h.t = t;
  h.has = out::t;
  if (q.wants(out::point)) { h.point = point(); h.has |= out::point; }
  if (q.wants(out::normal)) { h.normal = unit_normal(); h.has |= out::normal; }
  if (q.wants(out::uv)) { h.u = un / dp; h.v = vn / dp; h.has |= out::uv; }
  return h;
}

template <bool IsTriangle, class T>
[[nodiscard]] std::optional<HitT<T>> intersect_patch(const PatchT<T>& s, const RayT<T>& r, Query q) {
  bool ok = false;
  const std::optional<T> t = plane_t_ranged(s.n, s.d, r, ok);
  if (!t) return std::nullopt;
  // The point, then [u,v] on the projection (seed §2).
  const Vec3<T> p = r.origin + *t * r.dir;
  const int px = s.px, py = s.py;
  return patch_at<IsTriangle>(*t, ok, p[px] - s.v0[px], p[py] - s.v0[py], s.e1[px], s.e1[py], s.e2[px], s.e2[py],
                              [&] { return p; }, [&] { return s.unit_normal; }, q);
}

}  // namespace raycert::fast
