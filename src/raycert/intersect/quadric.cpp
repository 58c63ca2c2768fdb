// robust tiers of the quadric and the sphere.
#include "raycert/intersect/quadric.h"
#include "raycert/intersect/sphere.h"

#include "raycert/core/fp_constants.h"

#include <algorithm>

#include "raycert/core/dd.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"
#include "raycert/roots/quadratic.h"

namespace raycert {
namespace {

constexpr double u = fp::unit_roundoff;


// The first root in [tmin, tmax], conservatively against tmin (t − err ≥ tmin) as every
// robust tier; returns the index or −1.
int first_root(const roots::QuadraticRoots& rr, const Ray& r) {
  for (int k = 0; k < rr.n; ++k) {
    if (!std::isfinite(rr.err[k])) return -1;
    if (rr.t[k] - rr.err[k] >= r.tmin && rr.t[k] <= r.tmax) return k;
    if (rr.t[k] > r.tmax) return -1;
  }
  return -1;
}

Hit make_hit(double t, double err, const Ray& r, Query q) {
  Hit h;
  h.t = t;
  h.t_err = err;
  h.has = out::t;
  if (q.wants(out::point) || q.wants(out::normal)) {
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

// The sphere's roots in plain double with a-priori bounds (Higham §3: a dot product of n terms is
// within γ(n)·Σ|x_i·y_i|; f̂ = fl(P0 − C) within u·|f̂_i| of f, which adds u·Σ|f̂_i·p1_i| to
// B and 2u·Σf̂_i² to C; constants rounded up). The cheap stage of robust's and certified's
// first hit: its roots are used when their bounds are within 64u of |t| and they lie clear
// of tmin and tmax by twice their bounds (decided_cheaply), so that every decision is the
// one the compensated roots would take; otherwise robust's solve_along (certified's
// double-double roots) runs. `miss`: D̂ + eD < 0, a miss decided.
roots::QuadraticRoots solve_along_double(const Sphere& s, const Ray& r, bool& miss) {
  const Vec3d f = r.origin - s.center;
  const Vec3d& d = r.dir;
  const double a = dot(d, d), b = dot(f, d), ff = dot(f, f), R2 = s.radius * s.radius, c = ff - R2;
  const double fd = std::abs(f.x * d.x) + std::abs(f.y * d.y) + std::abs(f.z * d.z);
  // a: γ(3)·a; b: γ(3)·Σ|f̂_i·p1_i| + u·Σ|f̂_i·p1_i| (f̂'s rounding); c: γ(3)·Σf̂² + 2u·Σf̂² (f̂)
  // + u·R² (R̂²) + u·|ĉ| (the subtraction); each rounded up, plus 2^-1070 for underflow
  const double ea = 3.01 * u * a, eb = 4.01 * u * fd + 0x1p-1070,
               ec = 5.01 * u * ff + 1.01 * u * R2 + 1.01 * u * std::abs(c) + 0x1p-1070;
  double w2 = 0, ew2 = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double p = f[j] * d[k], m = f[k] * d[j];
    // γ(2) for the two products and the difference, u for f̂'s rounding in each product
    const double w = p - m, ew = 3.01 * u * (std::abs(p) + std::abs(m)) + 0x1p-1070;
    w2 += w * w;
    ew2 += (2 * std::abs(w) + ew) * ew;
  }
  const double aR2 = a * R2, D = aR2 - w2;
  // aR²: â's bound times R², R̂²'s and the product's roundings; |w|²: γ(3) (< 4u), the
  // components' bounds; the subtraction
  const double eD = (ea * R2 + 2 * u * std::abs(aR2) + 4 * u * w2 + ew2 + u * std::abs(D)) * (1 + 16 * u);
  miss = std::isfinite(eD) && D + eD < 0;
  return roots::solve_with_discriminant(a, b, c, D, ea, eb, ec, eD);
}

// A root clearly outside [tmin, tmax] (by twice its bound) needs no tighter bound: it is
// skipped as the compensated stage would skip it.
bool decided_cheaply(const roots::QuadraticRoots& rr, const Ray& r) {
  if (rr.near_tangent || rr.linear) return false;
  for (int k = 0; k < rr.n; ++k) {
    const double e = rr.err[k], t = rr.t[k];
    if (!std::isfinite(e)) return false;
    if (t + 2 * e < r.tmin || t - 2 * e > r.tmax) continue;
    if (!(e <= 64 * u * std::abs(t)) || !(std::abs(t - r.tmin) > 2 * e)) return false;
    if (!std::isinf(r.tmax) && !(std::abs(t - r.tmax) > 2 * e)) return false;
  }
  return true;
}

}  // namespace

// The sphere's normal and [u,v] from the hit point (double; robust and certified promise
// no bound on them beyond the point's).
void sphere_normal_uv(const Sphere& s, Hit& h, Query q) {
  if (!q.wants(out::normal) && !q.wants(out::uv)) return;
  const Vec3d n = (1 / s.radius) * (h.point - s.center);
  if (q.wants(out::normal)) {
    h.normal = n;
    h.has |= out::normal;
  }
  if (q.wants(out::uv)) {
    const auto f = fast::prepare<double>(s);
    fast::sphere_uv(f, n, h.u, h.v);
    h.has |= out::uv;
  }
}

namespace robust {

// A, B, C as compensated dot products over exact products: Q_ij·x_i = ph + pl exactly
// (TwoProduct), then ph·x_j and pl·x_j are Dot2's terms, so its bound covers the sums.
namespace {
roots::QuadraticRoots solve_along(const Quadric& s, const Ray& r) {
  const double o[4] = {r.origin.x, r.origin.y, r.origin.z, 1};
  const double d[4] = {r.dir.x, r.dir.y, r.dir.z, 0};
  CompensatedDot A, B, C;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double qij = s.at(i, j);
      if (qij == 0) continue;
      const DD pd = two_prod(qij, d[i]), po = two_prod(qij, o[i]);
      if (i < 3 && j < 3) {
        A.add(pd.hi, d[j]);
        A.add(pd.lo, d[j]);
      }
      if (i < 3) {
        B.add(pd.hi, o[j]);
        B.add(pd.lo, o[j]);
      }
      C.add(po.hi, o[j]);
      C.add(po.lo, o[j]);
    }
  const double a = A.value(), b = B.value(), c = C.value();
  return roots::solve(a, b, c, A.bound(a), B.bound(b), C.bound(c));
}

Hit hit_at(const Quadric& s, const Ray& r, Query q, double t, double err) {
  Hit h = make_hit(t, err, r, q);
  if (q.wants(out::normal)) {
    const double x[4] = {h.point.x, h.point.y, h.point.z, 1};
    Vec3d g;
    for (int i = 0; i < 3; ++i) {
      CompensatedDot gi;
      for (int j = 0; j < 4; ++j) gi.add(s.at(i, j), x[j]);
      g[i] = gi.value();
    }
    h.normal = (1 / std::sqrt(dot(g, g))) * g;
    h.has |= out::normal;
  }
  return h;
}

// f = P0 − centre exactly as fh + fl (TwoSum); A = p1·p1, B = f·p1, C = f·f − R² as
// compensated dot products (fl·fl is dropped and added to the bound); the discriminant
// in the perpendicular-distance form D = A·R² − |f × p1|² (Ray Tracing Gems ch. 7), each
// component of f × p1 a compensated dot product of four exact terms.
roots::QuadraticRoots solve_along(const Sphere& s, const Ray& r) {
  Vec3d fh, fl;
  for (int i = 0; i < 3; ++i) {
    const DD f = two_sum(r.origin[i], -s.center[i]);
    fh[i] = f.hi;
    fl[i] = f.lo;
  }
  CompensatedDot A, B, C;
  double dropped = 0;
  for (int i = 0; i < 3; ++i) {
    A.add(r.dir[i], r.dir[i]);
    B.add(fh[i], r.dir[i]);
    B.add(fl[i], r.dir[i]);
    C.add(fh[i], fh[i]);
    C.add(2 * fh[i], fl[i]);
    dropped += fl[i] * fl[i];
  }
  C.add(-s.radius, s.radius);
  const double a = A.value(), b = B.value(), c = C.value();
  const double ea = A.bound(a), eb = B.bound(b), ec = C.bound(c) + dropped * (1 + 4 * u);
  // w = f × p1 and |w|²
  double w2 = 0, ew2 = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    CompensatedDot w;
    w.add(fh[j], r.dir[k]);
    w.add(-fh[k], r.dir[j]);
    w.add(fl[j], r.dir[k]);
    w.add(-fl[k], r.dir[j]);
    const double wv = w.value(), ew = w.bound(wv);
    w2 += wv * wv;
    ew2 += 2 * std::abs(wv) * ew + ew * ew;
  }
  ew2 = (ew2 + 4 * u * w2) * (1 + 8 * u);  // the three squares and two sums: γ(3)·w2 < 4u·w2
  const double R2 = s.radius * s.radius;
  const double aR2 = a * R2;
  const double D = aR2 - w2;
  // |A·R² − Â·R̂²| ≤ R²·ea + Â·u·R² (R² rounded) + u·|aR2| (the product), then the subtraction
  const double eD = (R2 * ea * (1 + u) + 2 * u * std::abs(aR2) + ew2 + u * std::abs(D)) * (1 + 8 * u);
  return roots::solve_with_discriminant(a, b, c, D, ea, eb, ec, eD);
}

Hit hit_at(const Sphere& s, const Ray& r, Query q, double t, double err) {
  Query qp = q;
  if (q.wants(out::uv)) qp.outputs |= out::point;  // [u,v] from the point
  Hit h = make_hit(t, err, r, qp);
  if (!q.wants(out::point)) h.has &= ~out::point;
  sphere_normal_uv(s, h, q);
  return h;
}

template <class S>
std::optional<Hit> first(const S& s, const Ray& r, Query q) {
  if constexpr (std::is_same_v<S, Sphere>) {
    // the cheap stage in double; a miss costs less than a hit. (The general quadric has
    // none: without the sphere's perpendicular form its coefficients' bounds grow with
    // B²/D, and from the origin moved to the quadratic's vertex its C' still cancels on a
    // hyperboloid; measured, neither paid: docs/guarantees.md.)
    bool miss = false;
    const auto rd = solve_along_double(s, r, miss);
    if (miss) return std::nullopt;
    if (rd.n > 0 && decided_cheaply(rd, r)) {
      const int k = first_root(rd, r);
      if (k < 0) return std::nullopt;
      return hit_at(s, r, q, rd.t[k], rd.err[k]);
    }
  }
  const auto rr = solve_along(s, r);
  const int k = first_root(rr, r);
  if (k < 0) return std::nullopt;
  return hit_at(s, r, q, rr.t[k], rr.err[k]);
}

// Mode all: the roots in range (conservatively against tmin, as the first hit), a double
// root a touch; the sphere a solid (enter, leave; P(tmin) inside from the computed C(tmin)).
template <class S>
Crossings all(const S& s, const Ray& r, Query q) {
  Crossings x;
  const auto rr = solve_along(s, r);
  constexpr bool solid = std::is_same_v<S, Sphere>;
  x.solid = solid;
  if constexpr (solid) {
    const Vec3d p = r.origin + r.tmin * r.dir - s.center;
    x.inside_at_tmin = dot(p, p) <= s.radius * s.radius;
  }
  for (int k = 0; k < rr.n; ++k) {
    if (!std::isfinite(rr.err[k]) || rr.t[k] - rr.err[k] < r.tmin || rr.t[k] > r.tmax) continue;
    EventKind kind = EventKind::cross;
    if (rr.n == 1 && rr.near_tangent) kind = EventKind::touch;
    else if (solid) kind = k == 0 ? EventKind::enter : EventKind::leave;
    x.events.push_back({hit_at(s, r, q, rr.t[k], rr.err[k]), kind, -1});
  }
  return x;
}
}  // namespace

std::optional<Hit> intersect(const Quadric& s, const Ray& r, Query q, long* /*prim: none*/) { return first(s, r, q); }
std::optional<Hit> intersect(const Sphere& s, const Ray& r, Query q, long* /*prim: none*/) { return first(s, r, q); }
Crossings crossings(const Quadric& s, const Ray& r, Query q) { return all(s, r, q); }
Crossings crossings(const Sphere& s, const Ray& r, Query q) { return all(s, r, q); }

}  // namespace robust

