// The capped solids of SEED-NOTES §14 (the unit cylinder and cone, shapes/capped.h) in
// the fast tier: what the two share, templated on `cone`. The side's coefficients
// A·t² + 2B·t + C (cylinder A = x1² + y1², B = x0x1 + y0y1, C = x0² + y0² − 1; the cone
// subtracts z1², z0z1, z0²), the textbook roots; the caps' t = (zc − z0)/z1; the sets
// combined by capped_sets.h. Normals: the side's (x, y, 0) or (x, y, −z), a cap's
// (0, 0, ±1), the apex (0, 0, −1) if zmax > 0 else (0, 0, 1). The robust tier and the
// certified filter of both are intersect/capped.cpp; each shape's entry points are in
// intersect/cylinder.h and cone.h.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/capped_sets.h"
#include "raycert/intersect/verdict.h"

namespace raycert::fast {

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
      using std::nextafter;
      if (!(h.u < T(1))) h.u = nextafter(T(1), T(0));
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


// Mode all (double).
template <bool cone>
[[nodiscard]] Crossings capped_crossings(double zmin, double zmax, const Ray& r, Query q) {
  Crossings x;
  x.solid = true;
  const auto ev = capped_events<double, cone>(zmin, zmax, r, &x.inside_at_tmin);
  for (const auto& e : *ev) x.events.push_back({capped_hit<double, cone>(zmin, zmax, e, r, q), e.kind, -1});
  return x;
}

}  // namespace raycert::fast
