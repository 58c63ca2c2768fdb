// Torus (shapes/torus.h) in the fast, robust and certified tiers (SEED-NOTES §9, §15).
// Every tier moves the ray's origin to its point nearest the centre first (t = t0 + s).
// fast: the bounding sphere |X| ≤ a + b and the slab |z| ≤ b clip the ray (a miss that
// leaves either costs no quartic), then the seed's quartic in s solved by Algorithm 1010
// (roots/quartic.h, unverified), the first real root in [tmin, tmax].
// robust: the quartic's coefficients with running error bounds (RunErr,
// intersect/polynomial_along.h), the certified polynomial solver of roots/polynomial.h on
// them; t_err from the root's bracket (a cluster, a near-double root the doubles cannot
// resolve, is reported as a hit at its centre with its half width as the bound).
// certified: the coefficients in double-double with bounds, the same solver on the double
// parts with the rest as coefficient bounds; each root then narrowed by Newton's iteration
// in double-double with a mean-value bound, rounded when that decides; undecided where a
// cluster, a root against tmin/tmax or a rounding is not decided (the exact tier answers:
// the fourth-order contact of a ray tangent to the top circle goes there).
// Shared with the algebraic surface: intersect/polynomial_surface.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/polynomial_along.h"
#include "raycert/intersect/verdict.h"
#include "raycert/roots/quartic.h"
#include "raycert/shapes/torus.h"

namespace raycert {

namespace fast {

template <class T>
struct TorusT {
  Torus s;
  T bound2;  // (a + b)², slightly enlarged: the bounding sphere
  T slab;    // b, slightly enlarged
};

template <class T>
[[nodiscard]] TorusT<T> prepare(const Torus& s) {
  const T ab = T(s.major) + T(s.minor);
  return {s, ab * ab * T(1 + 0x1p-40), T(s.minor) * T(1 + 0x1p-40)};
}

// The ray's origin moved to its point nearest the centre (t = t0 + s) and the s-interval
// left by the bounding sphere and slab and [tmin, tmax]; false: a miss.
struct TorusFrame {
  double t0, o[3], d[3], slo, shi;
};
[[nodiscard]] inline bool torus_frame(const TorusT<double>& s, const Ray& r, TorusFrame& f) {
  const double G = dot(r.dir, r.dir);
  f.t0 = -dot(r.origin, r.dir) / G;
  if (!std::isfinite(f.t0)) f.t0 = 0;
  for (int i = 0; i < 3; ++i) {
    f.o[i] = r.origin[i] + f.t0 * r.dir[i];
    f.d[i] = r.dir[i];
  }
  const double oo = f.o[0] * f.o[0] + f.o[1] * f.o[1] + f.o[2] * f.o[2];
  if (!(oo <= s.bound2)) return false;  // the line passes outside the bounding sphere
  const double half = std::sqrt((s.bound2 - oo) / G) * (1 + 0x1p-40);
  f.slo = std::max(-half, r.tmin - f.t0);
  f.shi = std::min(half, r.tmax - f.t0);
  if (f.d[2] != 0) {
    const double a = (-s.slab - f.o[2]) / f.d[2], b = (s.slab - f.o[2]) / f.d[2];
    f.slo = std::max(f.slo, std::min(a, b));
    f.shi = std::min(f.shi, std::max(a, b));
  } else if (std::abs(f.o[2]) > s.slab) {
    return false;
  }
  return f.slo <= f.shi;
}

}  // namespace fast

// The unit normal and [u,v] at a point of the torus, in double (every floating tier's).
inline void torus_normal_uv(const Torus& s, const Vec3d& p, Query q, Hit& h) {
  const double x[3] = {p.x, p.y, p.z};
  if (q.wants(out::normal)) {
    double g[3];
    torus_gradient(s, x, g);
    const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    h.normal = {g[0] / l, g[1] / l, g[2] / l};
    h.has |= out::normal;
  }
  if (q.wants(out::uv)) {
    torus_uv(s, x, h.u, h.v);
    h.has |= out::uv;
  }
}

namespace fast {

// The outputs at t (point, normal, [u,v]) in double.
inline void torus_outputs(const Torus& s, const Ray& r, Query q, Hit& h) {
  if (!q.wants(out::point) && !q.wants(out::normal) && !q.wants(out::uv)) return;
  const Vec3d p = r.origin + h.t * r.dir;
  if (q.wants(out::point)) {
    h.point = p;
    h.has |= out::point;
  }
  torus_normal_uv(s, p, q, h);
}

// The real roots t in [tmin, tmax] (within the clip), increasing; n of them.
inline int torus_roots(const TorusT<double>& s, const Ray& r, double (&t)[4]) {
  TorusFrame f;
  if (!torus_frame(s, r, f)) return 0;
  double c[5];
  torus_along(s.s, f.o, f.d, c);
  const roots::QuarticComplexRoots q = roots::quartic_1010(c[4], c[3], c[2], c[1], c[0]);
  int n = 0;
  for (int k = 0; k < q.n; ++k) {
    if (q.im[k] != 0) continue;
    const double tk = f.t0 + q.re[k];
    if (in_range(tk, r.tmin, r.tmax)) t[n++] = tk;
  }
  std::sort(t, t + n);
  return n;
}

[[nodiscard]] inline std::optional<Hit> intersect(const TorusT<double>& s, const Ray& r, Query q, long* = nullptr) {
  double t[4];
  if (torus_roots(s, r, t) == 0) return std::nullopt;
  Hit h;
  h.t = t[0];
  h.has = out::t;
  torus_outputs(s.s, r, q, h);
  return h;
}

// A solid: inside at tmin when T(P(tmin)) ≤ 0; a root enters where T decreases along the
// ray (∇T·p1 < 0) and leaves where it increases; two equal roots are one touch.
[[nodiscard]] inline Crossings crossings(const TorusT<double>& s, const Ray& r, Query q) {
  Crossings x;
  x.solid = true;
  const Vec3d p = r.origin + r.tmin * r.dir;
  const double a2 = s.s.major * s.s.major, k = dot(p, p) - a2 - s.s.minor * s.s.minor;
  x.inside_at_tmin = k * k - 4 * a2 * (s.s.minor * s.s.minor - p.z * p.z) <= 0;
  double t[4];
  const int n = torus_roots(s, r, t);
  for (int j = 0; j < n; ++j) {
    Hit h;
    h.t = t[j];
    h.has = out::t;
    torus_outputs(s.s, r, q, h);
    EventKind kind;
    if (j + 1 < n && t[j + 1] == t[j]) {
      kind = EventKind::touch;
      ++j;
    } else {
      const Vec3d at = r.origin + t[j] * r.dir;
      const double xa[3] = {at.x, at.y, at.z};
      double g[3];
      torus_gradient(s.s, xa, g);
      kind = g[0] * r.dir.x + g[1] * r.dir.y + g[2] * r.dir.z < 0 ? EventKind::enter : EventKind::leave;
    }
    x.events.push_back({h, kind, -1});
  }
  return x;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Torus& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Torus& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const Torus& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Torus& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const Torus& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
