// Sphere (shapes/sphere.h) in the fast, robust and certified tiers (SEED-NOTES §12–13).
// fast: the algebraic solution (A = p1·p1, B = f·p1, C = f·f − R², f = P0 − centre, the
// half-b form) and the seed's geometric solution for a unit direction (chord midpoint
// t0 = v·p1, D² = v·v − t0², tD² = R² − D²). robust: the coefficients as compensated dot
// products with bounds, the shared solver of roots/quadratic.h and the perpendicular-
// distance discriminant of Haines, Günther and Akenine-Möller (Ray Tracing Gems, 2019,
// ch. 7): D = A·R² − |f × p1|². certified: the same in double-double with bounds. A
// solid: the first hit from inside is the exit. The robust and certified bodies, shared
// with the general quadric, are intersect/quadric.cpp; the exact twin is
// exact/raycert/exact/quadric_exact.cpp.
#pragma once

#include <cmath>
#include <optional>

#include "raycert/intersect/quadric.h"
#include "raycert/shapes/sphere.h"

namespace raycert {

namespace fast {

template <class T>
struct SphereT {
  Vec3<T> center;
  T radius, r2;
  Vec3<T> pole, equator, pole_x_equator;  // unit, for [u,v]
  bool geometric = false;                 // Sphere::method
};

template <class T>
[[nodiscard]] SphereT<T> prepare(const Sphere& s) {
  using std::sqrt;
  const Vec3<T> p(s.pole), e(s.equator);
  const Vec3<T> pu = (T(1) / sqrt(dot(p, p))) * p, eu = (T(1) / sqrt(dot(e, e))) * e;
  return {Vec3<T>(s.center), T(s.radius), T(s.radius) * T(s.radius), pu, eu, cross(pu, eu),
          s.method == SphereMethod::geometric};
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect_geometric(const SphereT<T>& s, const RayT<T>& r, Query q);

// [u,v] on the sphere from the unit normal N (SEED-NOTES §13): v = arccos(−N·P)/π,
// θ = arccos((E·N)/sin(πv))/(2π), u = θ if (P × E)·N > 0 else 1 − θ; u = 0 at the poles
// (sin(πv) = 0) and on the seam (θ = 0), as the exact tier defines it.
template <class T>
void sphere_uv(const SphereT<T>& s, const Vec3<T>& n, T& u, T& v) {
  using std::acos;
  using std::sin;
  const T pi = T(3.141592653589793238462643383279502884L);
  const T c = -dot(n, s.pole);
  const T pv = acos(c < T(-1) ? T(-1) : (c > T(1) ? T(1) : c));
  v = pv / pi;
  const T sv = sin(pv);
  if (!(c > T(-1) && c < T(1)) || !(sv > T(0))) {  // a pole (sin(π) is not 0 in floating point)
    u = T(0);
    return;
  }
  T x = dot(s.equator, n) / sv;
  x = x < T(-1) ? T(-1) : (x > T(1) ? T(1) : x);
  const T theta = acos(x) / (T(2) * pi);
  u = (dot(s.pole_x_equator, n) > T(0) || theta == T(0)) ? theta : T(1) - theta;
}

template <class T>
void sphere_outputs(const SphereT<T>& s, const RayT<T>& r, Query q, HitT<T>& h) {
  if (q.wants(out::point) || q.wants(out::normal) || q.wants(out::uv)) {
    h.point = r.origin + h.t * r.dir;
    if (q.wants(out::point)) h.has |= out::point;
  }
  if (q.wants(out::normal) || q.wants(out::uv)) {
    const Vec3<T> n = (T(1) / s.radius) * (h.point - s.center);
    if (q.wants(out::normal)) {
      h.normal = n;
      h.has |= out::normal;
    }
    if (q.wants(out::uv)) {
      sphere_uv(s, n, h.u, h.v);
      h.has |= out::uv;
    }
  }
}

// The algebraic solution, any direction; or, for a sphere whose method is geometric, the
// seed's geometric solution on the ray with its direction made unit (|p1| 2± 3* and a
// square root, p1/|p1| 3* 1/, and t/|p1| 1/ on a hit, beyond §12's count), so that t
// means the same as for the given ray.
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const SphereT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  if (s.geometric) {
    using std::sqrt;
    const T len = sqrt(dot(r.dir, r.dir));
    const T inv = T(1) / len;
    RayT<T> u = r;
    u.dir = inv * r.dir;
    u.tmin = r.tmin * len;
    u.tmax = r.tmax * len;
    auto h = intersect_geometric(s, u, Query{Mode::first, out::t});
    if (!h) return h;
    h->t = h->t / len;
    sphere_outputs(s, r, q, *h);
    return h;
  }
  const Vec3<T> f = r.origin - s.center;
  const T A = dot(r.dir, r.dir), B = dot(f, r.dir), C = dot(f, f) - s.r2;
  const T disc = B * B - A * C;
  if (disc < T(0)) return std::nullopt;
  using std::sqrt;
  const T sq = sqrt(disc);
  HitT<T> h;
  if (!first_root((-B - sq) / A, (-B + sq) / A, r, h.t)) return std::nullopt;
  h.has = out::t;
  sphere_outputs(s, r, q, h);
  return h;
}

[[nodiscard]] inline Crossings crossings(const SphereT<double>& s, const Ray& r, Query q) {
  Crossings x;
  x.solid = true;
  const Vec3d f = r.origin - s.center;
  const Vec3d p = f + r.tmin * r.dir;
  x.inside_at_tmin = dot(p, p) <= s.r2;
  const double A = dot(r.dir, r.dir), B = dot(f, r.dir), C = dot(f, f) - s.r2;
  const double disc = B * B - A * C;
  if (disc < 0) return x;
  const double sq = std::sqrt(disc);
  const double t[2] = {(-B - sq) / A, (-B + sq) / A};
  for (int k = 0; k < (disc == 0 ? 1 : 2); ++k) {
    if (!in_range(t[k], r.tmin, r.tmax)) continue;
    Hit h;
    h.t = t[k];
    h.has = out::t;
    sphere_outputs(s, r, q, h);
    x.events.push_back({h, disc == 0 ? EventKind::touch : (k == 0 ? EventKind::enter : EventKind::leave), -1});
  }
  return x;
}

// The seed's geometric solution; p1 must be a unit vector (DESIGN.md: a separate entry
// point). A miss costs 9± 7* and one comparison, a hit 2± and a square root more.
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect_geometric(const SphereT<T>& s, const RayT<T>& r, Query q) {
  const Vec3<T> v = s.center - r.origin;  // 3±
  const T t0 = dot(v, r.dir);             // 2± 3*
  const T d2 = dot(v, v) - t0 * t0;       // 3± 4*
  const T td2 = s.r2 - d2;                // 1±
  if (td2 < T(0)) return std::nullopt;    // 1 comparison
  using std::sqrt;
  const T td = sqrt(td2);
  HitT<T> h;
  if (!first_root(t0 - td, t0 + td, r, h.t)) return std::nullopt;  // 2±
  h.has = out::t;
  sphere_outputs(s, r, q, h);
  return h;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Sphere& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Sphere& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const Sphere& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Sphere& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const Sphere& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
