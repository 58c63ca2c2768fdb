// robust and certified tiers of plane, parallelogram and triangle.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "raycert/core/expansion.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/robust_detail.h"
#include "raycert/intersect/triangle.h"

namespace raycert {
using namespace detail;
namespace {

// Stage 1, plain double: a miss decided by a static bound costs ~3× the fast tier.
// Each Möller–Trumbore numerator is a sum of monomials ±s_i·d_j·e_k (or e1·d·e2) whose
// factors are rounded differences (1 rounding each); the computation adds at most 5
// roundings per monomial, so |exact − computed| ≤ γ_7·Σ|monomials| evaluated on the
// exact factors; on the computed factors (each within u) γ_10 covers it.
// What the certified patch test reads: the origin corner v0, then the other two corners
// (triangle) or the edges (parallelogram), and the stored normal for the unit normal.
struct PatchData {
  const Vec3d& v0;
  const Vec3d& a;        // V1 or U
  const Vec3d& b;        // V2 or V
  const Vec3d* n;        // PlanarPatch::n; null: a triangle's, derived when it is needed
  const PlanarPatch* patch = nullptr;  // the double-double normal n + n_lo ± n_err, when stored
};
PatchData data_of(const Triangle& s) { return {s.v0, s.v1, s.v2, &s.n, &s}; }
PatchData data_of(const Parallelogram& s) { return {s.v0, s.e1, s.e2, &s.n, &s}; }

// Stage 1's verdict: a miss, strictly inside (every barycentric numerator decided positive
// against the orientation, by the same static bound), or undecided.
enum class Stage1 { miss, inside, undecided };

template <bool IsTriangle>
Stage1 stage1(const PatchData& s, const Ray& r) {
  const Vec3d e1 = IsTriangle ? s.a - s.v0 : s.a;
  const Vec3d e2 = IsTriangle ? s.b - s.v0 : s.b;
  const Vec3d& d = r.dir;
  const Vec3d sv = r.origin - s.v0;
  const Vec3d p = cross(d, e2);
  const Vec3d ap{std::abs(d.y * e2.z) + std::abs(d.z * e2.y), std::abs(d.z * e2.x) + std::abs(d.x * e2.z),
                 std::abs(d.x * e2.y) + std::abs(d.y * e2.x)};
  const double det = dot(e1, p);
  const double mdet = std::abs(e1.x) * ap.x + std::abs(e1.y) * ap.y + std::abs(e1.z) * ap.z;
  const double g = gamma(10) * (1 + 8 * u);
  if (!(std::abs(det) > g * mdet)) return Stage1::undecided;  // orientation undecided here
  const double o = det > 0 ? 1 : -1;
  const double nu = dot(sv, p) * o;
  const double mnu = std::abs(sv.x) * ap.x + std::abs(sv.y) * ap.y + std::abs(sv.z) * ap.z;
  if (nu < -g * mnu) return Stage1::miss;
  bool inside = nu > g * mnu;
  if (!IsTriangle) {
    const double w = det * o - nu, mw = g * (mdet + mnu) * (1 + 2 * u);
    if (w < -mw) return Stage1::miss;
    inside = inside && w > mw;
  }
  const Vec3d qv = cross(sv, e1);
  const Vec3d aq{std::abs(sv.y * e1.z) + std::abs(sv.z * e1.y), std::abs(sv.z * e1.x) + std::abs(sv.x * e1.z),
                 std::abs(sv.x * e1.y) + std::abs(sv.y * e1.x)};
  const double nv = dot(d, qv) * o;
  const double mnv = std::abs(d.x) * aq.x + std::abs(d.y) * aq.y + std::abs(d.z) * aq.z;
  if (nv < -g * mnv) return Stage1::miss;
  inside = inside && nv > g * mnv;
  const double w = IsTriangle ? det * o - nu - nv : det * o - nv;
  const double mw = IsTriangle ? g * (mdet + mnu + mnv) * (1 + 4 * u) : g * (mdet + mnv) * (1 + 2 * u);
  if (w < -mw) return Stage1::miss;
  return inside && w > mw ? Stage1::inside : Stage1::undecided;
}

// A hit strictly inside a patch (stage 1 said so): t = N/D from the patch's plane,
// N = n·(V0 − P0), D = n·p1, with the double-double normal n + n_lo within n_err of the
// exact e1 × e2 (any multiple of the normal gives the same t; a patch's stored one, or a
// mesh triangle's derived by trusted_normal, bit for bit the same) and V0 − P0 exact (TwoSum):
// six double-double products instead of Möller–Trumbore's twenty. Boundary is false: every
// numerator is decided positive. Empty: the full filter decides (D or the range or the
// rounding undecided, or [u,v] asked for, which needs the barycentric quotients).
template <bool IsTriangle>
std::optional<certified::Filtered> inside_hit(const PatchData& s, const PatchNormal& pp, const Ray& r, Query q) {
  if (q.wants(out::uv)) return std::nullopt;
  BV n;
  for (int i = 0; i < 3; ++i) n[i] = B{{pp.n[i], pp.n_lo[i]}, pp.n_err[i]};
  const B D = bdot(n, dir_of(r));
  if (D.sign() == 0) return std::nullopt;
  const B t = bdot(n, bv_diff(s.v0, r.origin)) / D;
  Conditions c;
  check_range(t, r, c);
  if (c.undecided) return std::nullopt;
  if (c.failed) return certified::Filtered{certified::Verdict::miss, {}};
  certified::Filtered f;
  if (q.mode == Mode::any && q.outputs == 0) return certified::Filtered{certified::Verdict::hit, {}};
  int fixed = -1;  // a patch in an axis-aligned plane, as the full filter finds it
  for (int i = 0; i < 3 && fixed < 0; ++i)
    if (IsTriangle ? s.a[i] == s.v0[i] && s.b[i] == s.v0[i] : s.a[i] == 0 && s.b[i] == 0) fixed = i;
  if (!round_outputs(t, r, q, f.hit, fixed, fixed >= 0 ? s.v0[fixed] : 0.0)) return std::nullopt;
  if (q.wants(out::normal)) {
    f.hit.normal = unit_normal_of(pp.n);  // PlanarPatch::n is the double-double normal's high part
    f.hit.has |= out::normal;
  }
  f.verdict = certified::Verdict::hit;
  f.t = t;
  return f;
}

// The certified patch test's range: the ray, V0 and the rounded edges (a triangle's
// PlanarPatch::e1, e2) in the certified range, where its bounds hold.
template <bool IsTriangle, class R>
bool patch_in_range(const PatchData& s, const R& r) {
  if (!ray_in_range(r) || !vec_in_range(s.v0)) return false;
  return IsTriangle ? vec_in_range(s.a - s.v0) && vec_in_range(s.b - s.v0) : vec_in_range(s.a) && vec_in_range(s.b);
}

template <bool IsTriangle, class R>
certified::Filtered certified_patch(const PatchData& s, const R& r, Query q) {
  using certified::Verdict;
  certified::Filtered f;
  if (!patch_in_range<IsTriangle>(s, r)) return f;
  if constexpr (std::is_same_v<R, Ray>) {
    const Stage1 st = stage1<IsTriangle>(s, r);
    if (st == Stage1::miss) return {Verdict::miss, {}};
    if (st == Stage1::inside && (s.patch || IsTriangle)) {
      // a stored patch's normal, or a mesh triangle's derived as make_triangle would
      const PatchNormal pn = s.patch ? PatchNormal{s.patch->n, s.patch->n_lo, s.patch->n_err}
                                     : trusted_normal(s.v0, s.a, s.b);
      if (auto h = inside_hit<IsTriangle>(s, pn, r, q)) return *h;
    }
  }
  // Möller–Trumbore numerators: det = e1·(p1 × e2), Nu = s·(p1 × e2), Nv = p1·(s × e1),
  // Nt = e2·(s × e1) with s = P0 − V0; u = Nu/det, v = Nv/det, t = Nt/det.
  const BV e1 = IsTriangle ? bv_diff(s.a, s.v0) : bv(s.a);
  const BV e2 = IsTriangle ? bv_diff(s.b, s.v0) : bv(s.b);
  const BV& d = dir_of(r);
  const BV sv = origin_minus(r, s.v0);
  const BV p = bcross(d, e2);
  const B det = bdot(e1, p);
  const int o = det.sign();
  if (o == 0) {
    // exactly parallel and off the plane: n·(P0 − V0) ≠ 0 with n = e1 × e2
    if (det.is_exact_zero() && bdot(sv, bcross(e1, e2)).sign() != 0) return {Verdict::miss, {}};
    return f;  // nearly parallel, or in the plane: exact decides
  }
  Conditions c;
  const B nu = bdot(sv, p);
  c.nonneg(nu, o);
  if (!IsTriangle) c.nonneg(det - nu, o);
  if (c.failed) return {Verdict::miss, {}};
  const BV qv = bcross(sv, e1);
  const B nv = bdot(d, qv);
  c.nonneg(nv, o);
  const B nw = IsTriangle ? det - nu - nv : det - nv;
  c.nonneg(nw, o);
  if (c.failed) return {Verdict::miss, {}};
  const B t = bdot(e2, qv) / det;
  check_range(t, r, c);
  if (c.failed) return {Verdict::miss, {}};
  if (c.undecided) return f;
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Hit& h = f.hit;
  // A decided hit has each barycentric numerator decided non-negative: an exact zero
  // (on that edge) or a sign the bound decides (strictly inside it), so this is exact.
  h.boundary = nu.is_exact_zero() || nv.is_exact_zero() || nw.is_exact_zero() ||
               (!IsTriangle && (det - nu).is_exact_zero());
  // a patch in an axis-aligned plane (its edges have a zero coordinate in common)
  int fixed = -1;
  if constexpr (std::is_same_v<R, Ray>)
    for (int i = 0; i < 3 && fixed < 0; ++i)
      if (e1[i].is_exact_zero() && e2[i].is_exact_zero()) fixed = i;
  if (!round_outputs(t, r, q, h, fixed, fixed >= 0 ? s.v0[fixed] : 0.0)) return f;
  if (q.wants(out::normal)) {
    h.normal = unit_normal_of(s.n ? *s.n : trusted_normal(s.v0, s.a, s.b).n);
    h.has |= out::normal;
  }
  if (q.wants(out::uv)) {
    if (!certified::decide_rounding(nu / det, h.u) || !certified::decide_rounding(nv / det, h.v)) return f;
    h.has |= out::uv;
  }
  f.verdict = Verdict::hit;
  f.t = t;
  return f;
}

}  // namespace

// ---------------------------------------------------------------------------------
namespace robust {

std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q, long* /*prim: none*/) {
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

bool classify(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r) {
  return classify(v0, v1, v2, r, Shear(r.dir));
}

bool classify(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r, const Shear& sh) {
  double ax, ay, bx, by, cx, cy;
  sh.point(v0 - r.origin, ax, ay);
  sh.point(v1 - r.origin, bx, by);
  sh.point(v2 - r.origin, cx, cy);
  // 2D edge functions of the origin against the sheared triangle; two of opposite signs
  // are a miss whatever the third (most misses end after the second)
  const int su = sign_of_products<2>({cx, by, cy, bx}, {1, -1});
  const int sv = sign_of_products<2>({ax, cy, ay, cx}, {1, -1});
  if (su * sv < 0) return false;
  const int sw = sign_of_products<2>({bx, ay, by, ax}, {1, -1});
  if ((su < 0 || sv < 0 || sw < 0) && (su > 0 || sv > 0 || sw > 0)) return false;
  return su != 0 || sv != 0 || sw != 0;  // all zero: the ray lies in the plane
}

std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q, long* /*prim: none*/) {
  if (!classify(s.v0, s.v1, s.v2, r)) return std::nullopt;
  return finish(s, r, q);
}

std::optional<Hit> finish(const Vec3d& v0, const PatchNormal& pn, const Ray& r, Query q) {
  const TBound tb = plane_through_t(v0, pn.n, pn.n_lo, pn.n_err, r);
  if (!robust_range(tb, r)) return std::nullopt;
  Hit h;
  h.t = tb.t;
  h.t_err = tb.err;
  h.has = out::t;
  if (q.wants(out::point) || q.wants(out::uv)) robust_point(r, tb, h);
  return h;
}

std::optional<Hit> finish(const Triangle& s, const Ray& r, Query q) {
  auto h = finish(s.v0, PatchNormal{s.n, s.n_lo, s.n_err}, r, q);  // fill_robust's t and point
  if (!h) return h;
  if (q.wants(out::normal)) { h->normal = s.unit_normal; h->has |= out::normal; }
  if (q.wants(out::uv)) patch_uv(s, *h);
  return h;
}

std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q, long* /*prim: none*/) {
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

namespace {
template <class R>
Filtered plane_filter(const Plane& s, const R& r, Query q) {
  Filtered f;
  if (!ray_in_range(r) || !vec_in_range(s.normal) || !in_certified_range(s.d)) return f;
  const BV n = bv(s.normal);
  const B den = bdot(n, dir_of(r));
  const B num = bdot(n, origin_of(r)) + B::exact(s.d);
  if (den.is_exact_zero() && num.sign() != 0) return {Verdict::miss, {}};  // parallel, off the plane
  if (den.sign() == 0) return f;  // nearly parallel, or in the plane: exact decides
  const B t = -num / den;
  Conditions c;
  check_range(t, r, c);
  if (c.failed) return {Verdict::miss, {}};
  if (c.undecided) return f;
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Hit& h = f.hit;
  double fixed_value = 0;
  const int fixed = std::is_same_v<R, Ray> ? axis_plane(s.normal, s.d, &fixed_value) : -1;
  if (!round_outputs(t, r, q, h, fixed, fixed_value)) return f;
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (q.wants(out::uv) && s.frame) {
    // solve the projected 2×2 system in double-double from the double-double point
    const int px = s.proj_x, py = s.proj_y;
    const B dx = point_coord(r, t, px) - B::exact(s.frame->origin[px]);
    const B dy = point_coord(r, t, py) - B::exact(s.frame->origin[py]);
    const B ux = B::exact(s.frame->u[px]), uy = B::exact(s.frame->u[py]);
    const B vx = B::exact(s.frame->v[px]), vy = B::exact(s.frame->v[py]);
    const B det = ux * vy - vx * uy;
    if (!decide_rounding((dx * vy - dy * vx) / det, h.u) || !decide_rounding((ux * dy - uy * dx) / det, h.v))
      return f;
    h.has |= out::uv;
  }
  f.verdict = Verdict::hit;
  f.t = t;
  return f;
}
}  // namespace

Filtered filter(const Plane& s, const Ray& r, Query q, long*) { return plane_filter(s, r, q); }
Filtered filter(const Triangle& s, const Ray& r, Query q, long*) { return certified_patch<true>(data_of(s), r, q); }
Filtered filter(const Parallelogram& s, const Ray& r, Query q, long*) { return certified_patch<false>(data_of(s), r, q); }
Filtered filter(const Plane& s, const BRay& r, Query q, long*) { return plane_filter(s, r, q); }
Filtered filter(const Triangle& s, const BRay& r, Query q, long*) { return certified_patch<true>(data_of(s), r, q); }
Filtered filter(const Parallelogram& s, const BRay& r, Query q, long*) { return certified_patch<false>(data_of(s), r, q); }
Filtered filter_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r, Query q) {
  return certified_patch<true>(PatchData{v0, v1, v2, nullptr}, r, q);
}
Filtered filter_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const BRay& r, Query q) {
  return certified_patch<true>(PatchData{v0, v1, v2, nullptr}, r, q);
}
std::optional<Filtered> filter_inside_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r,
                                               Query q) {
  // certified_patch's range conditions, then its path for stage 1's "inside"
  const PatchData s{v0, v1, v2, nullptr};
  if (!patch_in_range<true>(s, r)) return std::nullopt;
  return inside_hit<true>(s, trusted_normal(v0, v1, v2), r, q);
}

}  // namespace certified
}  // namespace raycert