namespace certified {
namespace {
using detail::B;
using detail::BV;
using detail::croots;


// The first root in [tmin, tmax], decided, then its outputs.
template <class R>
Filtered finish(int n, const B (&t)[2], bool tangent, const R& r, Query q, int& picked) {
  Filtered f;
  picked = -1;
  for (int k = 0; k < n; ++k) {
    detail::Conditions c;
    detail::check_range(t[k], r, c);
    if (c.undecided) return f;
    if (!c.failed) {
      picked = k;
      break;
    }
  }
  if (picked < 0) return {Verdict::miss, {}};
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  Hit& h = f.hit;
  if (!detail::round_outputs(t[picked], r, q, h)) return f;
  h.tangent = tangent;
  f.t = t[picked];
  f.verdict = Verdict::hit;
  return f;
}
}  // namespace

namespace {

// The roots along the ray, bounded (croots); false: undecided. `F0` receives F(P(tmin))
// for the inside test of a solid.
template <class RayType>
bool bounded_roots(const Sphere& s, const RayType& r, int& n, B (&t)[2], bool& tangent, B* F0) {
  if (!detail::ray_in_range(r) || !detail::vec_in_range(s.center) || !in_certified_range(s.radius)) return false;
  const BV fv = detail::origin_minus(r, s.center);
  const BV d = detail::dir_of(r);
  const B R = B::exact(s.radius);
  const B A = detail::bdot(d, d), Bc = detail::bdot(fv, d), C = detail::bdot(fv, fv) - R * R;
  const BV w = detail::bcross(fv, d);
  const B D = A * (R * R) - detail::bdot(w, w);  // Ray Tracing Gems ch. 7: A·R² − |f × p1|²
  if (F0) {
    const B t0 = B::exact(r.tmin);
    *F0 = (A * t0 + Bc * 2.0) * t0 + C;
  }
  return croots(A, Bc, C, D, n, t, tangent);
}

// With t0 ≠ 0, solved from the origin moved to P(t0) (detail::shifted_origin).
template <class RayType>
bool bounded_roots(const Quadric& s, const RayType& r, int& n, B (&t)[2], bool& tangent, B* F0, double t0 = 0) {
  if (!detail::ray_in_range(r)) return false;
  for (double x : s.q)
    if (!in_certified_range(x)) return false;
  const BV ov = detail::shifted_origin(r, t0), dv = detail::dir_of(r);
  const B o[4] = {ov.x, ov.y, ov.z, B::exact(1.0)};
  const B d[3] = {dv.x, dv.y, dv.z};
  B A = B::exact(0.0), Bc = B::exact(0.0), C = B::exact(0.0);
  for (int i = 0; i < 4; ++i) {
    B qo = B::exact(0.0), qd = B::exact(0.0);
    for (int j = 0; j < 4; ++j) {
      const double qij = s.at(i, j);
      if (qij == 0) continue;
      qo = qo + o[j] * qij;
      if (j < 3) qd = qd + d[j] * qij;
    }
    C = C + o[i] * qo;
    if (i < 3) {
      A = A + d[i] * qd;
      Bc = Bc + d[i] * qo;
    }
  }
  if (F0) *F0 = B::exact(0.0);
  const B D = Bc * Bc - A * C;
  if (!croots(A, Bc, C, D, n, t, tangent)) return false;
  if (t0 != 0)
    for (int k = 0; k < n; ++k) t[k] = t[k] + B::exact(t0);
  return true;
}

// The vertex of the quadratic along the ray, in double: the shift that keeps a far origin's
// coefficients the size of the quadric (see detail::shifted_origin).
template <class RayType>
double vertex_shift(const Quadric& s, const RayType& r) {
  const BV ov = detail::origin_of(r), dv = detail::dir_of(r);
  const double o[4] = {ov.x.v.hi, ov.y.v.hi, ov.z.v.hi, 1}, d[3] = {dv.x.v.hi, dv.y.v.hi, dv.z.v.hi};
  double a = 0, b = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      const double qd = s.at(i, j) * d[i];
      if (j < 3) a += qd * d[j];
      b += qd * o[j];
    }
  return detail::vertex_shift(a, b);
}

// The unit normal (and the sphere's [u,v]) from the point near P(t), in double (within a
// few ulp; exact rounds them from MPFR).
template <class RayType>
void normal_uv(const Sphere& s, const RayType& r, const B& t, Query q, Hit& h) {
  if (!q.wants(out::normal) && !q.wants(out::uv)) return;
  Hit tmp = h;
  for (int i = 0; i < 3; ++i) tmp.point[i] = detail::point_coord(r, t, i).v.hi;
  sphere_normal_uv(s, tmp, q);
  h.normal = tmp.normal;
  h.u = tmp.u;
  h.v = tmp.v;
  h.has |= tmp.has & (out::normal | out::uv);
}

template <class RayType>
void normal_uv(const Quadric& s, const RayType& r, const B& t, Query q, Hit& h) {
  if (!q.wants(out::normal)) return;
  double x[4] = {0, 0, 0, 1};
  for (int i = 0; i < 3; ++i) x[i] = detail::point_coord(r, t, i).v.hi;
  Vec3d g;
  for (int i = 0; i < 3; ++i) {
    CompensatedDot gi;
    for (int j = 0; j < 4; ++j) gi.add(s.at(i, j), x[j]);
    g[i] = gi.value();
  }
  h.normal = (1 / std::sqrt(dot(g, g))) * g;
  h.has |= out::normal;
}

template <class S, class RayType>
Filtered first_filter(const S& s, const RayType& r, Query q) {
  if constexpr (std::is_same_v<S, Sphere> && std::is_same_v<RayType, Ray>) {
    if (!detail::ray_in_range(r)) return {};
    // the cheap stage in double decides the miss or the root, one Newton step its t
    bool miss = false;
    const auto rd = solve_along_double(s, r, miss);
    if (miss) return {Verdict::miss, {}};
    // (the two roots' enclosures apart, so that root k's is the exact root k's)
    if (rd.n == 2 && decided_cheaply(rd, r) && rd.t[1] - rd.err[1] > rd.t[0] + rd.err[0]) {
      const int k = first_root(rd, r);
      if (k < 0) return {Verdict::miss, {}};
      B t;
      if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
      constexpr int squares[3] = {1, 1, 1};
      if (detail::newton_step(r, s.center, squares, two_prod(s.radius, s.radius), rd.t[k], rd.err[k], t)) {
        Filtered f;
        if (detail::round_outputs(t, r, q, f.hit)) {
          f.t = t;
          f.verdict = Verdict::hit;
          normal_uv(s, r, f.t, q, f.hit);
          return f;
        }
      }
    }
  }
  int n;
  B t[2];
  bool tangent;
  int k;
  Filtered f;
  if constexpr (std::is_same_v<S, Quadric>) {
    // a far origin's discriminant cancels: solved from near the quadric (detail::with_shift)
    f = detail::with_shift(
        r, vertex_shift(s, r),
        [&](double t0) {
          return bounded_roots(s, r, n, t, tangent, nullptr, t0) ? finish(n, t, tangent, r, q, k) : Filtered{};
        },
        [](const Filtered& g) { return g.verdict == Verdict::undecided; });
  } else if (bounded_roots(s, r, n, t, tangent, nullptr)) {
    f = finish(n, t, tangent, r, q, k);
  }
  if (f.verdict == Verdict::hit) normal_uv(s, r, f.t, q, f.hit);
  return f;
}

// Mode all: every root decided against the range and rounded; the sphere's inside at tmin
// from the sign of F(P(tmin)) (exactly 0: on the surface, inside the closed solid).
template <class S>
std::optional<Crossings> all_filter_from(const S& s, const Ray& r, Query q, double t0) {
  int n;
  B t[2];
  bool tangent;
  B F0;
  bool ok;
  if constexpr (std::is_same_v<S, Quadric>) ok = bounded_roots(s, r, n, t, tangent, &F0, t0);
  else ok = bounded_roots(s, r, n, t, tangent, &F0);
  if (!ok) return std::nullopt;
  constexpr bool solid = std::is_same_v<S, Sphere>;
  Crossings x;
  x.solid = solid;
  if constexpr (solid) {
    const int sf = F0.is_exact_zero() ? -1 : F0.sign();
    if (sf == 0) return std::nullopt;
    x.inside_at_tmin = sf < 0;
  }
  for (int k = 0; k < n; ++k) {
    detail::Conditions c;
    detail::check_range(t[k], r, c);
    if (c.undecided) return std::nullopt;
    if (c.failed) continue;
    Hit h;
    if (!detail::round_outputs(t[k], r, Query{Mode::all, q.outputs | out::t}, h)) return std::nullopt;
    h.tangent = tangent;
    normal_uv(s, r, t[k], q, h);
    EventKind kind = EventKind::cross;
    if (tangent) kind = EventKind::touch;
    else if (solid) kind = k == 0 ? EventKind::enter : EventKind::leave;
    x.events.push_back({h, kind, -1});
  }
  return x;
}

// From the ray's origin or (a quadric) from near it, as first_filter.
template <class S>
std::optional<Crossings> all_filter(const S& s, const Ray& r, Query q) {
  if constexpr (std::is_same_v<S, Quadric>)
    return detail::with_shift(
        r, vertex_shift(s, r), [&](double t0) { return all_filter_from(s, r, q, t0); },
        [](const std::optional<Crossings>& x) { return !x; });
  else
    return all_filter_from(s, r, q, 0);
}

}  // namespace

Filtered filter(const Sphere& s, const Ray& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Sphere& s, const BRay& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Quadric& s, const Ray& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Quadric& s, const BRay& r, Query q, long*) { return first_filter(s, r, q); }
FilteredCrossings filter_crossings(const Sphere& s, const Ray& r, Query q) { return decided(all_filter(s, r, q)); }
FilteredCrossings filter_crossings(const Quadric& s, const Ray& r, Query q) { return decided(all_filter(s, r, q)); }

}  // namespace certified

}  // namespace raycert
