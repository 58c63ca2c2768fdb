// robust tiers of the quadric and the sphere.
#include "raycert/intersect/quadric.h"

#include "raycert/core/fp_constants.h"

#include <algorithm>

#include "raycert/core/dd.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"
#include "raycert/roots/quadratic.h"

namespace raycert {
namespace {

constexpr double u = fp::unit_roundoff;

template <class S>
constexpr bool is_cone = std::is_same_v<S, Cone>;

// A miss of the sphere decided in plain double, before any compensated arithmetic: the
// ray's line passes farther than R from the centre, |f × p1|² > |p1|²·R² with the errors
// bounded. With F = max|f̂_i|, Dm = max|p1_i| (f̂ = fl(P0 − C), one rounding), each
// component of ŵ = f̂ × p1 is within 8u·F·Dm (+ 2^-1070 for underflow) of the exact
// (P0 − C) × p1; |p1|²R² is overestimated by 8u relative. False: not decided here.
bool sphere_clear_miss(const Sphere& s, const Ray& r) {
  const Vec3d f = r.origin - s.center;
  const Vec3d w = cross(f, r.dir);
  const double F = std::max({std::abs(f.x), std::abs(f.y), std::abs(f.z)});
  const double Dm = std::max({std::abs(r.dir.x), std::abs(r.dir.y), std::abs(r.dir.z)});
  const double ew = 8 * u * F * Dm * (1 + 8 * u) + 0x1p-1070;
  double lo = 0;  // a lower bound of |w|²
  for (int i = 0; i < 3; ++i) {
    const double a = std::abs(w[i]) - ew;
    if (a > 0) lo += a * a;
  }
  const double hi = dot(r.dir, r.dir) * (s.radius * s.radius);
  return std::isfinite(lo) && std::isfinite(hi) && lo * (1 - 8 * u) > hi * (1 + 8 * u);
}

// The same for the unit cylinder's side: the ray's line passes farther than 1 from the z
// axis, (x0·y1 − y0·x1)² > x1² + y1², the cross product within 2u(1 + u)(|x0y1| + |y0x1|)
// (+ 2^-1070 for underflow). False: not decided here (also for a line parallel to the axis).
bool cylinder_clear_miss(const Ray& r) {
  const double a = r.origin.x * r.dir.y, b = r.origin.y * r.dir.x;
  const double w = a - b;
  const double ew = 2 * u * (1 + u) * (std::abs(a) + std::abs(b)) * (1 + 4 * u) + 0x1p-1070;
  const double lo = std::abs(w) - ew;
  const double hi = (r.dir.x * r.dir.x + r.dir.y * r.dir.y) * (1 + 4 * u);
  return lo > 0 && std::isfinite(lo) && std::isfinite(hi) && hi > 0 && lo * lo * (1 - 4 * u) > hi;
}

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
  if constexpr (std::is_same_v<S, Sphere>)
    if (sphere_clear_miss(s, r)) return std::nullopt;  // a miss costs less than a hit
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

// Roots of A·t² + 2·Bc·t + C with D = Bc² − A·C, all bounded. Returns false when
// undecided; n = 0, 1 (exact tangency) or 2 roots in increasing order.
bool croots(const B& A, const B& Bc, const B& C, const B& D, int& n, B (&t)[2], bool& tangent) {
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

template <class RayType>
bool bounded_roots(const Quadric& s, const RayType& r, int& n, B (&t)[2], bool& tangent, B* F0) {
  if (!detail::ray_in_range(r)) return false;
  for (double x : s.q)
    if (!in_certified_range(x)) return false;
  const BV ov = detail::origin_of(r), dv = detail::dir_of(r);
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
  return croots(A, Bc, C, D, n, t, tangent);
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
  if constexpr (std::is_same_v<S, Sphere> && std::is_same_v<RayType, Ray>)
    if (detail::ray_in_range(r) && sphere_clear_miss(s, r)) return {Verdict::miss, {}};
  int n;
  B t[2];
  bool tangent;
  if (!bounded_roots(s, r, n, t, tangent, nullptr)) return {};
  int k;
  Filtered f = finish(n, t, tangent, r, q, k);
  if (f.verdict == Verdict::hit) normal_uv(s, r, f.t, q, f.hit);
  return f;
}

// Mode all: every root decided against the range and rounded; the sphere's inside at tmin
// from the sign of F(P(tmin)) (exactly 0: on the surface, inside the closed solid).
template <class S>
std::optional<Crossings> all_filter(const S& s, const Ray& r, Query q) {
  int n;
  B t[2];
  bool tangent;
  B F0;
  if (!bounded_roots(s, r, n, t, tangent, &F0)) return std::nullopt;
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

}  // namespace

// --- cylinder and cone -----------------------------------------------------------------
namespace {

// The side's set from bounded coefficients; empty optional: undecided.
template <class R, bool cone>
std::optional<detail::SideSet<B>> side_set_b(const R& r) {
  using S = detail::SideSet<B>;
  const BV o = detail::origin_of(r), d = detail::dir_of(r);
  B A = d.x * d.x + d.y * d.y, Bc = o.x * d.x + o.y * d.y, C = o.x * o.x + o.y * o.y;
  if constexpr (cone) {
    A = A - d.z * d.z;
    Bc = Bc - o.z * d.z;
    C = C - o.z * o.z;
  } else {
    C = C - B::exact(1.0);
  }
  S s;
  if (A.is_exact_zero()) {  // F(t) = 2B·t + C
    if (Bc.is_exact_zero()) {
      if (C.is_exact_zero()) {
        s.kind = S::on_surface;
        return s;
      }
      const int sc = C.sign();
      if (sc == 0) return std::nullopt;
      s.kind = sc < 0 ? S::all : S::none;
      return s;
    }
    const int sb = Bc.sign();
    if (sb == 0) return std::nullopt;
    s.r0 = -C / (Bc * 2.0);
    if (!std::isfinite(s.r0.err)) return std::nullopt;
    s.kind = sb > 0 ? S::below : S::above;
    return s;
  }
  const B D = Bc * Bc - A * C;
  int n;
  B t[2];
  bool tangent;
  if (!croots(A, Bc, C, D, n, t, tangent)) return std::nullopt;
  const bool up = A.sign() > 0;  // croots decided it
  if (n == 0) s.kind = up ? S::none : S::all;
  else if (n == 1) {
    s.r0 = s.r1 = t[0];
    s.kind = up ? S::point : S::outside;
    s.double_root = !up;
  } else {
    s.r0 = t[0];
    s.r1 = t[1];
    s.kind = up ? S::between : S::outside;
  }
  return s;
}

template <class R>
std::optional<detail::SlabSet<B>> slab_set_b(double zmin, double zmax, const R& r) {
  using Z = detail::SlabSet<B>;
  const B z0 = detail::origin_of(r).z, z1 = detail::dir_of(r).z;
  const bool has_lo = !std::isinf(zmin), has_hi = !std::isinf(zmax);
  Z z;
  if (z1.is_exact_zero()) {
    auto side_of = [&](double zc) -> std::optional<int> {
      const B x = z0 - B::exact(zc);
      if (x.is_exact_zero()) return 0;
      const int sx = x.sign();
      if (sx == 0) return std::nullopt;
      return sx;
    };
    z.kind = Z::all;
    if (has_lo) {
      const auto c = side_of(zmin);
      if (!c) return std::nullopt;
      if (*c == 0) z.kind = Z::in_lo;
      if (*c < 0) z.kind = Z::none;
    }
    if (has_hi && z.kind == Z::all) {
      const auto c = side_of(zmax);
      if (!c) return std::nullopt;
      if (*c == 0) z.kind = Z::in_hi;
      if (*c > 0) z.kind = Z::none;
    }
    return z;
  }
  const int sz = z1.sign();
  if (sz == 0) return std::nullopt;
  std::optional<B> tlo, thi;
  if (has_lo) tlo = (B::exact(zmin) - z0) / z1;
  if (has_hi) thi = (B::exact(zmax) - z0) / z1;
  if ((tlo && !std::isfinite(tlo->err)) || (thi && !std::isfinite(thi->err))) return std::nullopt;
  detail::order_caps(z, tlo, thi, sz > 0);
  return z;
}

struct CertifiedKernel {
  using N = B;
  std::optional<int> cmp(const B& a, const B& b) const {
    const B d = a - b;
    if (d.is_exact_zero()) return 0;
    const int sd = d.sign();
    if (sd == 0) return std::nullopt;
    return sd;
  }
  void widen(B&, const B&) const {}
};
using CappedB = detail::Capped<CertifiedKernel>;

template <class S, class R>
auto certified_events(const S& s, const R& r, bool* inside) -> std::optional<detail::Few<detail::CEvent<B>, 6>> {
  const auto side = side_set_b<R, is_cone<S>>(r);
  if (!side) return std::nullopt;
  const auto slab = slab_set_b(s.zmin, s.zmax, r);
  if (!slab) return std::nullopt;
  const auto pieces = CappedB::combine(CertifiedKernel{}, *side, *slab);
  if (!pieces) return std::nullopt;
  std::optional<B> tmax;
  if (!std::isinf(r.tmax)) tmax = B::exact(r.tmax);
  return CappedB::events(CertifiedKernel{}, *pieces, B::exact(r.tmin), tmax, inside);
}

// One decided event to a hit: t (and the point on a plain Ray) rounded, the cone's apex
// told apart from its other points; false when undecided.
template <class S, class R>
bool certified_event_hit(const S& s, const R& r, Query q, const detail::CEvent<B>& e, Hit& h) {
  h = Hit{};
  if (!certified::decide_rounding(e.t, h.t)) return false;
  h.has = out::t;
  h.boundary = e.boundary;
  h.tangent = e.tangent;
  h.degenerate = e.degenerate;
  detail::Surf surf = e.surf;
  Vec3d p;
  B P[3];
  for (int i = 0; i < 3; ++i) P[i] = detail::point_coord(r, e.t, i);
  // on a cap the point's z is the cap's exactly (a cap at z = 0 would otherwise straddle 0)
  if (surf == detail::Surf::lo) P[2] = B::exact(s.zmin);
  if (surf == detail::Surf::hi) P[2] = B::exact(s.zmax);
  for (int i = 0; i < 3; ++i) p[i] = P[i].v.hi;
  if (q.wants(out::point)) {
    for (int i = 0; i < 3; ++i)
      if (!certified::decide_rounding(P[i], h.point[i])) return false;
    h.has |= out::point;
  }
  if constexpr (is_cone<S>) {
    bool all_zero = true, some_nonzero = false;
    for (const B& x : P) {
      if (!x.is_exact_zero()) all_zero = false;
      if (x.sign() != 0) some_nonzero = true;
    }
    if (all_zero) {
      surf = detail::Surf::apex;
      h.boundary = true;
    } else if (!some_nonzero) {
      return false;
    }
  }
  if (q.wants(out::normal) || q.wants(out::uv)) fast::capped_normal_uv(s.zmin, s.zmax, is_cone<S>, surf, p, q, h);
  return true;
}

template <class S, class R>
Filtered capped_filter(const S& s, const R& r, Query q) {
  Filtered f;
  if (!detail::ray_in_range(r) || !in_certified_range(std::isinf(s.zmin) ? 0 : s.zmin) ||
      !in_certified_range(std::isinf(s.zmax) ? 0 : s.zmax))
    return f;
  if constexpr (std::is_same_v<S, Cylinder> && std::is_same_v<R, Ray>)
    if (cylinder_clear_miss(r)) return {Verdict::miss, {}};  // a miss costs less than a hit
  const auto ev = certified_events(s, r, nullptr);
  if (!ev) return f;
  if (ev->empty()) return {Verdict::miss, {}};
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  if (!certified_event_hit(s, r, q, ev->front(), f.hit)) return f;
  f.t = ev->front().t;
  f.verdict = Verdict::hit;
  return f;
}

template <class S>
std::optional<Crossings> capped_crossings_filter(const S& s, const Ray& r, Query q) {
  if (!detail::ray_in_range(r) || !in_certified_range(std::isinf(s.zmin) ? 0 : s.zmin) ||
      !in_certified_range(std::isinf(s.zmax) ? 0 : s.zmax))
    return std::nullopt;
  Crossings x;
  x.solid = true;
  const auto ev = certified_events(s, r, &x.inside_at_tmin);
  if (!ev) return std::nullopt;
  for (const auto& e : *ev) {
    Hit h;
    if (!certified_event_hit(s, r, Query{Mode::all, q.outputs | out::t}, e, h)) return std::nullopt;
    x.events.push_back({h, e.kind, -1});
  }
  return x;
}

}  // namespace

Filtered filter(const Cylinder& s, const Ray& r, Query q, long*) { return capped_filter(s, r, q); }
Filtered filter(const Cone& s, const Ray& r, Query q, long*) { return capped_filter(s, r, q); }
Filtered filter(const Cylinder& s, const BRay& r, Query q, long*) { return capped_filter(s, r, q); }
Filtered filter(const Cone& s, const BRay& r, Query q, long*) { return capped_filter(s, r, q); }
// the one result type of every event filter
FilteredCrossings decided(std::optional<Crossings> x) {
  if (!x) return {};
  return {true, std::move(*x)};
}

FilteredCrossings filter_crossings(const Cylinder& s, const Ray& r, Query q) {
  return decided(capped_crossings_filter(s, r, q));
}
FilteredCrossings filter_crossings(const Cone& s, const Ray& r, Query q) { return decided(capped_crossings_filter(s, r, q)); }


Filtered filter(const Sphere& s, const Ray& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Sphere& s, const BRay& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Quadric& s, const Ray& r, Query q, long*) { return first_filter(s, r, q); }
Filtered filter(const Quadric& s, const BRay& r, Query q, long*) { return first_filter(s, r, q); }
FilteredCrossings filter_crossings(const Sphere& s, const Ray& r, Query q) { return decided(all_filter(s, r, q)); }
FilteredCrossings filter_crossings(const Quadric& s, const Ray& r, Query q) { return decided(all_filter(s, r, q)); }

}  // namespace certified

namespace robust {
namespace {

using detail::TBound;

struct RobustKernel {
  using N = TBound;
  std::optional<int> cmp(const TBound& a, const TBound& b) const { return a.t < b.t ? -1 : (a.t > b.t ? 1 : 0); }
  // the larger (or smaller) of two values each within its bound is within the larger bound
  void widen(TBound& chosen, const TBound& other) const {
    if (std::abs(chosen.t - other.t) <= chosen.err + other.err) chosen.err = std::max(chosen.err, other.err);
  }
};
using CappedR = detail::Capped<RobustKernel>;

template <bool cone>
detail::SideSet<TBound> side_set_r(const Ray& r) {
  using S = detail::SideSet<TBound>;
  const Vec3d& o = r.origin;
  const Vec3d& d = r.dir;
  CompensatedDot A, B, C;
  A.add(d.x, d.x);
  A.add(d.y, d.y);
  B.add(o.x, d.x);
  B.add(o.y, d.y);
  C.add(o.x, o.x);
  C.add(o.y, o.y);
  if constexpr (cone) {
    A.add(-d.z, d.z);
    B.add(-o.z, d.z);
    C.add(-o.z, o.z);
  } else {
    C.add(-1.0);
  }
  const double a = A.value(), b = B.value(), c = C.value();
  S s;
  // outside robust's range (a square overflowed): no bound, so no hit, as every robust tier
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) return s;
  if (a == 0 && b == 0) {
    s.kind = c < 0 ? S::all : (c > 0 ? S::none : S::on_surface);
    return s;
  }
  const auto rr = roots::solve(a, b, c, A.bound(a), B.bound(b), C.bound(c));
  if (a == 0) {
    s.kind = b > 0 ? S::below : S::above;
    s.r0 = {rr.t[0], rr.err[0]};
    return s;
  }
  const bool up = a > 0;
  if (rr.n == 0) s.kind = up ? S::none : S::all;
  else if (rr.n == 1) {
    s.r0 = s.r1 = {rr.t[0], rr.err[0]};
    s.kind = up ? S::point : S::outside;
    s.double_root = !up;
  } else {
    s.r0 = {rr.t[0], rr.err[0]};
    s.r1 = {rr.t[1], rr.err[1]};
    s.kind = up ? S::between : S::outside;
  }
  return s;
}

// t = (zc − z0)/z1: two roundings, |t − t*| ≤ 2u|t|(1 + 4u), plus underflow
detail::SlabSet<TBound> slab_set_r(double zmin, double zmax, const Ray& r) {
  const auto z = fast::slab_set(zmin, zmax, r.origin.z, r.dir.z);
  detail::SlabSet<TBound> out;
  out.kind = detail::SlabSet<TBound>::Kind(z.kind);
  out.s0 = z.s0;
  out.s1 = z.s1;
  auto bound = [](double t) { return TBound{t, 2 * u * std::abs(t) * (1 + 4 * u) + 0x1p-1074}; };
  if (z.c0) out.c0 = bound(*z.c0);
  if (z.c1) out.c1 = bound(*z.c1);
  return out;
}

template <class S>
auto robust_events(const S& s, const Ray& r, bool* inside) {
  const auto pieces = CappedR::combine(RobustKernel{}, side_set_r<is_cone<S>>(r), slab_set_r(s.zmin, s.zmax, r));
  std::optional<TBound> tmax;
  if (!std::isinf(r.tmax)) tmax = TBound{r.tmax, 0};
  return *CappedR::events(RobustKernel{}, *pieces, TBound{r.tmin, 0}, tmax, inside);
}

template <class S>
Hit robust_event_hit(const S& s, const Ray& r, Query q, const detail::CEvent<TBound>& e) {
  Hit h;
  h.t = e.t.t;
  h.t_err = e.t.err;
  h.has = out::t;
  h.degenerate = e.degenerate;
  if (q.wants(out::point) || q.wants(out::normal) || q.wants(out::uv)) {
    robust_point(r, e.t, h);
    if (!q.wants(out::point)) h.has &= ~out::point;
    fast::capped_normal_uv(s.zmin, s.zmax, is_cone<S>, e.surf, h.point, q, h);
  }
  return h;
}

// as every robust tier: conservative against tmin (t − err ≥ tmin), a non-finite bound is no hit
bool robust_keep(const detail::CEvent<TBound>& e, const Ray& r) {
  return std::isfinite(e.t.err) && (e.degenerate || e.t.t - e.t.err >= r.tmin);
}

template <class S>
std::optional<Hit> capped_intersect(const S& s, const Ray& r, Query q) {
  if constexpr (std::is_same_v<S, Cylinder>)
    if (cylinder_clear_miss(r)) return std::nullopt;
  for (const auto& e : robust_events(s, r, nullptr))
    if (robust_keep(e, r)) return robust_event_hit(s, r, q, e);
  return std::nullopt;
}

template <class S>
Crossings capped_crossings(const S& s, const Ray& r, Query q) {
  Crossings x;
  x.solid = true;
  for (const auto& e : robust_events(s, r, &x.inside_at_tmin))
    if (robust_keep(e, r)) x.events.push_back({robust_event_hit(s, r, q, e), e.kind, -1});
  return x;
}

}  // namespace

std::optional<Hit> intersect(const Cylinder& s, const Ray& r, Query q, long* /*prim: none*/) { return capped_intersect(s, r, q); }
std::optional<Hit> intersect(const Cone& s, const Ray& r, Query q, long* /*prim: none*/) { return capped_intersect(s, r, q); }
Crossings crossings(const Cylinder& s, const Ray& r, Query q) { return capped_crossings(s, r, q); }
Crossings crossings(const Cone& s, const Ray& r, Query q) { return capped_crossings(s, r, q); }

}  // namespace robust
}  // namespace raycert
