// Shared pieces of the robust tier: t = num/den with a running bound, the point's bound,
// exact-where-needed signs, the ray's sheared frame. Internal (namespace detail).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "raycert/core/fp_constants.h"
#include "raycert/core/dd.h"
#include "raycert/core/expansion.h"
#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/triangle.h"

namespace raycert::detail {

inline constexpr double u = fp::unit_roundoff;
constexpr double gamma(int n) { return n * u / (1 - n * u); }
inline constexpr double inf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------
// robust: t = num / den, numerator and denominator from compensated dot products
// (CompensatedDot) of exactly computed differences and a double-double normal.
// With E_N, E_D bounds on |N − num|, |D − den| for the exact N, D:
//   |t̂ − N/D| ≤ u|t̂| + (|num|·E_D + |den|·E_N) / (|den|·(|den| − E_D))   if E_D < |den|
// (first-order perturbation made exact; Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., §3). num and den are each within about u of N and D relative,
// so the bound is about 3u|t| on ordinary rays and grows only with the cancellation the
// double-double normal cannot remove. The bound is itself evaluated in double: a few
// non-negative rounded terms, so multiplying by (1 + 32u) keeps it an upper bound.
struct TBound {
  double t;
  double err;
};

inline TBound finish(double num, double den, double en, double ed) {
  const double t = num / den;
  const double ad = std::abs(den);
  if (!(ed < ad)) return {t, inf};
  const double err = u * std::abs(t) + (std::abs(num) * ed + ad * en) / (ad * (ad - ed));
  return {t, err * (1 + 32 * u)};
}

// A plane through V0 whose exact normal lies within n_err of n + n_lo (a patch's U × V,
// a polygon's Newell normal): N = n_exact·(V0 − P0), D = n_exact·p1.
//   s = V0 − P0 exactly as sh + sl (two_sum); num = Σ n·sh + n·sl + n_lo·sh, dropping
//   n_lo·sl (bounded); den = Σ n·p1 + n_lo·p1.
inline TBound plane_through_t(const Vec3d& v0, const Vec3d& n, const Vec3d& n_lo, const Vec3d& n_err, const Ray& r) {
  CompensatedDot num, den;
  double dropped = 0, from_n = 0, from_n_den = 0;
  for (int i = 0; i < 3; ++i) {
    const DD sd = two_sum(v0[i], -r.origin[i]);
    num.add(n[i], sd.hi);
    num.add(n[i], sd.lo);
    num.add(n_lo[i], sd.hi);
    dropped += std::abs(n_lo[i] * sd.lo);
    from_n += n_err[i] * (std::abs(sd.hi) + std::abs(sd.lo));
    den.add(n[i], r.dir[i]);
    den.add(n_lo[i], r.dir[i]);
    from_n_den += n_err[i] * std::abs(r.dir[i]);
  }
  const double nv = num.value(), dv = den.value();
  const double en = (num.bound(nv) + dropped * (1 + 4 * u) + from_n) * (1 + 4 * u);
  const double ed = (den.bound(dv) + from_n_den) * (1 + 4 * u);
  return finish(nv, dv, en, ed);
}

inline TBound patch_t(const PlanarPatch& s, const Ray& r) { return plane_through_t(s.v0, s.n, s.n_lo, s.n_err, r); }

// Plane: N = −(n·P0 + d), D = n·p1 with n, d exact.
inline TBound plane_t(const Plane& s, const Ray& r) {
  CompensatedDot num, den;
  for (int i = 0; i < 3; ++i) {
    num.add(s.normal[i], r.origin[i]);
    den.add(s.normal[i], r.dir[i]);
  }
  num.add(s.d);
  const double nv = num.value(), dv = den.value();
  return finish(-nv, dv, num.bound(nv), den.bound(dv));
}

// The point P0 + t·p1 and a max-norm bound: |d_i|·E_t from t, u|t d_i| from the
// product, u|P_i| from the sum.
inline void robust_point(const Ray& r, const TBound& tb, Hit& h) {
  double e = 0;
  for (int i = 0; i < 3; ++i) {
    const double td = tb.t * r.dir[i];
    h.point[i] = r.origin[i] + td;
    e = std::max(e, std::abs(r.dir[i]) * tb.err + u * std::abs(td) * (1 + u) + u * std::abs(h.point[i]));
  }
  h.point_err = e * (1 + 8 * u);
  h.has |= out::point;
}

// Sign of Σ ± a_k·b_k, trusted from double when its magnitude exceeds γ_{n+1}·Σ|a_k b_k|,
// else exact (sign_of_products_exact, out of line: the filter is inlined where it is
// called, the rare exact sum is not).
template <std::size_t N>
[[gnu::noinline]] int sign_of_products_exact(const std::array<double, 2 * N>& ab, const std::array<double, N>& s) {
  double terms[4 * N];
  for (std::size_t k = 0; k < N; ++k) {
    const DD p = two_prod(ab[2 * k], ab[2 * k + 1]);
    terms[2 * k] = s[k] * p.lo;
    terms[2 * k + 1] = s[k] * p.hi;
  }
  return exact_sign_of_sum(terms, terms + 2 * N);
}

template <std::size_t N>
[[gnu::always_inline]] inline int sign_of_products(const std::array<double, 2 * N>& ab, const std::array<double, N>& s) {
  double v = 0, m = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const double p = ab[2 * k] * ab[2 * k + 1];
    v += s[k] * p;
    m += std::abs(p);
  }
  if (std::abs(v) > gamma(int(N) + 1) * m * (1 + 4 * u)) return v > 0 ? 1 : -1;
  return sign_of_products_exact<N>(ab, s);
}

// The ray's sheared frame (Woop et al. 2013, §3): the direction's largest axis becomes z,
// x and y are swapped when p1_z < 0 to keep the winding, and a point X maps to
//   (X_x − Sx·X_z, X_y − Sy·X_z) relative to the origin.
struct Shear {
  int kx, ky, kz;
  double sx, sy;
  explicit Shear(const Vec3d& d) {
    kz = largest_axis(d);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0) std::swap(kx, ky);
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
  }
  void point(const Vec3d& a, double& x, double& y) const {  // a relative to the origin
    x = a[kx] - sx * a[kz];
    y = a[ky] - sy * a[kz];
  }
};

inline void fill_robust(const PlanarPatch& s, const Ray& r, Query q, const TBound& tb, Hit& h) {
  h.t = tb.t;
  h.t_err = tb.err;
  h.has = out::t;
  if (q.wants(out::point) || q.wants(out::uv)) robust_point(r, tb, h);
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
}

inline bool robust_range(const TBound& tb, const Ray& r) {
  // conservative against tmin: reject a hit that might lie before it
  return tb.t - tb.err >= r.tmin && tb.t <= r.tmax && std::isfinite(tb.err);
}

// [u,v] of a point on the patch from the projected 2×2 system, Kahan-style determinants.
inline void patch_uv(const PlanarPatch& s, Hit& h) {
  const int px = s.proj_x, py = s.proj_y;
  const double dx = h.point[px] - s.v0[px], dy = h.point[py] - s.v0[py];
  const double det = s.n[(px + 2) % 3];
  auto dop = [](double a, double b, double c, double d) {  // a·b − c·d, within 2u (Kahan)
    const double w = c * d;
    return std::fma(a, b, -w) + std::fma(-c, d, w);
  };
  h.u = dop(dx, s.e2[py], dy, s.e2[px]) / det;
  h.v = dop(s.e1[px], dy, s.e1[py], dx) / det;
  h.has |= out::uv;
}

}  // namespace raycert::detail
