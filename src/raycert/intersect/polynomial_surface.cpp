// The tiers of the surfaces whose equation along the ray is a polynomial of degree above 2:
// the torus (intersect/torus.h) and the algebraic surface (intersect/algebraic.h). fast's
// algebraic surface, robust and the certified filter of both; the polynomial itself is
// intersect/polynomial_along.h's, on each tier's number type.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "raycert/core/dd.h"
#include "raycert/core/fp_constants.h"
#include "raycert/intersect/algebraic.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/revolution.h"
#include "raycert/intersect/torus.h"
#include "raycert/roots/polynomial.h"
#include "raycert/roots/quadratic.h"

namespace raycert {
namespace {

constexpr double u = fp::unit_roundoff;
constexpr double inf = std::numeric_limits<double>::infinity();

// x rounded down / up: the double below / above fl(x) bounds x, fl being within half an ulp
double below(double x) { return std::isinf(x) ? x : std::nextafter(x, -inf); }
double above(double x) { return std::isinf(x) ? x : std::nextafter(x, inf); }

// The change of variable t = t0 + s: the origin moved to the ray's point nearest the
// object-space origin (the torus's centre), so that the polynomial's coefficients are those
// of a nearby origin whatever the ray's.
double shift(const Vec3d& o, const Vec3d& d) {
  const double t0 = -dot(o, d) / dot(d, d);
  return std::isfinite(t0) ? t0 : 0.0;
}

int degree_of(const Torus&) { return 4; }
int degree_of(const Algebraic& s) { return s.degree; }

// The polynomial in s on number type N, origin o + t0·d formed in N.
template <class N>
void along(const Torus& s, const N (&o)[3], const N (&d)[3], std::vector<N>& c) {
  N k[5];
  torus_along(s, o, d, k);
  c.assign(k, k + 5);
}
template <class N>
void along(const Algebraic& s, const N (&o)[3], const N (&d)[3], std::vector<N>& c) {
  algebraic_along(s.terms, s.degree, o, d, c);
}

// The outputs at a hit in double from the point (robust and certified promise no bound on
// the normal and [u,v] beyond the point's).
void shape_outputs(const Torus& s, const Vec3d& p, Query q, Hit& h) { torus_normal_uv(s, p, q, h); }
void shape_outputs(const Algebraic& s, const Vec3d& p, Query q, Hit& h) {
  if (!q.wants(out::normal)) return;
  const double x[3] = {p.x, p.y, p.z};
  double g[3];
  algebraic_gradient(s.terms, x, g);
  const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  h.normal = {g[0] / l, g[1] / l, g[2] / l};
  h.has |= out::normal;
}

// A miss of the torus decided in plain double before anything else (robust, certified): the ray's line
// passes farther than a + b from the centre (|P0 × p1|² > |p1|²(a + b)², the errors bounded as
// for the sphere: each component of the computed cross product within 2u·F·Dm·(1 + 4u) +
// 2^-1070 of the exact one, F, Dm the largest |P0_i|, |p1_i|), or it runs parallel to the
// slab |z| ≤ b outside it.
bool torus_clear_miss(const Torus& s, const Ray& r) {
  if (r.dir.z == 0 && std::abs(r.origin.z) > s.minor) return true;
  const Vec3d w = cross(r.origin, r.dir);
  const double F = std::max({std::abs(r.origin.x), std::abs(r.origin.y), std::abs(r.origin.z)});
  const double Dm = std::max({std::abs(r.dir.x), std::abs(r.dir.y), std::abs(r.dir.z)});
  const double ew = 4 * u * F * Dm * (1 + 8 * u) + 0x1p-1070;
  double lo = 0;
  for (int i = 0; i < 3; ++i) {
    const double a = std::abs(w[i]) - ew;
    if (a > 0) lo += a * a;
  }
  const double R = above(s.major + s.minor);
  const double hi = dot(r.dir, r.dir) * (R * R);
  return std::isfinite(lo) && std::isfinite(hi) && lo * (1 - 8 * u) > hi * (1 + 8 * u);
}

template <class S>
constexpr bool is_solid = std::is_same_v<S, Torus>;

}  // namespace

// --- fast: the algebraic surface ------------------------------------------------------
namespace fast {

int algebraic_roots(const AlgebraicT<double>& s, const Ray& r, double* t, int* mult) {
  const double t0 = shift(r.origin, r.dir);
  const double o[3] = {r.origin.x + t0 * r.dir.x, r.origin.y + t0 * r.dir.y, r.origin.z + t0 * r.dir.z},
               d[3] = {r.dir.x, r.dir.y, r.dir.z};
  std::vector<double> c;
  algebraic_along(s.s.terms, s.s.degree, o, d, c);
  if (std::all_of(c.begin(), c.end(), [](double x) { return x == 0; })) return -1;
  const auto rr = roots::real_roots(c.data(), s.s.degree, r.tmin - t0, r.tmax - t0);
  int n = 0;
  for (int k = 0; k < rr.n; ++k) {
    const double tk = t0 + rr.t[k];
    if (!in_range(tk, r.tmin, r.tmax)) continue;
    mult[n] = rr.mult[k];
    t[n++] = tk;
  }
  return n;
}

void algebraic_outputs(const AlgebraicT<double>& s, const Ray& r, Query q, Hit& h) {
  if (!q.wants(out::point) && !q.wants(out::normal)) return;
  const Vec3d p = r.origin + h.t * r.dir;
  if (q.wants(out::point)) {
    h.point = p;
    h.has |= out::point;
  }
  shape_outputs(s.s, p, q, h);
}

std::optional<Hit> intersect(const AlgebraicT<double>& s, const Ray& r, Query q, long*) {
  double t[2 * roots::max_degree];
  int m[2 * roots::max_degree];
  const int n = algebraic_roots(s, r, t, m);
  if (n == 0) return std::nullopt;
  Hit h;
  h.t = n < 0 ? r.tmin : t[0];
  h.degenerate = n < 0;
  h.has = out::t;
  algebraic_outputs(s, r, q, h);
  return h;
}

Crossings crossings(const AlgebraicT<double>& s, const Ray& r, Query q) {
  double t[2 * roots::max_degree];
  int m[2 * roots::max_degree];
  const int n = algebraic_roots(s, r, t, m);
  if (n < 0) return single_crossing(intersect(s, r, q));
  Crossings x;
  for (int k = 0; k < n; ++k) {
    Hit h;
    h.t = t[k];
    h.has = out::t;
    algebraic_outputs(s, r, q, h);
    x.events.push_back({h, m[k] % 2 == 0 ? EventKind::touch : EventKind::cross, -1});
  }
  return x;
}

}  // namespace fast

// --- robust ---------------------------------------------------------------------------
namespace robust {
namespace {

struct Solved {
  double t0 = 0;
  roots::Poly p;  // the polynomial in s with its bounds
  roots::PolyRoots<2 * roots::max_degree> rr;
  bool zero = false;  // the polynomial is exactly 0: the ray lies in the surface
};

template <class S>
Solved solve(const S& s, const Ray& r) {
  Solved out;
  out.t0 = shift(r.origin, r.dir);
  const RunErr t0{out.t0, 0};
  RunErr o[3], d[3];
  for (int i = 0; i < 3; ++i) {
    d[i] = {r.dir[i], 0};
    o[i] = RunErr{r.origin[i], 0} + t0 * d[i];
  }
  std::vector<RunErr> c;
  along(s, o, d, c);
  const int n = degree_of(s);
  double a[roots::max_degree + 1], e[roots::max_degree + 1];
  bool zero = true;
  for (int k = 0; k <= n; ++k) {
    a[k] = c[std::size_t(k)].v;
    e[k] = c[std::size_t(k)].e;
    zero = zero && a[k] == 0 && e[k] == 0;
  }
  out.zero = zero;
  if (zero) return out;
  out.p.d = n;
  std::copy(a, a + n + 1, out.p.a);
  std::copy(e, e + n + 1, out.p.e);
  out.rr = roots::real_roots(a, n, below(r.tmin - out.t0), above(r.tmax - out.t0), e);
  return out;
}

Hit hit_at(double t, double err, const Ray& r, Query q) {
  Hit h;
  h.t = t;
  h.t_err = err;
  h.has = out::t;
  if (q.wants(out::point) || q.wants(out::normal) || q.wants(out::uv)) {
    double e = 0;
    for (int i = 0; i < 3; ++i) {
      const double td = t * r.dir[i];
      h.point[i] = r.origin[i] + td;
      e = std::max(e, std::abs(r.dir[i]) * err + u * (std::abs(td) + std::abs(h.point[i])));
    }
    h.point_err = e * (1 + 8 * u);
    if (q.wants(out::point)) h.has |= out::point;
  }
  return h;
}

// Root k of the solved polynomial as t with its bound: t = t0 + s rounded (u·|t| more).
void root_t(const Solved& so, int k, double& t, double& err) {
  t = so.t0 + so.rr.t[k];
  err = (so.rr.err[k] + (so.t0 == 0 ? 0.0 : u * std::abs(t))) * (1 + 4 * u);
}

template <class S>
std::optional<Hit> first(const S& s, const Ray& r, Query q) {
  if constexpr (std::is_same_v<S, Torus>)
    if (torus_clear_miss(s, r)) return std::nullopt;  // a miss costs no polynomial
  const Solved so = solve(s, r);
  if (so.zero) {
    Hit h = hit_at(r.tmin, 0, r, q);
    h.degenerate = true;
    shape_outputs(s, h.point, q, h);
    return h;
  }
  for (int k = 0; k < so.rr.n; ++k) {
    double t, err;
    root_t(so, k, t, err);
    if (!std::isfinite(err)) return std::nullopt;
    if (t > r.tmax) return std::nullopt;
    if (t - err < r.tmin) continue;  // conservative against tmin, as every robust tier
    Hit h = hit_at(t, err, r, q);
    shape_outputs(s, h.point, q, h);
    return h;
  }
  return std::nullopt;
}

template <class S>
Crossings all(const S& s, const Ray& r, Query q) {
  const Solved so = solve(s, r);
  Crossings x;
  x.solid = is_solid<S>;
  if (so.zero) return single_crossing(first(s, r, q));
  // a solid's inside at tmin: T(P(tmin)) ≤ 0, at s = tmin − t0
  if constexpr (is_solid<S>) x.inside_at_tmin = roots::evaluate(so.p, r.tmin - so.t0).v <= 0;
  for (int k = 0; k < so.rr.n; ++k) {
    double t, err;
    root_t(so, k, t, err);
    if (!std::isfinite(err) || t > r.tmax) break;
    if (t - err < r.tmin) continue;
    Hit h = hit_at(t, err, r, q);
    shape_outputs(s, h.point, q, h);
    // the kind from the signs of the polynomial at the bracket's ends (as certified and exact
    // take it: the sign just below and just above the root)
    const double before = roots::evaluate(so.p, so.rr.lo[k]).v, after = roots::evaluate(so.p, so.rr.hi[k]).v;
    EventKind kind;
    if ((before < 0) == (after < 0)) kind = EventKind::touch;
    else if constexpr (is_solid<S>) kind = after < 0 ? EventKind::enter : EventKind::leave;
    else kind = EventKind::cross;
    x.events.push_back({h, kind, -1});
  }
  return x;
}

}  // namespace

std::optional<Hit> intersect(const Torus& s, const Ray& r, Query q, long*) { return first(s, r, q); }
std::optional<Hit> intersect(const Algebraic& s, const Ray& r, Query q, long*) { return first(s, r, q); }
Crossings crossings(const Torus& s, const Ray& r, Query q) { return all(s, r, q); }
Crossings crossings(const Algebraic& s, const Ray& r, Query q) { return all(s, r, q); }

}  // namespace robust

// --- the surface of revolution: fast and robust ----------------------------------------
namespace {

// One root of one piece along the ray: t with its bound, the piece and s, and whether it
// touches (a root of even multiplicity, or a horizontal ray's double t).
struct RevRoot {
  double t, err;
  int piece;
  double s;
  bool touch;
};

// The roots of every piece in [tmin, tmax], increasing; `bounded` takes the coefficients'
// rounding into account (robust), else they are taken as exact (fast). A root within its
// bound of a joint is kept on one piece only.
std::vector<RevRoot> revolution_roots(const SurfaceOfRevolution& S, const Ray& r, bool bounded) {
  std::vector<RevRoot> out;
  const double t0 = shift(r.origin, r.dir);
  RunErr o[3], d[3];
  for (int i = 0; i < 3; ++i) {
    d[i] = {r.dir[i], 0};
    o[i] = RunErr{r.origin[i], 0} + RunErr{t0, 0} * d[i];
  }
  const RayConic<RunErr> q = ray_conic(o, d);
  const double z1 = r.dir.z;
  for (int k = 0; k < S.pieces(); ++k) {
    RunErr Z[4], R[4];
    bezier_power(S, k, 1, Z);
    bezier_power(S, k, 0, R);
    double a[7], e[7];
    int deg;
    if (z1 != 0) {
      RunErr c7[7];
      revolution_along(S, k, q, c7);
      // fast: a nominal 4u·|a_i| instead of the bound, so that a pole's double root (every ray
      // through a pole has one) is found as a cluster rather than lost as a complex pair
      for (int i = 0; i < 7; ++i) {
        a[i] = c7[i].v;
        e[i] = bounded ? c7[i].e : 4 * u * std::abs(c7[i].v);
      }
      deg = 6;
    } else {
      // horizontal: z(s) = z0
      for (int i = 0; i < 4; ++i) {
        const RunErr c = i == 0 ? Z[0] - o[2] : Z[i];
        a[i] = c.v;
        e[i] = bounded ? c.e : 4 * u * std::abs(c.v);
      }
      deg = 3;
    }
    bool zero = true;
    for (int i = 0; i <= deg; ++i) zero = zero && a[i] == 0 && e[i] == 0;
    if (zero) continue;  // the ray lies in the surface along this piece: robust does not report it
    // a root at a joint or an end (s = 0 or 1, often a double root: a pole) is found in a
    // slightly wider range, then kept where s lies in [0, 1] within its bound
    const auto rr = roots::real_roots(a, deg, -0x1p-20, 1 + 0x1p-20, e);
    for (int j = 0; j < rr.n; ++j) {
      const double es = rr.err[j];
      if (bounded && (rr.t[j] + es < 0 || rr.t[j] - es > 1)) continue;
      // t from the root itself (a root just outside [0, 1] is the adjacent piece's hit, within
      // the bound: clamping s would move t by more than the bound); s clamped for the normal
      const double sj = std::clamp(rr.t[j], 0.0, 1.0);
      double pr, pz, dr, dz;
      profile_at(S, k, rr.t[j], pr, pz, dr, dz);
      const double ev = bounded ? 8 * u * (std::abs(pz) + 4 * (std::abs(Z[3].v) + std::abs(Z[2].v) + std::abs(Z[1].v) + std::abs(Z[0].v))) : 0.0;
      if (z1 != 0) {
        // t' = (z(s) − z0')/z1; |Δz| ≤ max|z'|·|Δs| + the evaluation's rounding
        const double dzmax = std::abs(dz) + 6 * (std::abs(Z[3].v) + std::abs(Z[2].v)) * es;
        double tp = (pz - o[2].v) / z1;
        double t = t0 + tp;
        double err = bounded ? ((dzmax * es + ev + o[2].e + u * std::abs(pz - o[2].v)) / std::abs(z1) +
                                u * (std::abs(tp) + std::abs(t))) * (1 + 8 * u)
                             : 0.0;
        // Through z the error is amplified by 1/|z1|: a ray close to horizontal is better
        // served by r, the root of b·t'² + 2e·t' + f − r(s)² = 0 on the same side (both
        // contain the exact t, so robust keeps the root whose bound meets the z-interval and
        // is smaller); fast takes the nearer root when |dr/dt| exceeds |z1|.
        if (std::abs(pr) > 0) {
          const double drmax = std::abs(dr) + 6 * (std::abs(R[3].v) + std::abs(R[2].v)) * es;
          const double er2 = bounded ? (2 * std::abs(pr) * (drmax * es + ev) + 4 * u * pr * pr) * (1 + 8 * u) : 0.0;
          const RunErr C = q.f - RunErr{pr * pr, er2};
          const roots::QuadraticRoots qr = roots::solve(q.b.v, q.e.v, C.v, bounded ? q.b.e : 0, bounded ? q.e.e : 0,
                                                        bounded ? C.e : 0);
          const double drdt = std::abs(q.b.v * tp + q.e.v) / std::abs(pr);
          if (!bounded) {
            if (drdt > std::abs(z1) && qr.n > 0) {
              int best = 0;
              for (int m2 = 1; m2 < qr.n; ++m2)
                if (std::abs(t0 + qr.t[m2] - t) < std::abs(t0 + qr.t[best] - t)) best = m2;
              t = t0 + qr.t[best];
            }
          } else {
            int meets = 0;
            double tr = 0, er = 0;
            for (int m2 = 0; m2 < qr.n; ++m2) {
              const double c = t0 + qr.t[m2], ec = (qr.err[m2] + u * std::abs(c)) * (1 + 4 * u);
              if (std::isfinite(ec) && std::abs(c - t) <= ec + err) {
                ++meets;
                tr = c;
                er = ec;
              }
            }
            if (meets == 1 && er < err) {
              t = tr;
              err = er;
            }
          }
        }
        // on the axis (a pole) K* = …·r(s)² counts the one crossing twice
        const bool pole = std::abs(pr) <= 0x1p-40 * (std::abs(R[0].v) + std::abs(R[1].v) + std::abs(R[2].v) + std::abs(R[3].v));
        const int m = pole && rr.mult[j] % 2 == 0 ? rr.mult[j] / 2 : rr.mult[j];
        out.push_back({t, err, k, sj, m % 2 == 0});
      } else {
        // b·t'² + 2e·t' + f − r(s)² = 0, r(s)² known to within 2|r|·|Δr| + …
        const double drmax = std::abs(dr) + 6 * (std::abs(R[3].v) + std::abs(R[2].v)) * es;
        const double er2 = bounded ? (2 * std::abs(pr) * (drmax * es + ev) + 4 * u * pr * pr) * (1 + 8 * u) : 0.0;
        const RunErr C = q.f - RunErr{pr * pr, er2};
        const roots::QuadraticRoots qr = roots::solve(q.b.v, q.e.v, C.v, bounded ? q.b.e : 0, bounded ? q.e.e : 0,
                                                      bounded ? C.e : 0);
        for (int m = 0; m < qr.n; ++m) {
          const double t = t0 + qr.t[m];
          out.push_back({t, bounded ? (qr.err[m] + u * std::abs(t)) * (1 + 4 * u) : 0.0, k, sj,
                         qr.near_tangent || rr.mult[j] % 2 == 0});
        }
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const RevRoot& x, const RevRoot& y) { return x.t < y.t; });
  // a joint met from both pieces: s near 1 on piece k and near 0 on piece k + 1, the same t
  std::vector<RevRoot> kept;
  for (const RevRoot& x : out) {
    if (!kept.empty()) {
      const RevRoot& p = kept.back();
      const bool joint = std::abs(p.piece - x.piece) == 1 && (std::min(p.s, x.s) < 1e-6) && (std::max(p.s, x.s) > 1 - 1e-6);
      if (joint && std::abs(p.t - x.t) <= p.err + x.err + 1e-9 * (1 + std::abs(x.t))) {
        // one event; it crosses iff the pieces leave the joint on opposite sides of the ray's
        // rz direction (the exact tier's joint rule, in double)
        const int k = std::min(p.piece, x.piece);
        const auto& J = S.control(k + 1, 0);
        bool crosses = true;
        if (J[0] != 0) {
          auto away = [&](int step) {
            for (int i = 1; i <= 3; ++i) {
              const auto& c = S.profile[std::size_t(3 * (k + 1) + step * i)];
              if (c != J) return std::array<double, 2>{c[0] - J[0], c[1] - J[1]};
            }
            return std::array<double, 2>{0, 0};
          };
          const double rdr = q.e.v + q.b.v * (x.t - t0);
          auto side = [&](const std::array<double, 2>& v) {
            const double w = rdr * v[1] - z1 * J[0] * v[0];
            return w > 0 ? 1 : (w < 0 ? -1 : 0);
          };
          crosses = side(away(-1)) * side(away(1)) < 0;
        }
        kept.back().touch = !crosses;
        continue;
      }
    }
    kept.push_back(x);
  }
  std::vector<RevRoot> in;
  for (const RevRoot& x : kept)
    if ((bounded ? x.t - x.err >= r.tmin : x.t >= r.tmin) && x.t <= r.tmax && std::isfinite(x.err)) in.push_back(x);
  return in;
}

Hit revolution_hit(const SurfaceOfRevolution& S, const Ray& r, Query q, const RevRoot& x) {
  Hit h = robust::hit_at(x.t, x.err, r, q);
  if (q.wants(out::normal) || q.wants(out::uv)) {
    const double p[3] = {h.point.x, h.point.y, h.point.z};
    if (q.wants(out::normal)) {
      double n[3];
      revolution_normal(S, x.piece, x.s, p, n);
      h.normal = {n[0], n[1], n[2]};
      h.has |= out::normal;
    }
    if (q.wants(out::uv)) {
      revolution_uv(S, x.piece, x.s, p, h.u, h.v);
      h.has |= out::uv;
    }
  }
  return h;
}

Crossings revolution_crossings(const SurfaceOfRevolution& S, const Ray& r, Query q, bool bounded) {
  Crossings x;
  for (const RevRoot& rt : revolution_roots(S, r, bounded))
    x.events.push_back({revolution_hit(S, r, q, rt), rt.touch ? EventKind::touch : EventKind::cross, -1});
  return x;
}

}  // namespace

namespace fast {
std::optional<Hit> intersect(const RevolutionT<double>& s, const Ray& r, Query q, long*) {
  const auto roots = revolution_roots(s.s, r, false);
  if (roots.empty()) return std::nullopt;
  Hit h = revolution_hit(s.s, r, q, roots.front());
  h.t_err = 0;
  h.point_err = 0;
  return h;
}
Crossings crossings(const RevolutionT<double>& s, const Ray& r, Query q) { return revolution_crossings(s.s, r, q, false); }
}  // namespace fast

namespace robust {
std::optional<Hit> intersect(const SurfaceOfRevolution& s, const Ray& r, Query q, long*) {
  const auto roots = revolution_roots(s, r, true);
  if (roots.empty()) return std::nullopt;
  return revolution_hit(s, r, q, roots.front());
}
Crossings crossings(const SurfaceOfRevolution& s, const Ray& r, Query q) { return revolution_crossings(s, r, q, true); }
}  // namespace robust

// --- certified ------------------------------------------------------------------------
namespace certified {
namespace {
using detail::B;

// Inputs for which every double-double quantity of a polynomial of total degree `deg` in
// them stays inside [2^-750, 2^750] (fp_constants.h's headroom).
bool in_range_for(double x, int deg) {
  if (x == 0) return true;
  if (!std::isfinite(x)) return false;
  const int e = std::ilogb(x), lim = int(fp::certified_headroom) / (deg + 1);
  return e >= -lim && e <= lim;
}
bool b_in_range_for(const B& x, int deg) { return in_range_for(x.v.hi, deg) && x.err <= std::ldexp(1.0, int(fp::certified_headroom) / (deg + 1)); }

bool shape_in_range(const Torus& s) { return in_range_for(s.major, 5) && in_range_for(s.minor, 5); }
bool shape_in_range(const Algebraic& s) {
  for (const AlgebraicTerm& t : s.terms)
    if (!in_range_for(t.a, 1)) return false;
  return true;
}
int range_degree(const Torus&) { return 5; }
int range_degree(const Algebraic& s) { return s.degree + 1; }

template <class S>
bool ray_ok(const S& s, const Ray& r) {
  const int g = range_degree(s);
  for (int i = 0; i < 3; ++i)
    if (!in_range_for(r.origin[i], g) || !in_range_for(r.dir[i], g)) return false;
  return in_range_for(r.tmin, g) && (std::isinf(r.tmax) || in_range_for(r.tmax, g));
}
template <class S>
bool ray_ok(const S& s, const BRay& r) {
  const int g = range_degree(s);
  for (int i = 0; i < 3; ++i)
    if (!b_in_range_for(r.o[i], g) || !b_in_range_for(r.d[i], g)) return false;
  return in_range_for(r.tmin, g) && (std::isinf(r.tmax) || in_range_for(r.tmax, g));
}

Vec3d hi_origin(const Ray& r) { return r.origin; }
Vec3d hi_dir(const Ray& r) { return r.dir; }
Vec3d hi_origin(const BRay& r) { return {r.o.x.v.hi, r.o.y.v.hi, r.o.z.v.hi}; }
Vec3d hi_dir(const BRay& r) { return {r.d.x.v.hi, r.d.y.v.hi, r.d.z.v.hi}; }

// One root along the ray, decided: t enclosed in double-double, the sign of the polynomial
// just below and just above it (equal: a touch).
struct CRoot {
  B t;
  int before = 0, after = 0;
  int mult = 1;
};

struct CSolved {
  bool decided = false;
  bool zero = false;  // exactly 0: the ray lies in the surface
  std::vector<B> c;   // the polynomial in s, bounded
  double t0 = 0;
  int n = 0;
  CRoot root[2 * roots::max_degree];
};

B horner(const std::vector<B>& c, const B& x) {
  B acc = c.back();
  for (std::size_t k = c.size() - 1; k-- > 0;) acc = acc * x + c[k];
  return acc;
}

// |s* − x| ≤ |p(x)| / min|p'| over the hull of x and the bracket (the mean value theorem);
// ∞ when p' may vanish there.
double newton_bound(const roots::Poly& p, const B& px, double x, double lo, double hi) {
  const double L = std::min(lo, x), H = std::max(hi, x);
  const double cc = L / 2 + H / 2;
  const double w = above(std::max(cc - L, H - cc)) * (1 + 4 * u);
  const roots::Poly dp = roots::derivative(p);
  const roots::PolyEval ev = roots::evaluate(dp, cc);
  double m2 = 0, pw = 1;
  const double r = (std::abs(cc) + w) * (1 + 2 * u);
  for (int i = 2; i <= p.d; ++i) {
    m2 += double(i) * double(i - 1) * (std::abs(p.a[i]) + p.e[i]) * pw;
    pw *= r;
  }
  m2 *= 1 + 8 * roots::max_degree * u;
  const double m = (std::abs(ev.v) - ev.b - m2 * w * (1 + 4 * u)) * (1 - 8 * u);
  if (!(m > 0) || !std::isfinite(m)) return inf;
  const double num = (std::abs(px.v.hi) + std::abs(px.v.lo) + px.err) * (1 + 4 * u);
  return num / m * (1 + 4 * u);
}

// The roots in [tmin, tmax] (only the first when `first_only`), decided, or not.
template <class S, class R>
void solve(const S& s, const R& r, bool first_only, CSolved& out) {
  out.decided = false;
  if (!shape_in_range(s) || !ray_ok(s, r)) return;
  const Vec3d ho = hi_origin(r), hd = hi_dir(r);
  out.t0 = shift(ho, hd);
  if (!in_range_for(out.t0, range_degree(s))) out.t0 = 0;
  const B t0 = B::exact(out.t0);
  B o[3], d[3];
  const detail::BV ov = detail::origin_of(r), dv = detail::dir_of(r);
  for (int i = 0; i < 3; ++i) {
    d[i] = dv[i];
    o[i] = ov[i] + t0 * d[i];
  }
  along(s, o, d, out.c);
  const int n = degree_of(s);
  roots::Poly p;
  p.d = n;
  bool zero = true;
  for (int k = 0; k <= n; ++k) {
    const B& ck = out.c[std::size_t(k)];
    p.a[k] = ck.v.hi;
    p.e[k] = ((std::abs(ck.v.lo) + ck.err) * (1 + 4 * u)) + (ck.err == 0 && ck.v.lo == 0 ? 0.0 : 0x1p-1074);
    if (!std::isfinite(p.a[k]) || !std::isfinite(p.e[k])) return;
    zero = zero && ck.is_exact_zero();
  }
  if (zero) {
    out.zero = true;
    out.decided = true;
    return;
  }
  const auto rr = roots::real_roots(p.a, n, below(r.tmin - out.t0), above(r.tmax - out.t0), p.e);
  if (rr.gave_up) return;
  out.n = 0;
  for (int k = 0; k < rr.n; ++k) {
    if (rr.cluster[k]) return;  // a near-multiple root the doubles cannot resolve
    CRoot cr;
    if (rr.mult[k] > 1 || (rr.lo[k] == rr.hi[k] && horner(out.c, B::exact(rr.t[k])).is_exact_zero())) {
      // an exact root at a double s_k: t = t0 + s_k exactly (two doubles' sum in double-double)
      const double sk = rr.t[k];
      cr.mult = rr.mult[k];
      cr.t = t0 + B::exact(sk);
      if (sk == 0) {
        // s^m divides p: the signs around 0 are those of c_m (after) and (−1)^m·c_m (before)
        const int sm = out.c[std::size_t(cr.mult)].sign();
        if (sm == 0) return;
        cr.after = sm;
        cr.before = cr.mult % 2 == 0 ? sm : -sm;
      } else {
        if (cr.mult != 1) return;
        const int sd = roots::evaluate(roots::derivative(p), sk).sign();
        if (sd == 0) return;
        cr.after = sd;
        cr.before = -sd;
      }
    } else {
      // Newton in double-double from the solver's root, then the mean-value bound
      DD x{rr.t[k], 0.0};
      for (int it = 0; it < 2; ++it) {
        const B px = horner(out.c, B::exact(x));
        const roots::PolyEval ev = roots::evaluate(p, x.hi);
        if (ev.dv == 0 || !std::isfinite(ev.dv)) break;
        x = dd_add(x, DD{-(px.v.hi + px.v.lo) / ev.dv, 0.0});
      }
      const B px = horner(out.c, B::exact(x));
      const double delta = newton_bound(p, px, x.hi, rr.lo[k], rr.hi[k]);
      if (!std::isfinite(delta)) return;
      cr.t = t0 + B{x, delta};
      const int sl = roots::evaluate(p, rr.lo[k]).sign(), sh = roots::evaluate(p, rr.hi[k]).sign();
      if (sl == 0 || sh == 0 || sl == sh) return;
      cr.before = sl;
      cr.after = sh;
    }
    if (!std::isfinite(cr.t.err)) return;
    detail::Conditions cond;
    detail::check_range(cr.t, r, cond);
    if (cond.undecided) return;
    if (cond.failed) continue;
    out.root[out.n++] = cr;
    if (first_only) break;
  }
  out.decided = true;
}

template <class R>
bool point_outputs(const R& r, const B& t, Query q, Hit& h) {
  return detail::round_outputs(t, r, q, h);
}

// The hit at a decided root: t and the point rounded (else undecided), the normal and
// [u,v] in double from the point.
template <class S, class R>
bool finish(const S& s, const R& r, const B& t, Query q, Hit& h) {
  Query qp = q;
  if (q.wants(out::normal) || q.wants(out::uv)) qp.outputs |= out::point;
  if (!point_outputs(r, t, qp, h)) return false;
  if (q.wants(out::normal) || q.wants(out::uv)) {
    Vec3d p;
    for (int i = 0; i < 3; ++i) p[i] = detail::point_coord(r, t, i).v.hi;
    shape_outputs(s, p, q, h);
    if (!q.wants(out::point)) h.has &= ~out::point;
  }
  return true;
}

template <class S, class R>
Filtered first_filter(const S& s, const R& r, Query q) {
  if constexpr (std::is_same_v<S, Torus> && std::is_same_v<R, Ray>)
    if (ray_ok(s, r) && torus_clear_miss(s, r)) return {Verdict::miss, {}};
  CSolved so;
  solve(s, r, true, so);
  if (!so.decided) return {};
  if (so.zero) {
    Filtered f;
    if (!finish(s, r, B::exact(r.tmin), q, f.hit)) return {};
    f.hit.degenerate = true;
    f.t = B::exact(r.tmin);
    f.verdict = Verdict::hit;
    return f;
  }
  if (so.n == 0) return {Verdict::miss, {}};
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Filtered f;
  const CRoot& cr = so.root[0];
  if (!finish(s, r, cr.t, q, f.hit)) return {};
  f.hit.tangent = cr.mult > 1;
  f.t = cr.t;
  f.verdict = Verdict::hit;
  return f;
}

template <class S>
std::optional<Crossings> all_filter(const S& s, const Ray& r, Query q) {
  CSolved so;
  solve(s, r, false, so);
  if (!so.decided) return std::nullopt;
  if (so.zero) {
    const Filtered f = first_filter(s, r, q);
    if (f.verdict != Verdict::hit) return std::nullopt;
    return single_crossing(f.hit);
  }
  Crossings x;
  x.solid = is_solid<S>;
  if constexpr (is_solid<S>) {
    const B p0 = horner(so.c, B::exact(r.tmin) - B::exact(so.t0));
    const int sg = p0.is_exact_zero() ? -1 : p0.sign();
    if (sg == 0) return std::nullopt;
    x.inside_at_tmin = sg < 0;
  }
  for (int k = 0; k < so.n; ++k) {
    const CRoot& cr = so.root[k];
    Hit h;
    if (!finish(s, r, cr.t, Query{Mode::all, q.outputs | out::t}, h)) return std::nullopt;
    h.tangent = cr.mult > 1;
    EventKind kind;
    if (cr.before == cr.after) kind = EventKind::touch;
    else if constexpr (is_solid<S>) kind = cr.after < 0 ? EventKind::enter : EventKind::leave;
    else kind = EventKind::cross;
    x.events.push_back({h, kind, -1});
  }
  return x;
}


// --- the surface of revolution ---------------------------------------------------------
struct RevC {
  B t;
  int piece;
  double s;
};

bool revolution_in_range(const SurfaceOfRevolution& S) {
  for (const auto& p : S.profile)
    if (!in_range_for(p[0], 8) || !in_range_for(p[1], 8)) return false;
  return true;
}

// Every root in [tmin, tmax], decided and ordered, or false (the exact tier answers).
template <class R>
bool revolution_solve(const SurfaceOfRevolution& S, const R& r, bool first_only, std::vector<RevC>& out) {
  out.clear();
  if (!revolution_in_range(S)) return false;
  for (int i = 0; i < 3; ++i)
    if (!in_range_for(hi_origin(r)[i], 8) || !in_range_for(hi_dir(r)[i], 8)) return false;
  if (!in_range_for(r.tmin, 8) || (!std::isinf(r.tmax) && !in_range_for(r.tmax, 8))) return false;
  const double t0 = shift(hi_origin(r), hi_dir(r));
  const B t0b = B::exact(in_range_for(t0, 8) ? t0 : 0.0);
  const detail::BV ov = detail::origin_of(r), dv = detail::dir_of(r);
  B o[3], d[3];
  for (int i = 0; i < 3; ++i) {
    d[i] = dv[i];
    o[i] = ov[i] + t0b * d[i];
  }
  if (d[2].sign() == 0) return false;  // horizontal, or not known not to be: exact
  const RayConic<B> q = ray_conic(o, d);
  for (int k = 0; k < S.pieces(); ++k) {
    B c7[7];
    revolution_along(S, k, q, c7);
    std::vector<B> c(c7, c7 + 7);
    roots::Poly p;
    p.d = 6;
    bool zero = true;
    for (int i = 0; i <= 6; ++i) {
      p.a[i] = c7[i].v.hi;
      p.e[i] = ((std::abs(c7[i].v.lo) + c7[i].err) * (1 + 4 * u)) + (c7[i].err == 0 && c7[i].v.lo == 0 ? 0.0 : 0x1p-1074);
      if (!std::isfinite(p.a[i]) || !std::isfinite(p.e[i])) return false;
      zero = zero && c7[i].is_exact_zero();
    }
    if (zero) return false;  // the ray lies in the surface along this piece
    const auto rr = roots::real_roots(p.a, 6, -0x1p-20, 1 + 0x1p-20, p.e);
    if (rr.gave_up) return false;
    B Z[4];
    bezier_power(S, k, 1, Z);
    const std::vector<B> zc(Z, Z + 4);
    for (int j = 0; j < rr.n; ++j) {
      if (rr.cluster[j] || rr.mult[j] > 1 || rr.lo[j] == rr.hi[j]) return false;
      DD x{rr.t[j], 0.0};
      for (int it = 0; it < 2; ++it) {
        const B px = horner(c, B::exact(x));
        const roots::PolyEval ev = roots::evaluate(p, x.hi);
        if (ev.dv == 0 || !std::isfinite(ev.dv)) break;
        x = dd_add(x, DD{-(px.v.hi + px.v.lo) / ev.dv, 0.0});
      }
      const double delta = newton_bound(p, horner(c, B::exact(x)), x.hi, rr.lo[j], rr.hi[j]);
      if (!std::isfinite(delta)) return false;
      const B sB{x, delta};
      const int above0 = sB.sign(), below1 = (B::exact(1.0) - sB).sign();
      if (above0 == 0 || below1 == 0) return false;  // at a joint or an end: exact decides
      if (above0 < 0 || below1 < 0) continue;        // outside the piece
      const B t = t0b + (horner(zc, sB) - o[2]) / d[2];
      if (!std::isfinite(t.err)) return false;
      detail::Conditions cond;
      detail::check_range(t, r, cond);
      if (cond.undecided) return false;
      if (!cond.failed) out.push_back({t, k, x.hi});
    }
  }
  std::sort(out.begin(), out.end(), [](const RevC& a, const RevC& b) { return a.t.v.hi < b.t.v.hi; });
  for (std::size_t j = 1; j < out.size(); ++j)
    if ((out[j].t - out[j - 1].t).sign() <= 0) return false;  // an order the enclosures do not decide
  if (first_only && out.size() > 1) out.resize(1);
  return true;
}

template <class R>
bool revolution_finish(const SurfaceOfRevolution& S, const R& r, const RevC& c, Query q, Hit& h) {
  Query qp = q;
  if (q.wants(out::normal) || q.wants(out::uv)) qp.outputs |= out::point;
  if (!point_outputs(r, c.t, qp, h)) return false;
  if (q.wants(out::normal) || q.wants(out::uv)) {
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = detail::point_coord(r, c.t, i).v.hi;
    if (q.wants(out::normal)) {
      double n[3];
      revolution_normal(S, c.piece, c.s, p, n);
      h.normal = {n[0], n[1], n[2]};
      h.has |= out::normal;
    }
    if (q.wants(out::uv)) {
      revolution_uv(S, c.piece, c.s, p, h.u, h.v);
      h.has |= out::uv;
    }
    if (!q.wants(out::point)) h.has &= ~out::point;
  }
  return true;
}

template <class R>
Filtered revolution_first(const SurfaceOfRevolution& S, const R& r, Query q) {
  std::vector<RevC> roots;
  if (!revolution_solve(S, r, true, roots)) return {};
  if (roots.empty()) return {Verdict::miss, {}};
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Filtered f;
  if (!revolution_finish(S, r, roots[0], q, f.hit)) return {};
  f.t = roots[0].t;
  f.verdict = Verdict::hit;
  return f;
}

std::optional<Crossings> revolution_all(const SurfaceOfRevolution& S, const Ray& r, Query q) {
  std::vector<RevC> roots;
  if (!revolution_solve(S, r, false, roots)) return std::nullopt;
  Crossings x;
  for (const RevC& c : roots) {
    Hit h;
    if (!revolution_finish(S, r, c, Query{Mode::all, q.outputs | out::t}, h)) return std::nullopt;
    x.events.push_back({h, EventKind::cross, -1});
  }
  return x;
}

}  // namespace

Filtered filter(const Torus& s, const Ray& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Torus& s, const BRay& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Algebraic& s, const Ray& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Algebraic& s, const BRay& r, Query q, long*) { return first_filter(s, r, q); }
FilteredCrossings filter_crossings(const Torus& s, const Ray& r, Query q) { return decided(all_filter(s, r, q)); }
FilteredCrossings filter_crossings(const Algebraic& s, const Ray& r, Query q) { return decided(all_filter(s, r, q)); }
Filtered filter(const SurfaceOfRevolution& s, const Ray& r, Query q, long*) { return revolution_first(s, r, q); }
Filtered filter(const SurfaceOfRevolution& s, const BRay& r, Query q, long*) { return revolution_first(s, r, q); }
FilteredCrossings filter_crossings(const SurfaceOfRevolution& s, const Ray& r, Query q) {
  return decided(revolution_all(s, r, q));
}

}  // namespace certified

}  // namespace raycert
