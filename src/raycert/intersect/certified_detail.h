// Shared pieces of the certified filter: double-double vectors with bounds, tri-state
// conditions, range checks and correct rounding of the outputs. Internal (namespace detail).
#pragma once

#include <algorithm>
#include <cmath>

#include "raycert/core/fp_constants.h"
#include "raycert/core/dd.h"
#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"

namespace raycert::detail {

// ---------------------------------------------------------------------------------
// certified: every decision is a sign of a polynomial in the inputs, evaluated in
// double-double (Bounded) with a rigorous error bound; t = Nt/det is rounded when the
// bound decides it.
using B = Bounded;

using BV = certified::BVec;
using certified::BRay;

inline BV bv(const Vec3d& a) { return {B::exact(a.x), B::exact(a.y), B::exact(a.z)}; }
inline BV bv_diff(const Vec3d& a, const Vec3d& b) {  // a − b, exact
  return {B::exact(two_sum(a.x, -b.x)), B::exact(two_sum(a.y, -b.y)), B::exact(two_sum(a.z, -b.z))};
}
inline B bdot(const BV& a, const BV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline BV bcross(const BV& a, const BV& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The ray's pieces as bounded values: origin − v, the direction, origin_i + t·dir_i.
inline BV origin_minus(const Ray& r, const Vec3d& v) { return bv_diff(r.origin, v); }
inline BV origin_minus(const BRay& r, const Vec3d& v) {
  return {r.o.x - B::exact(v.x), r.o.y - B::exact(v.y), r.o.z - B::exact(v.z)};
}
inline BV origin_of(const Ray& r) { return bv(r.origin); }
inline const BV& origin_of(const BRay& r) { return r.o; }
inline BV dir_of(const Ray& r) { return bv(r.dir); }
inline const BV& dir_of(const BRay& r) { return r.d; }
inline B point_coord(const Ray& r, const B& t, int i) { return B::exact(r.origin[i]) + t * r.dir[i]; }
inline B point_coord(const BRay& r, const B& t, int i) { return r.o[i] + t * r.d[i]; }

// The origin moved along the ray by a double t0, o + t0·p1, bounded. A quadratic along a
// ray whose origin is far from the shape loses its discriminant to cancellation (B² and
// A·C are |o|² larger than B² − A·C); solved from this origin, its coefficients are the
// size of the shape, and its roots t − t0 are added back to t0 (B::exact(t0) + s). t0 = 0
// is the ray's own origin.
template <class R>
inline BV shifted_origin(const R& r, double t0) {
  if (t0 == 0) return origin_of(r);
  const BV o = origin_of(r), d = dir_of(r);
  return {o.x + d.x * t0, o.y + d.y * t0, o.z + d.z * t0};
}

// The shift for a quadratic a·t² + 2b·t + c along the ray from double estimates of a and b:
// the vertex −b/a, where the ray passes nearest the surface's centre or axis; 0 (no shift)
// when it is not a finite double or the origin is already there.
inline double vertex_shift(double a, double b) {
  const double t0 = -b / a;
  return std::isfinite(t0) ? t0 : 0.0;
}

// Whether to solve from P(t0) at once: when it is more than 16 times nearer the origin of
// coordinates than the ray's origin (in double). Then the unshifted coefficients lose more
// than 8 of the double-double's bits to cancellation, and a t decided from them may still
// be too loose for a point far from the origin, or on a transformed object's world ray.
// Otherwise t0 is kept for a second try when the first one is undecided (exact tangencies
// are decided unshifted, from exact coefficients).
template <class R>
inline bool shift_first(const R& r, double t0) {
  if (t0 == 0) return false;
  const BV o = origin_of(r), d = dir_of(r);
  double m = 0, m0 = 0;
  for (int i = 0; i < 3; ++i) {
    m0 = std::max(m0, std::abs(o[i].v.hi));
    m = std::max(m, std::abs(o[i].v.hi + t0 * d[i].v.hi));
  }
  return 16 * m < m0;
}

// Solve(t0) from the shift `tv` if shift_first says so, else from the origin and, when that
// is undecided (`undecided(result)`), from tv.
template <class R, class Solve, class Undecided>
inline auto with_shift(const R& r, double tv, Solve&& solve, Undecided&& undecided) {
  if (shift_first(r, tv)) return solve(tv);
  auto x = solve(0.0);
  if (tv != 0 && undecided(x)) x = solve(tv);
  return x;
}

// One Newton step in double-double from a root t0 of a cheap stage (|t0 − t*| ≤ e, a
// simple root t* of the quadratic along the ray)
//   F(t) = Σ_i s_i·(P0_i − c_i + t·p1_i)² − K      (s_i ∈ {1, −1, 0}; K a double-double)
// — the sphere (s = 1, c its centre, K = R²), the unit cylinder's side (s = 1, 1, 0, K = 1)
// and the cone's (s = 1, 1, −1, K = 0). For a quadratic, exactly
//   t0 − F(t0)/F'(t0) − t* = A·(t0 − t*)²/F'(t0)          (A = Σ s_i·p1_i², the t² coefficient),
// so t1 = t0 − F̂/Ĝ, with F(t0) in raw double-double (core/dd.h: P_i from exact pieces
// within 3.01u²|P_i| (+ 2^-1070 for underflow), P_i² within 4u² with P's error carried,
// each double-double sum within 3.01u² of its result) and G = F'(t0) = 2·Σ s_i·p1_i·P_i in
// double within eG, lies within
//   |A|·e²/(|Ĝ| − eG) + εF/|Ĝ| + (|F̂| + εF)·eG/(|Ĝ|·(|Ĝ| − eG)) + u·|F̂/Ĝ|
// of t*: about 2^-90·|t| on an ordinary ray, so t1 decides the rounding where a full
// double-double solve would, at a fraction of its work. False: G not bounded away from 0
// (a grazing ray): the caller's full solve decides.
inline bool newton_step(const Ray& r, const Vec3d& c, const int (&sgn)[3], DD K, double t0, double e, Bounded& t) {
  constexpr double u = fp::unit_roundoff, uu = u * u;
  DD S{0, 0};
  double g = 0, eg = 0, gmag = 0, eS = 0, amag = 0;
  bool first = true;
  for (int i = 0; i < 3; ++i) {
    if (sgn[i] == 0) continue;
    const DD P = dd_add(two_sum(r.origin[i], -c[i]), two_prod(t0, r.dir[i]));
    const double p = P.hi, ep = 3.02 * uu * std::abs(p) + 0x1p-1070;
    const double dp = sgn[i] * r.dir[i] * p;
    g += dp;
    gmag += std::abs(dp);
    eg += std::abs(r.dir[i]) * (std::abs(P.lo) + ep);
    amag += r.dir[i] * r.dir[i];
    DD sq = dd_mul(P, P);
    eS += 4.01 * uu * std::abs(sq.hi) + (2 * std::abs(p) + ep) * ep;
    if (sgn[i] < 0) sq = dd_neg(sq);
    if (first) {
      S = sq;
      first = false;
    } else {
      S = dd_add(S, sq);
      eS += 3.02 * uu * std::abs(S.hi);
    }
  }
  const DD F = dd_sub(S, K);
  const double eF = (eS + 3.02 * uu * std::abs(F.hi) + 0x1p-1060) * (1 + 0x1p-50) + std::abs(F.lo);
  const double G = 2 * g, eG = (2 * eg + 2 * 3.01 * u * gmag) * (1 + 4 * u), aG = std::abs(G);
  if (!(aG > 2 * eG) || !std::isfinite(eF) || !std::isfinite(F.hi)) return false;
  const double A = amag * (1 + 4 * u);  // |Σ s_i·p1_i²| ≤ Σ p1_i²
  const double delta = F.hi / G;
  const double err = (A * e * e / (aG - eG) + eF / aG + (std::abs(F.hi) + eF) * eG / (aG * (aG - eG)) + u * std::abs(delta)) *
                     (1 + 16 * u);
  t = Bounded::exact(two_sum(t0, -delta));
  t.err = err;
  return std::isfinite(err);
}

inline bool ray_in_range(const Ray& r) {
  for (int i = 0; i < 3; ++i)
    if (!certified::in_certified_range(r.origin[i]) || !certified::in_certified_range(r.dir[i])) return false;
  return certified::in_certified_range(r.tmin) && (std::isinf(r.tmax) || certified::in_certified_range(r.tmax));
}

inline bool b_in_range(const B& x) {
  return certified::in_certified_range(x.v.hi) && x.err <= fp::certified_max<3>;
}
inline bool ray_in_range(const BRay& r) {
  if (!b_in_range(r.o.x) || !b_in_range(r.o.y) || !b_in_range(r.o.z)) return false;
  if (!b_in_range(r.d.x) || !b_in_range(r.d.y) || !b_in_range(r.d.z)) return false;
  return certified::in_certified_range(r.tmin) && (std::isinf(r.tmax) || certified::in_certified_range(r.tmax));
}

inline bool vec_in_range(const Vec3d& v) {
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
    if (x.is_exact_zero()) return;  // exactly on the bound: the closed condition holds
    const int s = x.sign();
    require_nonneg(s * orientation, s != 0);
  }
};

// Range test of t: tmin ≤ t ≤ tmax from the signs of t − tmin and tmax − t.
template <class R>
inline void check_range(const B& t, const R& r, Conditions& c) {
  c.nonneg(t - B::exact(r.tmin), 1);
  if (!std::isinf(r.tmax)) c.nonneg(B::exact(r.tmax) - t, 1);
}

// `fixed_axis` ≥ 0: the hit lies in the plane x[fixed_axis] = fixed_value (a double), so
// that coordinate is taken as it is (an axis-aligned plane at 0 would otherwise straddle 0).
template <class R>
inline bool round_outputs(const B& t, const R& r, Query q, Hit& h, int fixed_axis = -1, double fixed_value = 0) {
  if (!certified::decide_rounding(t, h.t)) return false;
  h.has = out::t;
  if (q.wants(out::point)) {
    // each coordinate P0_i + t·p1_i rounded to nearest, when the bound decides it
    for (int i = 0; i < 3; ++i) {
      if (i == fixed_axis) {
        h.point[i] = fixed_value + 0.0;  // no −0
        continue;
      }
      if (!certified::decide_rounding(point_coord(r, t, i), h.point[i])) return false;
    }
    h.has |= out::point;
  }
  return true;
}

// The axis a with n_b = n_c = 0 of an axis-aligned plane n·X + d = 0 whose x_a = −d/n_a is a
// double (then *value = it); −1 otherwise.
inline int axis_plane(const Vec3d& n, double d, double* value) {
  int axis = -1;
  for (int i = 0; i < 3; ++i)
    if (n[i] != 0) axis = axis == -1 ? i : 3;
  if (axis < 0 || axis > 2) return -1;
  const double x = -d / n[axis];
  if (!std::isfinite(x) || std::fma(x, n[axis], d) != 0 || (x == 0 && d != 0)) return -1;
  *value = x;
  return axis;
}

// Roots of A·t² + 2·Bc·t + C with D = Bc² − A·C, all bounded. Returns false when
// undecided; n = 0, 1 (exact tangency) or 2 roots in increasing order.
inline bool croots(const B& A, const B& Bc, const B& C, const B& D, int& n, B (&t)[2], bool& tangent) {
  tangent = false;
  n = 0;
  const int sa = A.sign();
  if (sa == 0) return false;  // A near 0: a root near infinity or the linear case; exact decides
  if (D.is_exact_zero()) {    // exactly tangent
    n = 1;
    t[0] = -Bc / A;
    tangent = true;
    return std::isfinite(t[0].err);
  }
  const int sd = D.sign();
  if (sd < 0) return true;
  if (sd == 0) return false;
  const B s = sqrt(D);
  if (!std::isfinite(s.err)) return false;
  const int sb = Bc.is_exact_zero() ? 1 : Bc.sign();
  if (sb == 0) return false;
  const B q = -(Bc + (sb > 0 ? s : -s));  // no cancellation: Bc and ±s of one sign
  const B r1 = q / A, r2 = C / q;
  if (!std::isfinite(r1.err) || !std::isfinite(r2.err)) return false;
  // (−Bc − sb·s)/A is the smaller root iff sb·sa > 0
  const bool r1_first = sb * sa > 0;
  t[0] = r1_first ? r1 : r2;
  t[1] = r1_first ? r2 : r1;
  n = 2;
  return true;
}

}  // namespace raycert::detail
