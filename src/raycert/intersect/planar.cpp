// robust and certified tiers of plane, parallelogram and triangle.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "raycert/core/expansion.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/triangle.h"

namespace raycert {
namespace {

constexpr double u = 0x1p-53;
constexpr double gamma(int n) { return n * u / (1 - n * u); }
constexpr double inf = std::numeric_limits<double>::infinity();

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

TBound finish(double num, double den, double en, double ed) {
  const double t = num / den;
  const double ad = std::abs(den);
  if (!(ed < ad)) return {t, inf};
  const double err = u * std::abs(t) + (std::abs(num) * ed + ad * en) / (ad * (ad - ed));
  return {t, err * (1 + 32 * u)};
}

// Patch: N = n_exact·(V0 − P0), D = n_exact·p1, n_exact within n_err of n + n_lo.
//   s = V0 − P0 exactly as sh + sl (two_sum); num = Σ n·sh + n·sl + n_lo·sh, dropping
//   n_lo·sl (bounded); den = Σ n·p1 + n_lo·p1.
TBound patch_t(const PlanarPatch& s, const Ray& r) {
  CompensatedDot num, den;
  double dropped = 0, from_n = 0, from_n_den = 0;
  for (int i = 0; i < 3; ++i) {
    const DD sd = two_sum(s.v0[i], -r.origin[i]);
    num.add(s.n[i], sd.hi);
    num.add(s.n[i], sd.lo);
    num.add(s.n_lo[i], sd.hi);
    dropped += std::abs(s.n_lo[i] * sd.lo);
    from_n += s.n_err[i] * (std::abs(sd.hi) + std::abs(sd.lo));
    den.add(s.n[i], r.dir[i]);
    den.add(s.n_lo[i], r.dir[i]);
    from_n_den += s.n_err[i] * std::abs(r.dir[i]);
  }
  const double nv = num.value(), dv = den.value();
  const double en = (num.bound(nv) + dropped * (1 + 4 * u) + from_n) * (1 + 4 * u);
  const double ed = (den.bound(dv) + from_n_den) * (1 + 4 * u);
  return finish(nv, dv, en, ed);
}

// Plane: N = −(n·P0 + d), D = n·p1 with n, d exact.
TBound plane_t(const Plane& s, const Ray& r) {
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
void robust_point(const Ray& r, const TBound& tb, Hit& h) {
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
// else exact.
template <std::size_t N>
int sign_of_products(const std::array<double, 2 * N>& ab, const std::array<double, N>& s) {
  double v = 0, m = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const double p = ab[2 * k] * ab[2 * k + 1];
    v += s[k] * p;
    m += std::abs(p);
  }
  if (std::abs(v) > gamma(int(N) + 1) * m * (1 + 4 * u)) return v > 0 ? 1 : -1;
  double terms[4 * N];
  for (std::size_t k = 0; k < N; ++k) {
    const DD p = two_prod(ab[2 * k], ab[2 * k + 1]);
    terms[2 * k] = s[k] * p.lo;
    terms[2 * k + 1] = s[k] * p.hi;
  }
  return exact_sign_of_sum(terms, terms + 2 * N);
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

void fill_robust(const PlanarPatch& s, const Ray& r, Query q, const TBound& tb, Hit& h) {
  h.t = tb.t;
  h.t_err = tb.err;
  h.has = out::t;
  if (q.wants(out::point) || q.wants(out::uv)) robust_point(r, tb, h);
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
}

bool robust_range(const TBound& tb, const Ray& r) {
  // conservative against tmin: reject a hit that might lie before it
  return tb.t - tb.err >= r.tmin && tb.t <= r.tmax && std::isfinite(tb.err);
}

// [u,v] of a point on the patch from the projected 2×2 system, Kahan-style determinants.
void patch_uv(const PlanarPatch& s, Hit& h) {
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

// ---------------------------------------------------------------------------------
// certified: every decision is a sign of a polynomial in the inputs, evaluated in
// double-double (Bounded) with a rigorous error bound; t = Nt/det is rounded when the
// bound decides it.
using B = Bounded;

struct BV {
  B x, y, z;
  B& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

BV bv(const Vec3d& a) { return {B::exact(a.x), B::exact(a.y), B::exact(a.z)}; }
BV bv_diff(const Vec3d& a, const Vec3d& b) {  // a − b, exact
  return {B::exact(two_sum(a.x, -b.x)), B::exact(two_sum(a.y, -b.y)), B::exact(two_sum(a.z, -b.z))};
}
B bdot(const BV& a, const BV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
BV bcross(const BV& a, const BV& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

bool ray_in_range(const Ray& r) {
  for (int i = 0; i < 3; ++i)
    if (!certified::in_certified_range(r.origin[i]) || !certified::in_certified_range(r.dir[i])) return false;
  return certified::in_certified_range(r.tmin) && (std::isinf(r.tmax) || certified::in_certified_range(r.tmax));
}

bool vec_in_range(const Vec3d& v) {
  return certified::in_certified_range(v.x) && certified::in_certified_range(v.y) &&
         certified::in_certified_range(v.z);
}

// Tri-state accumulation of the conditions "sign ≥ 0": false beats undecided beats true.
struct Conditions {
  bool failed = false, undecided = false;
  void require_nonneg(int sign_times_orientation, bool decided) {
    if (!decided) undecided = true;
    else if (sign_times_orientation < 0) failed = true;
  }
  void nonneg(const B& x, int orientation) {
    const int s = x.sign();
    require_nonneg(s * orientation, s != 0);
  }
};

// Range test of t: tmin ≤ t ≤ tmax from the signs of t − tmin and tmax − t.
void check_range(const B& t, const Ray& r, Conditions& c) {
  c.nonneg(t - B::exact(r.tmin), 1);
  if (!std::isinf(r.tmax)) c.nonneg(B::exact(r.tmax) - t, 1);
}

bool round_outputs(const B& t, const Ray& r, Query q, Hit& h) {
  if (!certified::decide_rounding(t, h.t)) return false;
  h.has = out::t;
  if (q.wants(out::point)) {
    // each coordinate P0_i + t·p1_i rounded to nearest, when the bound decides it
    for (int i = 0; i < 3; ++i)
      if (!certified::decide_rounding(B::exact(r.origin[i]) + t * r.dir[i], h.point[i])) return false;
    h.has |= out::point;
  }
  return true;
}

// Stage 1, plain double: a miss decided by a static bound costs ~3× the fast tier.
// Each Möller–Trumbore numerator is a sum of monomials ±s_i·d_j·e_k (or e1·d·e2) whose
// factors are rounded differences (1 rounding each); the computation adds at most 5
// roundings per monomial, so |exact − computed| ≤ γ_7·Σ|monomials| evaluated on the
// exact factors; on the computed factors (each within u) γ_10 covers it.
template <bool IsTriangle>
bool stage1_miss(const PlanarPatch& s, const Ray& r) {
  const Vec3d e1 = IsTriangle ? s.v1 - s.v0 : s.e1;
  const Vec3d e2 = IsTriangle ? s.v2 - s.v0 : s.e2;
  const Vec3d& d = r.dir;
  const Vec3d sv = r.origin - s.v0;
  const Vec3d p = cross(d, e2);
  const Vec3d ap{std::abs(d.y * e2.z) + std::abs(d.z * e2.y), std::abs(d.z * e2.x) + std::abs(d.x * e2.z),
                 std::abs(d.x * e2.y) + std::abs(d.y * e2.x)};
  const double det = dot(e1, p);
  const double mdet = std::abs(e1.x) * ap.x + std::abs(e1.y) * ap.y + std::abs(e1.z) * ap.z;
  const double g = gamma(10) * (1 + 8 * u);
  if (!(std::abs(det) > g * mdet)) return false;  // orientation undecided here
  const double o = det > 0 ? 1 : -1;
  const double nu = dot(sv, p) * o;
  const double mnu = std::abs(sv.x) * ap.x + std::abs(sv.y) * ap.y + std::abs(sv.z) * ap.z;
  if (nu < -g * mnu) return true;
  if (!IsTriangle && det * o - nu < -g * (mdet + mnu) * (1 + 2 * u)) return true;
  const Vec3d qv = cross(sv, e1);
  const Vec3d aq{std::abs(sv.y * e1.z) + std::abs(sv.z * e1.y), std::abs(sv.z * e1.x) + std::abs(sv.x * e1.z),
                 std::abs(sv.x * e1.y) + std::abs(sv.y * e1.x)};
  const double nv = dot(d, qv) * o;
  const double mnv = std::abs(d.x) * aq.x + std::abs(d.y) * aq.y + std::abs(d.z) * aq.z;
  if (nv < -g * mnv) return true;
  if (IsTriangle) {
    if (det * o - nu - nv < -g * (mdet + mnu + mnv) * (1 + 4 * u)) return true;
  } else if (det * o - nv < -g * (mdet + mnv) * (1 + 2 * u)) {
    return true;
  }
  return false;
}

template <bool IsTriangle>
certified::Filtered certified_patch(const PlanarPatch& s, const Ray& r, Query q) {
  using certified::Verdict;
  certified::Filtered f;
  if (!ray_in_range(r) || !vec_in_range(s.v0) || !vec_in_range(s.e1) || !vec_in_range(s.e2)) return f;
  if (stage1_miss<IsTriangle>(s, r)) return {Verdict::miss, {}};
  // Möller–Trumbore numerators: det = e1·(p1 × e2), Nu = s·(p1 × e2), Nv = p1·(s × e1),
  // Nt = e2·(s × e1) with s = P0 − V0; u = Nu/det, v = Nv/det, t = Nt/det.
  const BV e1 = IsTriangle ? bv_diff(s.v1, s.v0) : bv(s.e1);
  const BV e2 = IsTriangle ? bv_diff(s.v2, s.v0) : bv(s.e2);
  const BV d = bv(r.dir);
  const BV sv = bv_diff(r.origin, s.v0);
  const BV p = bcross(d, e2);
  const B det = bdot(e1, p);
  const int o = det.sign();
  if (o == 0) return f;  // parallel or nearly so: exact decides (also a ray in the plane)
  Conditions c;
  const B nu = bdot(sv, p);
  c.nonneg(nu, o);
  if (!IsTriangle) c.nonneg(det - nu, o);
  if (c.failed) return {Verdict::miss, {}};
  const BV qv = bcross(sv, e1);
  const B nv = bdot(d, qv);
  c.nonneg(nv, o);
  if (IsTriangle) c.nonneg(det - nu - nv, o);
  else c.nonneg(det - nv, o);
  if (c.failed) return {Verdict::miss, {}};
  const B t = bdot(e2, qv) / det;
  check_range(t, r, c);
  if (c.failed) return {Verdict::miss, {}};
  if (c.undecided) return f;
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Hit& h = f.hit;
  if (!round_outputs(t, r, q, h)) return f;
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (q.wants(out::uv)) {
    if (!certified::decide_rounding(nu / det, h.u) || !certified::decide_rounding(nv / det, h.v)) return f;
    h.has |= out::uv;
  }
  f.verdict = Verdict::hit;
  return f;
}

}  // namespace

// ---------------------------------------------------------------------------------
namespace robust {

std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q) {
  const double den = dot(s.normal, r.dir);
  if (den == 0) {
    // exactly parallel: in the plane iff n·P0 + d = 0 (exact sign)
    const DD a = two_prod(s.normal.x, r.origin.x), b = two_prod(s.normal.y, r.origin.y),
             c = two_prod(s.normal.z, r.origin.z);
    if (exact_sign_of_sum({a.lo, b.lo, c.lo, a.hi, b.hi, c.hi, s.d}) != 0) return std::nullopt;
    Hit h;
    h.degenerate = true;
    h.t = r.tmin;
    h.has = out::t;
    if (q.wants(out::point)) robust_point(r, TBound{r.tmin, 0}, h);
    if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
    return h;
  }
  const TBound tb = plane_t(s, r);
  if (!robust_range(tb, r)) return std::nullopt;
  Hit h;
  h.t = tb.t;
  h.t_err = tb.err;
  h.has = out::t;
  if (q.wants(out::point) || (q.wants(out::uv) && s.frame)) robust_point(r, tb, h);
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (q.wants(out::uv) && s.frame) {
    PlanarPatch f;
    f.v0 = s.frame->origin;
    f.e1 = s.frame->u;
    f.e2 = s.frame->v;
    f.n = cross(f.e1, f.e2);
    f.proj_x = s.proj_x;
    f.proj_y = s.proj_y;
    patch_uv(f, h);
  }
  return h;
}

std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q) {
  const Shear sh(r.dir);
  double ax, ay, bx, by, cx, cy;
  sh.point(s.v0 - r.origin, ax, ay);
  sh.point(s.v1 - r.origin, bx, by);
  sh.point(s.v2 - r.origin, cx, cy);
  // 2D edge functions of the origin against the sheared triangle
  const int su = sign_of_products<2>({cx, by, cy, bx}, {1, -1});
  const int sv = sign_of_products<2>({ax, cy, ay, cx}, {1, -1});
  const int sw = sign_of_products<2>({bx, ay, by, ax}, {1, -1});
  if ((su < 0 || sv < 0 || sw < 0) && (su > 0 || sv > 0 || sw > 0)) return std::nullopt;
  if (su == 0 && sv == 0 && sw == 0) return std::nullopt;  // ray in the plane
  const TBound tb = patch_t(s, r);
  if (!robust_range(tb, r)) return std::nullopt;
  Hit h;
  fill_robust(s, r, q, tb, h);
  if (q.wants(out::uv)) patch_uv(s, h);
  return h;
}

std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q) {
  const Shear sh(r.dir);
  double ax, ay, ux, uy, vx, vy;
  sh.point(s.v0 - r.origin, ax, ay);
  sh.point(s.e1, ux, uy);  // directions: the shear is linear
  sh.point(s.e2, vx, vy);
  // origin + α·U + β·V = 0 in 2D: α = cross(V, A)/D, β = cross(A, U)/D, D = cross(U, V)
  const int sd = sign_of_products<2>({ux, vy, uy, vx}, {1, -1});
  if (sd == 0) return std::nullopt;  // ray in the plane, or parallel
  const int sa = sign_of_products<2>({vx, ay, vy, ax}, {1, -1}) * sd;
  const int sb = sign_of_products<2>({ax, uy, ay, ux}, {1, -1}) * sd;
  if (sa < 0 || sb < 0) return std::nullopt;
  // D − cross(V, A) and D − cross(A, U) as sums of four products
  const int sa1 = sign_of_products<4>({ux, vy, uy, vx, vx, ay, vy, ax}, {1, -1, -1, 1}) * sd;
  const int sb1 = sign_of_products<4>({ux, vy, uy, vx, ax, uy, ay, ux}, {1, -1, -1, 1}) * sd;
  if (sa1 < 0 || sb1 < 0) return std::nullopt;
  const TBound tb = patch_t(s, r);
  if (!robust_range(tb, r)) return std::nullopt;
  Hit h;
  fill_robust(s, r, q, tb, h);
  if (q.wants(out::uv)) patch_uv(s, h);
  return h;
}

}  // namespace robust

// ---------------------------------------------------------------------------------
namespace certified {

Filtered filter(const Plane& s, const Ray& r, Query q) {
  Filtered f;
  if (!ray_in_range(r) || !vec_in_range(s.normal) || !in_certified_range(s.d)) return f;
  const BV n = bv(s.normal);
  const B den = bdot(n, bv(r.dir));
  if (den.sign() == 0) return f;  // parallel or nearly: exact decides
  const B t = -(bdot(n, bv(r.origin)) + B::exact(s.d)) / den;
  Conditions c;
  check_range(t, r, c);
  if (c.failed) return {Verdict::miss, {}};
  if (c.undecided) return f;
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Hit& h = f.hit;
  if (!round_outputs(t, r, q, h)) return f;
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (q.wants(out::uv) && s.frame) {
    // solve the projected 2×2 system in double-double from the double-double point
    const int px = s.proj_x, py = s.proj_y;
    const B dx = B::exact(r.origin[px]) + t * r.dir[px] - B::exact(s.frame->origin[px]);
    const B dy = B::exact(r.origin[py]) + t * r.dir[py] - B::exact(s.frame->origin[py]);
    const B ux = B::exact(s.frame->u[px]), uy = B::exact(s.frame->u[py]);
    const B vx = B::exact(s.frame->v[px]), vy = B::exact(s.frame->v[py]);
    const B det = ux * vy - vx * uy;
    if (!decide_rounding((dx * vy - dy * vx) / det, h.u) || !decide_rounding((ux * dy - uy * dx) / det, h.v))
      return f;
    h.has |= out::uv;
  }
  f.verdict = Verdict::hit;
  return f;
}

Filtered filter(const Triangle& s, const Ray& r, Query q) { return certified_patch<true>(s, r, q); }
Filtered filter(const Parallelogram& s, const Ray& r, Query q) { return certified_patch<false>(s, r, q); }

}  // namespace certified
}  // namespace raycert
