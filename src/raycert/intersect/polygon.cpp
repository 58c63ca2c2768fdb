// robust and certified tiers of the general planar polygon.
#include "raycert/intersect/polygon.h"

#include "raycert/core/fp_constants.h"

#include <algorithm>
#include <cmath>

#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"

namespace raycert {
using namespace detail;
namespace {

// robust: is the ray's origin in the closed polygon whose vertices are the rounded
// sheared vertices (the polygon projected along the ray)? Every decision is an exact
// sign of those coordinates or of an edge function a_x·b_y − a_y·b_x, so it is an exact
// point-in-polygon test of rounded data that polygons sharing vertices share.
bool sheared_inside(const Polygon& s, const Ray& r) {
  const Shear sh(r.dir);
  const std::size_t m = s.vertices.size();
  double x0, y0;
  sh.point(s.vertices[0] - r.origin, x0, y0);
  double ax = x0, ay = y0;
  bool inside = false;
  for (std::size_t i = 0; i < m; ++i) {
    double bx = x0, by = y0;
    if (i + 1 < m) sh.point(s.vertices[i + 1] - r.origin, bx, by);
    const bool above_a = ay > 0, above_b = by > 0;
    if (above_a != above_b) {
      // orient(a, b, origin) = a_x·b_y − a_y·b_x; zero: the origin is on the edge
      const int e = sign_of_products<2>({ax, by, ay, bx}, {1, -1});
      if (e == 0) return true;
      if (above_b ? e > 0 : e < 0) inside = !inside;
    } else if ((ax == 0 && ay == 0) ||
               (ay == 0 && by == 0 && std::min(ax, bx) <= 0 && 0 <= std::max(ax, bx))) {
      return true;  // the origin is a vertex, or on an edge lying along y = 0
    }
    ax = bx;
    ay = by;
  }
  return inside;
}

// The certified filter works on degree-5 polynomials: inputs with |x| ∈ [2^-150, 2^150]
// or 0 keep every double-double quantity inside Bounded's range.
bool in_filter_range(double x) {
  return fp::in_certified_range<5>(x);
}

bool ray_in_filter_range(const Ray& r) {
  for (int i = 0; i < 3; ++i)
    if (!in_filter_range(r.origin[i]) || !in_filter_range(r.dir[i])) return false;
  return in_filter_range(r.tmin) && (std::isinf(r.tmax) || in_filter_range(r.tmax));
}

// A bounded ray (a transformed polygon): the same range for the leading parts, and
// bounds no larger than it (the low parts are below the leading ones).
bool b_in_filter_range(const B& x) { return in_filter_range(x.v.hi) && x.err <= fp::certified_max<5>; }
bool ray_in_filter_range(const BRay& r) {
  for (int i = 0; i < 3; ++i)
    if (!b_in_filter_range(r.o[i]) || !b_in_filter_range(r.d[i])) return false;
  return in_filter_range(r.tmin) && (std::isinf(r.tmax) || in_filter_range(r.tmax));
}

}  // namespace

// ---------------------------------------------------------------------------------
namespace robust {

std::optional<Hit> intersect(const Polygon& s, const Ray& r, Query q, long* /*prim: none*/) {
  if (!sheared_inside(s, r)) return std::nullopt;
  // the plane through vertex 0 with the Newell normal (docs/guarantees.md, robust); a ray
  // in (or nearly in) the plane gets an infinite bound: a miss
  const TBound tb = plane_through_t(s.vertices[0], s.normal, s.normal_lo, s.normal_err, r);
  if (!robust_range(tb, r)) return std::nullopt;
  Hit h;
  h.t = tb.t;
  h.t_err = tb.err;
  h.has = out::t;
  if (q.wants(out::point)) robust_point(r, tb, h);
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  return h;
}

}  // namespace robust

// ---------------------------------------------------------------------------------
namespace certified {
namespace {

// Stage 1: a double with a running bound, |exact − v| ≤ e, propagated by first-order
// error analysis made exact: a·b − â·b̂ = â·β + b̂·α + α·β, each rounding ≤ u·|result|,
// plus 2^-1000 for underflow; the bound, a sum of at most five non-negative rounded
// terms, is inflated by (1 + 16u) to stay an upper bound.
struct EB {
  double v = 0, e = 0;
  static EB exact(double x) { return {x, 0}; }
  [[nodiscard]] int sign() const {
    if (!(std::abs(v) > e) || !std::isfinite(e)) return 0;
    return v > 0 ? 1 : -1;
  }
};
constexpr double grow = 1 + 16 * u, eta_ = 0x1p-1000;
EB operator+(EB a, EB b) {
  const double s = a.v + b.v;
  return {s, (a.e + b.e + u * std::abs(s) + eta_) * grow};
}
EB operator-(EB a) { return {-a.v, a.e}; }
EB operator-(EB a, EB b) { return a + (-b); }
EB operator*(EB a, EB b) {
  const double p = a.v * b.v;
  return {p, (std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e + u * std::abs(p) + eta_) * grow};
}
EB operator*(EB a, double b) { return a * EB::exact(b); }

// a − b for input doubles: exact as a double-double (stage 2), one rounding (stage 1)
B input_diff(const B*, double a, double b) { return B::exact(two_sum(a, -b)); }
EB input_diff(const EB*, double a, double b) {
  const double d = a - b;
  return {d, u * std::abs(d)};
}

// The ray's pieces in each stage: p1_c, and P0_c − v. For a Ray they are exact inputs (the
// difference exact in double-double, one rounding in stage 1); for a bounded ray, stage 2
// takes the bounded values and stage 1 their leading parts with the rest in the bound:
// |exact − hi| ≤ |lo| + err, the sum rounded up by the factor.
EB eb_of(const B& x) { return {x.v.hi, (std::abs(x.v.lo) + x.err) * (1 + 4 * u)}; }
template <class N>
N ray_dir(const N*, const Ray& r, int c) { return N::exact(r.dir[c]); }
B ray_dir(const B*, const BRay& r, int c) { return r.d[c]; }
EB ray_dir(const EB*, const BRay& r, int c) { return eb_of(r.d[c]); }
template <class N>
N origin_diff(const N* tag, const Ray& r, int c, double v) { return input_diff(tag, r.origin[c], v); }
B origin_diff(const B*, const BRay& r, int c, double v) { return r.o[c] - B::exact(v); }
EB origin_diff(const EB*, const BRay& r, int c, double v) { return eb_of(r.o[c]) - EB::exact(v); }

// Known to be exactly zero (stage 2 keeps exact zeros exact; stage 1 never claims it).
bool exact_zero(const B& x) { return x.is_exact_zero(); }
bool exact_zero(const EB& x) { return x.v == 0 && x.e == 0; }

// Tri-state answers: −1 decided false, 0 undecided, +1 decided true.
template <class N>
struct Decision {
  int range = 0, inside = 0;
  bool boundary = false;  // the point lies exactly on an edge or a vertex
  N num, den;  // t = num/den
};

// With s = P0 − V0, D = n·p1, N = −n·s, t = N/D, the hit point X satisfies
//   W := D·(X − V0) = D·s − (n·s)·p1 = n × (s × p1),
// and for each vertex D·(X − Vi) = W − D·(Vi − V0). In the projection (a, b), σ = sign(D):
//   tmin ≤ t ≤ tmax          ⟺ (N − tmin·D)·σ ≥ 0 and (tmax·D − N)·σ ≥ 0,            degree 3;
//   sign(X_b − Vi_b)         = sign(W_b − D·(Vi − V0)_b)·σ,                            degree 4;
//   sign(orient(Vi, Vj, X))  = sign(e_a·(D(X − Vi))_b − e_b·(D(X − Vi))_a)·σ, e = Vj − Vi, degree 5.
// The crossing-number test needs the sign of every vertex height and the edge function
// of every straddling edge (an edge counts when exactly one end lies above X and the
// crossing lies right of X: orient > 0 for an upward edge, < 0 for a downward one).
// D = n·p1 and N = −n·(P0 − V0), with s = P0 − V0.
template <class N, class R>
void plane_terms(const Polygon& s, const R& r, const N (&n)[3], const N (&d)[3], N (&sv)[3], N& num, N& den) {
  const N* tag = nullptr;
  den = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
  for (int c = 0; c < 3; ++c) sv[c] = origin_diff(tag, r, c, s.vertices[0][c]);
  num = -(n[0] * sv[0] + n[1] * sv[1] + n[2] * sv[2]);
}

template <class N, class R>
Decision<N> decide(const Polygon& s, const R& r, const N (&n)[3]) {
  Decision<N> out;
  const N* tag = nullptr;
  const N d[3] = {ray_dir(tag, r, 0), ray_dir(tag, r, 1), ray_dir(tag, r, 2)};
  N sv[3];
  plane_terms(s, r, n, d, sv, out.num, out.den);
  const int sigma = out.den.sign();
  if (sigma == 0) {
    // exactly parallel and off the plane: a miss; nearly parallel or in the plane: exact decides
    if (exact_zero(out.den) && out.num.sign() != 0) out.range = -1;
    return out;
  }
  const Vec3d& v0 = s.vertices[0];
  const int lo = (out.num - out.den * r.tmin).sign() * sigma;
  const int hi = std::isinf(r.tmax) ? 1 : (out.den * r.tmax - out.num).sign() * sigma;
  out.range = (lo < 0 || hi < 0) ? -1 : (lo == 0 || hi == 0 ? 0 : 1);
  if (out.range < 0) return out;

  const int k = s.axis, a = s.proj_x, b = s.proj_y;
  N sp[3];  // s × p1
  for (int c = 0; c < 3; ++c) {
    const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
    sp[c] = sv[c1] * d[c2] - sv[c2] * d[c1];
  }
  const N wa = n[b] * sp[k] - n[k] * sp[b];
  const N wb = n[k] * sp[a] - n[a] * sp[k];

  const std::size_t m = s.vertices.size();
  // A vertex exactly at the point's height (stage 2 knows exact zeros) counts as below it
  // (the half-open rule), which gives the right parity for points off the boundary; the
  // point is on the boundary when it is a vertex, lies on a straddling edge (orient = 0),
  // or on a horizontal edge at its height, and then it is inside (closed polygon).
  bool on_boundary = false;
  // height sign of D·(X − V)_b, with an exact zero as +1 (V not above X); 0: undecided
  auto height = [&](const N& rb_, bool& zero) {
    zero = exact_zero(rb_);
    return zero ? 1 : rb_.sign() * sigma;
  };
  N ra = wa, rb = wb;  // D·(X − Vi) in the projection, for the current vertex i (V0: W)
  bool zero_i = false;
  int hgt_i = height(rb, zero_i);
  if (hgt_i == 0) return out;
  auto side_a = [&](const N& ra_) { return exact_zero(ra_) ? 0 : ra_.sign() * sigma; };  // sign of X_a − V_a
  int ga_i = 2;  // not needed unless zero_i
  if (zero_i) {
    if (exact_zero(ra)) on_boundary = true;  // X is vertex 0
    else if ((ga_i = side_a(ra)) == 0) return out;
  }
  const int hgt_0 = hgt_i;
  const bool zero_0 = zero_i;
  const int ga_0 = ga_i;
  bool inside = false;
  for (std::size_t i = 0; i < m && !on_boundary; ++i) {
    const std::size_t j = i + 1 < m ? i + 1 : 0;
    N rja = wa, rjb = wb;
    if (j != 0) {
      rja = wa - out.den * input_diff(tag, s.vertices[j][a], v0[a]);
      rjb = wb - out.den * input_diff(tag, s.vertices[j][b], v0[b]);
    }
    bool zero_j = zero_0;
    int hgt_j = hgt_0, ga_j = ga_0;
    if (j != 0) {
      hgt_j = height(rjb, zero_j);
      if (hgt_j == 0) return out;
      if (zero_j) {
        if (exact_zero(rja)) { on_boundary = true; break; }  // X is vertex j
        if ((ga_j = side_a(rja)) == 0) return out;
      }
    }
    if (zero_i && zero_j && ga_i != ga_j) { on_boundary = true; break; }  // on a horizontal edge
    if (hgt_i != hgt_j) {  // the edge straddles the point's height
      const N ea = input_diff(tag, s.vertices[j][a], s.vertices[i][a]);
      const N eb = input_diff(tag, s.vertices[j][b], s.vertices[i][b]);
      const N orient = ea * rb - eb * ra;
      if (exact_zero(orient)) { on_boundary = true; break; }  // on the edge
      const int o = orient.sign() * sigma;
      if (o == 0) return out;  // near the edge
      const bool up = hgt_j < 0;  // Vj above X
      if (up ? o > 0 : o < 0) inside = !inside;
    }
    ra = rja;
    rb = rjb;
    hgt_i = hgt_j;
    zero_i = zero_j;
    ga_i = ga_j;
  }
  out.boundary = on_boundary;
  if (on_boundary) inside = true;
  out.inside = inside ? 1 : -1;
  return out;
}

template <class R>
Filtered polygon_filter(const Polygon& s, const R& r, Query q) {
  Filtered f;
  if (!s.filter_range || !ray_in_filter_range(r)) return f;
  // Stage 1, double with a running bound: decides most misses, and most hits' classification
  // (a bounded ray enters it by its leading parts, the rest in the bound: eb_of).
  bool classified = false;
  {
    EB n[3];
    for (int c = 0; c < 3; ++c) n[c] = {s.normal[c], (std::abs(s.normal_lo[c]) + s.normal_err[c]) * (1 + 4 * u)};
    const Decision<EB> d = decide(s, r, n);
    if (d.range < 0 || d.inside < 0) return {Verdict::miss, {}};
    classified = d.range > 0 && d.inside > 0;
  }
  if (classified && q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  // Stage 2, double-double: the classification where stage 1 left it open, and t.
  B n[3];
  for (int c = 0; c < 3; ++c) n[c] = B{{s.normal[c], s.normal_lo[c]}, s.normal_err[c]};
  B num, den;
  bool boundary = false;
  if (classified) {
    const B* tag = nullptr;
    const B d[3] = {ray_dir(tag, r, 0), ray_dir(tag, r, 1), ray_dir(tag, r, 2)};
    B sv[3];
    plane_terms(s, r, n, d, sv, num, den);
  } else {
    const Decision<B> d = decide(s, r, n);
    if (d.range < 0 || d.inside < 0) return {Verdict::miss, {}};
    if (d.range == 0 || d.inside == 0) return f;
    if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
    num = d.num;
    den = d.den;
    boundary = d.boundary;
  }
  Hit& h = f.hit;
  h.boundary = boundary;
  const B t = num / den;
  if (!round_outputs(t, r, q, h)) return f;
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  f.verdict = Verdict::hit;
  f.t = t;
  return f;
}

}  // namespace

Filtered filter(const Polygon& s, const Ray& r, Query q, long*) { return polygon_filter(s, r, q); }
Filtered filter(const Polygon& s, const BRay& r, Query q, long*) { return polygon_filter(s, r, q); }

}  // namespace certified
}  // namespace raycert
