// robust and certified tiers of the general planar polygon.
#include "raycert/intersect/polygon.h"

#include <algorithm>
#include <cmath>

#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"

namespace raycert {
using namespace detail;
namespace {

// t = N/D with N = n_exact·(V0 − P0), D = n_exact·p1, the exact Newell normal within
// normal_err of normal + normal_lo: the bound of patch_t (docs/guarantees.md, robust).
TBound polygon_t(const Polygon& s, const Ray& r) {
  CompensatedDot num, den;
  double dropped = 0, from_n = 0, from_n_den = 0;
  const Vec3d& v0 = s.vertices[0];
  for (int i = 0; i < 3; ++i) {
    const DD sd = two_sum(v0[i], -r.origin[i]);
    num.add(s.normal[i], sd.hi);
    num.add(s.normal[i], sd.lo);
    num.add(s.normal_lo[i], sd.hi);
    dropped += std::abs(s.normal_lo[i] * sd.lo);
    from_n += s.normal_err[i] * (std::abs(sd.hi) + std::abs(sd.lo));
    den.add(s.normal[i], r.dir[i]);
    den.add(s.normal_lo[i], r.dir[i]);
    from_n_den += s.normal_err[i] * std::abs(r.dir[i]);
  }
  const double nv = num.value(), dv = den.value();
  const double en = (num.bound(nv) + dropped * (1 + 4 * u) + from_n) * (1 + 4 * u);
  const double ed = (den.bound(dv) + from_n_den) * (1 + 4 * u);
  return finish(nv, dv, en, ed);
}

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
  const double a = std::abs(x);
  return a == 0 || (a >= 0x1p-150 && a <= 0x1p150);
}

bool ray_in_filter_range(const Ray& r) {
  for (int i = 0; i < 3; ++i)
    if (!in_filter_range(r.origin[i]) || !in_filter_range(r.dir[i])) return false;
  return in_filter_range(r.tmin) && (std::isinf(r.tmax) || in_filter_range(r.tmax));
}

}  // namespace

// ---------------------------------------------------------------------------------
namespace robust {

std::optional<Hit> intersect(const Polygon& s, const Ray& r, Query q) {
  if (!sheared_inside(s, r)) return std::nullopt;
  const TBound tb = polygon_t(s, r);  // a ray in (or nearly in) the plane: infinite bound, a miss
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

// With s = P0 − V0, D = n·p1, N = −n·s, t = N/D, the hit point X satisfies
//   W := D·(X − V0) = D·s − (n·s)·p1 = n × (s × p1),
// and for each vertex, D·(X − Vi) = W − D·(Vi − V0). In the projection (a, b):
//   sign(X_b − Vi_b)         = sign(W_b − D·c_ib)·σ,                 σ = sign(D), degree 4;
//   sign(orient(Vi, Vj, X))  = sign(e_a·(D(X − Vi))_b − e_b·(D(X − Vi))_a)·σ, e = Vj − Vi, degree 5.
// The crossing-number test needs the sign of every vertex height and the edge function
// of every straddling edge; all are decided or the ray goes to exact.
Filtered filter(const Polygon& s, const Ray& r, Query q) {
  Filtered f;
  if (!s.filter_range || !ray_in_filter_range(r)) return f;
  BV n{B{{s.normal.x, s.normal_lo.x}, s.normal_err.x}, B{{s.normal.y, s.normal_lo.y}, s.normal_err.y},
             B{{s.normal.z, s.normal_lo.z}, s.normal_err.z}};
  const BV d = bv(r.dir);
  const B den = bdot(n, d);
  const int sigma = den.sign();
  if (sigma == 0) return f;  // parallel or nearly: exact decides (also a ray in the plane)
  const Vec3d& v0 = s.vertices[0];
  BV sv = bv_diff(r.origin, v0);
  const B t = -bdot(n, sv) / den;
  Conditions c;
  check_range(t, r, c);
  if (c.failed) return {Verdict::miss, {}};

  const int k = s.axis, a = s.proj_x, b = s.proj_y;
  BV sp = bcross(sv, d);
  const B wa = n[b] * sp[k] - n[k] * sp[b];
  const B wb = n[k] * sp[a] - n[a] * sp[k];

  const std::size_t m = s.vertices.size();
  // D·(X − Vi) in the projection, for the current vertex i
  B ra = wa, rb = wb;
  int hi = rb.sign() * sigma;  // sign(X_b − Vi_b)
  if (hi == 0) return f;
  const int h0 = hi;
  bool inside = false;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = i + 1 < m ? i + 1 : 0;
    B rja = wa, rjb = wb;
    if (j != 0) {
      const B ca = B::exact(two_sum(s.vertices[j][a], -v0[a]));
      const B cb = B::exact(two_sum(s.vertices[j][b], -v0[b]));
      rja = wa - den * ca;
      rjb = wb - den * cb;
    }
    const int hj = j == 0 ? h0 : rjb.sign() * sigma;
    if (hj == 0) return f;
    if (hi != hj) {  // the edge straddles the point's height
      const B ea = B::exact(two_sum(s.vertices[j][a], -s.vertices[i][a]));
      const B eb = B::exact(two_sum(s.vertices[j][b], -s.vertices[i][b]));
      const int o = (ea * rb - eb * ra).sign() * sigma;
      if (o == 0) return f;              // on or near the edge
      const bool up = hj < 0;            // Vj above X
      if (up ? o > 0 : o < 0) inside = !inside;
    }
    ra = rja;
    rb = rjb;
    hi = hj;
  }
  if (!inside) return {Verdict::miss, {}};
  if (c.undecided) return f;
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Hit& h = f.hit;
  if (!round_outputs(t, r, q, h)) return f;
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  f.verdict = Verdict::hit;
  return f;
}

}  // namespace certified
}  // namespace raycert
