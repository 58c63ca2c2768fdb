// Quadric and sphere in the fast and robust tiers (SEED-NOTES §10–12).
//
// fast, general quadric: a2 = p1ᵀQp1, a1 = 2·p1ᵀQP0, a0 = P0ᵀQP0 (p1 with w = 0, P0 with
// w = 1), the textbook roots (−a1 ± √(a1² − 4a2a0))/(2a2); the first root in [tmin, tmax].
// fast, sphere: the algebraic solution (the same with A = p1·p1, B = f·p1, C = f·f − R²,
// f = P0 − centre, half-b form) and the seed's geometric solution for a unit direction
// (chord midpoint t0 = v·p1, D² = v·v − t0², tD² = R² − D²).
// robust: the coefficients as compensated dot products with error bounds, the shared
// solver of roots/quadratic.h (Kahan discriminant, cancellation-free roots, scaling),
// and for the sphere the perpendicular-distance discriminant of Haines, Günther and
// Akenine-Möller (Ray Tracing Gems, 2019, ch. 7): D = A·R² − |f × p1|².
// A sphere is a solid (the first hit from inside is the exit); a general quadric is a
// surface. Normals: the unit gradient (not flipped towards the ray).
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/capped_sets.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/quadric.h"

namespace raycert {

namespace fast {

template <class T>
struct QuadricT {
  T q[4][4];
};

template <class T>
[[nodiscard]] QuadricT<T> prepare(const Quadric& s) {
  QuadricT<T> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.q[i][j] = T(s.at(i, j));
  return p;
}

template <class T>
struct SphereT {
  Vec3<T> center;
  T radius, r2;
  Vec3<T> pole, equator, pole_x_equator;  // unit, for [u,v]
};

template <class T>
[[nodiscard]] SphereT<T> prepare(const Sphere& s) {
  using std::sqrt;
  const Vec3<T> p(s.pole), e(s.equator);
  const Vec3<T> pu = (T(1) / sqrt(dot(p, p))) * p, eu = (T(1) / sqrt(dot(e, e))) * e;
  return {Vec3<T>(s.center), T(s.radius), T(s.radius) * T(s.radius), pu, eu, cross(pu, eu)};
}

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

// The first of the two roots r0 ≤ r1 (or the double root) in [tmin, tmax].
template <class T>
[[nodiscard]] bool first_root(T r0, T r1, const RayT<T>& r, T& t) {
  if (in_range(r0, r.tmin, r.tmax)) {
    t = r0;
    return true;
  }
  if (in_range(r1, r.tmin, r.tmax)) {
    t = r1;
    return true;
  }
  return false;
}

// The real roots along the ray, increasing; n = 1 for the linear case (a2 = 0) or a
// double root (`touch`).
template <class T>
int quadric_roots(const QuadricT<T>& s, const RayT<T>& r, T (&t)[2], bool& touch) {
  const T o[4] = {r.origin.x, r.origin.y, r.origin.z, T(1)};
  const T d[3] = {r.dir.x, r.dir.y, r.dir.z};
  T a2 = T(0), a1 = T(0), a0 = T(0);
  for (int i = 0; i < 3; ++i) {
    T qd = T(0), qo = T(0);
    for (int j = 0; j < 3; ++j) qd = qd + s.q[i][j] * d[j];
    for (int j = 0; j < 4; ++j) qo = qo + s.q[i][j] * o[j];
    a2 = a2 + d[i] * qd;
    a1 = a1 + d[i] * qo;
  }
  for (int i = 0; i < 4; ++i) {
    T qo = T(0);
    for (int j = 0; j < 4; ++j) qo = qo + s.q[i][j] * o[j];
    a0 = a0 + o[i] * qo;
  }
  a1 = T(2) * a1;
  touch = false;
  if (a2 == T(0)) {
    if (a1 == T(0)) return 0;
    t[0] = -a0 / a1;
    return 1;
  }
  const T disc = a1 * a1 - T(4) * a2 * a0;
  if (disc < T(0)) return 0;
  using std::sqrt;
  const T sq = sqrt(disc);
  T r0 = (-a1 - sq) / (T(2) * a2), r1 = (-a1 + sq) / (T(2) * a2);
  if (r1 < r0) std::swap(r0, r1);
  t[0] = r0;
  t[1] = r1;
  touch = disc == T(0);
  return touch ? 1 : 2;
}

template <class T>
void quadric_outputs(const QuadricT<T>& s, const RayT<T>& r, Query q, HitT<T>& h) {
  if (q.wants(out::point) || q.wants(out::normal)) {
    h.point = r.origin + h.t * r.dir;
    if (q.wants(out::point)) h.has |= out::point;
  }
  if (q.wants(out::normal)) {
    const T x[4] = {h.point.x, h.point.y, h.point.z, T(1)};
    Vec3<T> g;
    for (int i = 0; i < 3; ++i) {
      T v = T(0);
      for (int j = 0; j < 4; ++j) v = v + s.q[i][j] * x[j];
      g[i] = v;
    }
    using std::sqrt;
    h.normal = (T(1) / sqrt(dot(g, g))) * g;
    h.has |= out::normal;
  }
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const QuadricT<T>& s, const RayT<T>& r, Query q) {
  T t[2];
  bool touch;
  const int n = quadric_roots(s, r, t, touch);
  HitT<T> h;
  if (n == 0 || !first_root(t[0], n == 2 ? t[1] : t[0], r, h.t)) return std::nullopt;
  h.has = out::t;
  quadric_outputs(s, r, q, h);
  return h;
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

// The algebraic solution, any direction.
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const SphereT<T>& s, const RayT<T>& r, Query q) {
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

// Mode all (double): both roots of the quadric (cross, a double root a touch); the
// sphere's enter and leave, and whether P(tmin) is inside.
[[nodiscard]] inline Crossings crossings(const QuadricT<double>& s, const Ray& r, Query q) {
  Crossings x;
  double t[2];
  bool touch;
  const int n = quadric_roots(s, r, t, touch);
  for (int k = 0; k < n; ++k) {
    if (!in_range(t[k], r.tmin, r.tmax)) continue;
    Hit h;
    h.t = t[k];
    h.has = out::t;
    quadric_outputs(s, r, q, h);
    x.events.push_back({h, touch ? EventKind::touch : EventKind::cross, -1});
  }
  return x;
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

// --- cylinder and cone (SEED-NOTES §14), solids cut to zmin ≤ z ≤ zmax --------------
// The side's coefficients A·t² + 2B·t + C (cylinder A = x1² + y1², B = x0x1 + y0y1,
// C = x0² + y0² − 1; the cone subtracts z1², z0z1, z0²), the textbook roots; the caps'
// t = (zc − z0)/z1; the sets combined by capped_sets.h. Normals: the side's (x, y, 0) or
// (x, y, −z), a cap's (0, 0, ±1), the apex (0, 0, −1) if zmax > 0 else (0, 0, 1).
template <class T>
struct CylinderT {
  T zmin, zmax;
};
template <class T>
struct ConeT {
  T zmin, zmax;
};
template <class T>
[[nodiscard]] CylinderT<T> prepare(const Cylinder& s) {
  return {T(s.zmin), T(s.zmax)};
}
template <class T>
[[nodiscard]] ConeT<T> prepare(const Cone& s) {
  return {T(s.zmin), T(s.zmax)};
}

template <class T>
struct CappedKernel {
  using N = T;
  [[nodiscard]] std::optional<int> cmp(const T& a, const T& b) const { return a < b ? -1 : (a > b ? 1 : 0); }
  void widen(T&, const T&) const {}
};

// The side's set from A, B, C by plain comparisons (fast; robust uses its own).
template <class T>
[[nodiscard]] detail::SideSet<T> side_set_from(T A, T B, T C) {
  using S = detail::SideSet<T>;
  S s;
  if (A == T(0)) {
    if (B == T(0)) s.kind = C < T(0) ? S::all : (C > T(0) ? S::none : S::on_surface);
    else {
      s.kind = B > T(0) ? S::below : S::above;
      s.r0 = -C / (T(2) * B);
    }
    return s;
  }
  const T D = B * B - A * C;
  if (D < T(0)) {
    s.kind = A > T(0) ? S::none : S::all;
    return s;
  }
  using std::sqrt;
  const T sq = sqrt(D);
  T r0 = (-B - sq) / A, r1 = (-B + sq) / A;
  if (r1 < r0) std::swap(r0, r1);
  s.r0 = r0;
  s.r1 = r1;
  if (A > T(0)) s.kind = D == T(0) ? S::point : S::between;
  else {
    s.kind = S::outside;
    s.double_root = D == T(0);
  }
  return s;
}

// The side's A, B, C along the ray (SEED-NOTES §14).
template <class T, bool cone>
void side_coefficients(const RayT<T>& r, T& A, T& B, T& C) {
  const Vec3<T>& o = r.origin;
  const Vec3<T>& d = r.dir;
  A = d.x * d.x + d.y * d.y;
  B = o.x * d.x + o.y * d.y;
  C = o.x * o.x + o.y * o.y;
  if constexpr (cone) {
    A = A - d.z * d.z;
    B = B - o.z * d.z;
    C = C - o.z * o.z;
  } else {
    C = C - T(1);
  }
}

template <class T, bool cone>
[[nodiscard]] detail::SideSet<T> side_set(const RayT<T>& r) {
  T A, B, C;
  side_coefficients<T, cone>(r, A, B, C);
  return side_set_from(A, B, C);
}

template <class T>
[[nodiscard]] detail::SlabSet<T> slab_set(T zmin, T zmax, T z0, T z1) {
  using Z = detail::SlabSet<T>;
  using std::isinf;
  Z z;
  const bool has_lo = !isinf(zmin), has_hi = !isinf(zmax);
  if (z1 == T(0)) {
    if (has_lo && z0 == zmin) z.kind = Z::in_lo;
    else if (has_hi && z0 == zmax) z.kind = Z::in_hi;
    else z.kind = (z0 > zmin && z0 < zmax) ? Z::all : Z::none;
    return z;
  }
  std::optional<T> tlo, thi;
  if (has_lo) tlo = (zmin - z0) / z1;
  if (has_hi) thi = (zmax - z0) / z1;
  detail::order_caps(z, tlo, thi, z1 > T(0));
  return z;
}

// The normal and [u,v] at the point p on surface `surf` (u = atan2(y, x)/2π in [0, 1),
// 0 on the axis; v = (z − zmin)/(zmax − zmin) on a capped side, z on an uncapped one,
// the distance from the axis over the cap's radius on a cap).
template <class T>
void capped_normal_uv(T zmin, T zmax, bool cone, detail::Surf surf, const Vec3<T>& p, Query q, HitT<T>& h) {
  using detail::Surf;
  if (q.wants(out::normal)) {
    Vec3<T> g(T(0), T(0), T(0));
    if (surf == Surf::side) g = Vec3<T>(p.x, p.y, cone ? -p.z : T(0));
    if (surf == Surf::lo) g.z = T(-1);
    if (surf == Surf::hi) g.z = T(1);
    const T g2 = dot(g, g);
    if (!(g2 > T(0))) g = Vec3<T>(T(0), T(0), zmax > T(0) ? T(-1) : T(1));  // the apex
    using std::sqrt;
    h.normal = (T(1) / sqrt(dot(g, g))) * g;
    h.has |= out::normal;
  }
  if (q.wants(out::uv)) {
    using std::atan2;
    using std::isinf;
    using std::sqrt;
    const T two_pi = T(6.283185307179586476925286766559005768L);
    h.u = T(0);
    if (p.x != T(0) || p.y != T(0)) {
      h.u = atan2(p.y, p.x) / two_pi;
      if (h.u < T(0)) h.u = h.u + T(1);
      if (!(h.u < T(1))) h.u = std::nextafter(T(1), T(0));
    }
    if (surf == Surf::lo || surf == Surf::hi) {
      using std::abs;
      const T R = cone ? abs(surf == Surf::lo ? zmin : zmax) : T(1);
      h.v = R == T(0) ? T(0) : sqrt(p.x * p.x + p.y * p.y) / R;
    } else {
      h.v = (isinf(zmin) || isinf(zmax)) ? p.z : (p.z - zmin) / (zmax - zmin);
    }
    h.has |= out::uv;
  }
}

template <class T, bool cone>
[[nodiscard]] auto capped_events(T zmin, T zmax, const RayT<T>& r, bool* inside) {
  using Cap = detail::Capped<CappedKernel<T>>;
  const CappedKernel<T> k;
  const auto pieces = Cap::combine(k, side_set<T, cone>(r), slab_set(zmin, zmax, r.origin.z, r.dir.z));
  std::optional<T> tmax;
  using std::isinf;
  if (!isinf(r.tmax)) tmax = r.tmax;
  return Cap::events(k, *pieces, r.tmin, tmax, inside);
}

template <class T, bool cone>
[[nodiscard]] HitT<T> capped_hit(T zmin, T zmax, const detail::CEvent<T>& e, const RayT<T>& r, Query q) {
  HitT<T> h;
  h.t = e.t;
  h.has = out::t;
  h.degenerate = e.degenerate;
  if (q.wants(out::point) || q.wants(out::normal) || q.wants(out::uv)) {
    h.point = r.origin + e.t * r.dir;
    if (q.wants(out::point)) h.has |= out::point;
    capped_normal_uv(zmin, zmax, cone, e.surf, h.point, q, h);
  }
  return h;
}

// The first hit without the event machinery: the side's one or two intervals (ends ±∞)
// clipped by the slab, the first end in [tmin, tmax]; a tie of side and cap goes to the
// cap, as in exact. The ray lying in the side or a cap's plane hits at max(start, tmin).
template <class T, bool cone>
[[nodiscard]] std::optional<HitT<T>> capped_first(T zmin, T zmax, const RayT<T>& r, Query q) {
  using detail::Surf;
  const T inf = std::numeric_limits<T>::infinity();
  const Vec3<T>& o = r.origin;
  const Vec3<T>& d = r.dir;
  T A, B, C;
  side_coefficients<T, cone>(r, A, B, C);
  T lo[2] = {-inf, -inf}, hi[2] = {inf, inf};
  int n = 1;
  bool deg = false;
  if (A == T(0)) {
    if (B == T(0)) {
      if (C > T(0)) return std::nullopt;
      deg = C == T(0);
    } else {
      const T root = -C / (T(2) * B);
      (B > T(0) ? hi[0] : lo[0]) = root;
    }
  } else {
    const T D = B * B - A * C;
    if (D < T(0)) {
      if (A > T(0)) return std::nullopt;
    } else {
      using std::sqrt;
      const T sq = sqrt(D);
      T r0 = (-B - sq) / A, r1 = (-B + sq) / A;
      if (r1 < r0) std::swap(r0, r1);
      if (A > T(0)) {
        lo[0] = r0;
        hi[0] = r1;
      } else {
        hi[0] = r0;
        lo[1] = r1;
        n = 2;
      }
    }
  }
  // the slab
  T c0 = -inf, c1 = inf;
  Surf s0 = Surf::lo, s1 = Surf::hi;
  if (d.z == T(0)) {
    if (o.z < zmin || o.z > zmax) return std::nullopt;
    deg = deg || o.z == zmin || o.z == zmax;
    if (o.z == zmin) s0 = s1 = Surf::lo;
    if (o.z == zmax) s0 = s1 = Surf::hi;
  } else {
    using std::isinf;
    const T ta = isinf(zmin) ? -inf * d.z : (zmin - o.z) / d.z, tb = isinf(zmax) ? inf * d.z : (zmax - o.z) / d.z;
    if (d.z > T(0)) {
      c0 = ta;
      c1 = tb;
    } else {
      c0 = tb;
      c1 = ta;
      s0 = Surf::hi;
      s1 = Surf::lo;
    }
  }
  for (int k = 0; k < n; ++k) {
    const T a = c0 >= lo[k] ? c0 : lo[k], b = c1 <= hi[k] ? c1 : hi[k];
    const Surf sa = c0 >= lo[k] ? s0 : Surf::side, sb = c1 <= hi[k] ? s1 : Surf::side;
    if (a > b) continue;
    T t;
    Surf surf;
    if (deg) {
      t = a >= r.tmin ? a : r.tmin;
      surf = d.z == T(0) && (o.z == zmin || o.z == zmax) ? s0 : Surf::side;
      if (t > b) continue;
    } else if (a >= r.tmin) {
      t = a;
      surf = sa;
    } else if (b >= r.tmin && b < inf) {
      t = b;
      surf = sb;
    } else {
      continue;
    }
    if (!(t <= r.tmax)) return std::nullopt;
    HitT<T> h;
    h.t = t;
    h.has = out::t;
    h.degenerate = deg;
    if (q.wants(out::point) || q.wants(out::normal) || q.wants(out::uv)) {
      h.point = r.origin + t * r.dir;
      if (q.wants(out::point)) h.has |= out::point;
      capped_normal_uv(zmin, zmax, cone, surf, h.point, q, h);
    }
    return h;
  }
  return std::nullopt;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const CylinderT<T>& s, const RayT<T>& r, Query q) {
  return capped_first<T, false>(s.zmin, s.zmax, r, q);
}
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const ConeT<T>& s, const RayT<T>& r, Query q) {
  return capped_first<T, true>(s.zmin, s.zmax, r, q);
}

// Mode all (double).
template <bool cone>
[[nodiscard]] Crossings capped_crossings(double zmin, double zmax, const Ray& r, Query q) {
  Crossings x;
  x.solid = true;
  const auto ev = capped_events<double, cone>(zmin, zmax, r, &x.inside_at_tmin);
  for (const auto& e : *ev) x.events.push_back({capped_hit<double, cone>(zmin, zmax, e, r, q), e.kind, -1});
  return x;
}
[[nodiscard]] inline Crossings crossings(const CylinderT<double>& s, const Ray& r, Query q) {
  return capped_crossings<false>(s.zmin, s.zmax, r, q);
}
[[nodiscard]] inline Crossings crossings(const ConeT<double>& s, const Ray& r, Query q) {
  return capped_crossings<true>(s.zmin, s.zmax, r, q);
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Quadric& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Sphere& s, const Ray& r, Query q, long* prim = nullptr);
// Mode all: both roots (a near-double root, within its bound of tangency, is one touch).
[[nodiscard]] Crossings crossings(const Quadric& s, const Ray& r, Query q);
[[nodiscard]] Crossings crossings(const Sphere& s, const Ray& r, Query q);
// Cylinder and cone: compensated coefficients, the shared solver, the caps' t with a
// bound; where the side and a cap are within their bounds of each other the reported t
// carries the larger bound (the exact answer is either).
[[nodiscard]] std::optional<Hit> intersect(const Cylinder& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Cone& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Cylinder& s, const Ray& r, Query q);
[[nodiscard]] Crossings crossings(const Cone& s, const Ray& r, Query q);
}  // namespace robust

// certified: A, B, C (and for the sphere the perpendicular-distance discriminant) in
// double-double with bounds; undecided when the sign of the discriminant, the sign of A,
// the order of the roots, a root against tmin/tmax or a rounding is not decided. An exact
// zero discriminant from exact data is a decided tangent touch.
namespace certified {
[[nodiscard]] Filtered filter(const Quadric& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Sphere& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Quadric& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Sphere& s, const BRay& r, Query q, long* prim = nullptr);
// Cylinder and cone: the side's and caps' decisions as bounded signs (capped_sets.h over
// Bounded); undecided also when the side and a cap cannot be ordered (the rim) or a
// cone's point cannot be told from the apex. The BRay forms serve transformed objects
// (the point is then left to the caller; `t` is kept).
[[nodiscard]] Filtered filter(const Cylinder& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Cone& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Cylinder& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Cone& s, const BRay& r, Query q, long* prim = nullptr);
// Mode all: every event decided, or undecided (the caller asks exact).
[[nodiscard]] FilteredCrossings filter_crossings(const Cylinder& s, const Ray& r, Query q);
[[nodiscard]] FilteredCrossings filter_crossings(const Sphere& s, const Ray& r, Query q);
[[nodiscard]] FilteredCrossings filter_crossings(const Quadric& s, const Ray& r, Query q);
[[nodiscard]] FilteredCrossings filter_crossings(const Cone& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
