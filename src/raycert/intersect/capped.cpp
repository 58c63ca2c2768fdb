// The capped solids (cylinder and cone, SEED-NOTES §14) in the robust tier and the
// certified filter: what the two share, templated on the shape; each shape's entry points
// at the end of each namespace. Fast: intersect/capped.h; exact: capped_exact.cpp.
#include "raycert/intersect/cone.h"
#include "raycert/intersect/cylinder.h"

#include <algorithm>
#include <cmath>

#include "raycert/core/dd.h"
#include "raycert/core/fp_constants.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"
#include "raycert/roots/quadratic.h"

namespace raycert {
namespace {

constexpr double u = fp::unit_roundoff;

template <class S>
constexpr bool is_cone = std::is_same_v<S, Cone>;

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

using detail::TBound;

// The cheap stage of robust's and certified's first hit: the common case — the side's
// roots r0 < r1 in plain double, both caps finite and crossed at c0 < c1 — decided when
// every comparison the general paths make is clear by more than twice the two bounds, so
// that its answer is the one they would give: the first event (its t within its bound, on
// the side or a cap) or a miss. Against the ray's range, robust keeps an event at
// t − err ≥ tmin and none beyond tmax (as robust_keep); with `exact_range` (certified) an
// event within its bound of tmin or tmax leaves the ray undecided.
//   a, b, c of x² + y² (− z²) (− 1) along the ray: sums of 2 (3) products and a constant,
//   within γ(3) (γ(4)) of Σ|terms| (Higham §3); D from the cross product (below). The
//   roots are used when their bounds are within 64u of |t|, as the sphere's cheap stage.
struct QuickEvent {
  enum What { undecided, miss, hit } what = undecided;
  detail::CEvent<TBound> e;
};

template <class S>
QuickEvent quick_event(const S& s, const Ray& r, bool exact_range) {
  using Q = QuickEvent;
  const Q undecided{}, miss{Q::miss, {}};
  if (std::isinf(s.zmin) || std::isinf(s.zmax) || r.dir.z == 0) return undecided;
  const Vec3d& o = r.origin;
  const Vec3d& d = r.dir;
  double a = d.x * d.x + d.y * d.y, b = o.x * d.x + o.y * d.y, c = o.x * o.x + o.y * o.y;
  double ma = a, mb = std::abs(o.x * d.x) + std::abs(o.y * d.y), mc = c;
  if constexpr (is_cone<S>) {
    a -= d.z * d.z;
    b -= o.z * d.z;
    c -= o.z * o.z;
    ma += d.z * d.z;
    mb += std::abs(o.z * d.z);
    mc += o.z * o.z;
  } else {
    c -= 1;
    mc += 1;
  }
  constexpr double g = 4.01 * u;
  const double ea = g * ma + 0x1p-1070, eb = g * mb + 0x1p-1070, ec = g * mc + 0x1p-1070;
  const bool up = a > ea, down = a < -ea;  // the sign of a, decided
  if (!(up || down) || !std::isfinite(ma + mb + mc)) return undecided;
  // D = b² − a·c without its cancellation, by Lagrange's identity with w = o × p1: the
  // cylinder's D = (x1² + y1²) − w_z², the cone's D = w_x² + w_y² − w_z² (the same identity
  // for the form x² + y² − z²). Each w_i = p − m within γ(2)·(|p| + |m|); the squares and
  // sums within γ(3) (γ(4) with a's bound) of their magnitudes.
  const auto wc = [&](double p, double m, double& e) {
    e = 2.01 * u * (std::abs(p) + std::abs(m)) + 0x1p-1070;
    return p - m;
  };
  double ewz, D, eD;
  const double wz = wc(o.x * d.y, o.y * d.x, ewz);
  if constexpr (is_cone<S>) {
    double ewx, ewy;
    const double wx = wc(o.y * d.z, o.z * d.y, ewx), wy = wc(o.z * d.x, o.x * d.z, ewy);
    D = wx * wx + wy * wy - wz * wz;
    eD = 3.01 * u * (wx * wx + wy * wy + wz * wz) + (2 * std::abs(wx) + ewx) * ewx + (2 * std::abs(wy) + ewy) * ewy +
         (2 * std::abs(wz) + ewz) * ewz;
  } else {
    D = a - wz * wz;
    eD = ea + 3.01 * u * (a + wz * wz) + (2 * std::abs(wz) + ewz) * ewz;
  }
  eD *= 1 + 8 * u;
  if (!std::isfinite(D) || !std::isfinite(eD)) return undecided;
  // the side's set along the ray: up to two intervals, an empty end infinite
  struct End {
    bool finite;
    TBound t;
  };
  struct Interval {
    End lo, hi;
  };
  Interval side[2];
  int ns = 0;
  if (D + eD < 0) {  // no real root: nothing (a > 0) or everything (a < 0)
    if (up) return miss;
    side[ns++] = {{false, {}}, {false, {}}};
  } else {
    const auto rr = roots::solve_with_discriminant(a, b, c, D, ea, eb, ec, eD);
    if (rr.n != 2 || rr.near_tangent) return undecided;
    for (int k = 0; k < 2; ++k)
      if (!(rr.err[k] <= 64 * u * std::abs(rr.t[k]))) return undecided;
    const TBound r0{rr.t[0], rr.err[0]}, r1{rr.t[1], rr.err[1]};
    if (!(r1.t - r1.err > r0.t + r0.err)) return undecided;  // root k's enclosure is exact root k's
    if (up) side[ns++] = {{true, r0}, {true, r1}};
    else {
      side[ns++] = {{false, {}}, {true, r0}};
      side[ns++] = {{true, r1}, {false, {}}};
    }
  }
  // the caps, as slab_set_r bounds them
  const auto cap = [&](double zc) {
    const double t = (zc - o.z) / d.z;
    return TBound{t, 2 * u * std::abs(t) * (1 + 4 * u) + 0x1p-1074};
  };
  const bool rising = d.z > 0;
  const TBound c0 = cap(rising ? s.zmin : s.zmax), c1 = cap(rising ? s.zmax : s.zmin);
  const detail::Surf s0 = rising ? detail::Surf::lo : detail::Surf::hi, s1 = rising ? detail::Surf::hi : detail::Surf::lo;
  const auto clear = [](const TBound& x, const TBound& y) { return std::abs(x.t - y.t) > 2 * (x.err + y.err); };
  // each side interval cut by the slab [c0, c1], then its ends as events in order
  for (int k = 0; k < ns; ++k) {
    if ((side[k].lo.finite && !clear(side[k].lo.t, c0)) || (side[k].hi.finite && !clear(side[k].hi.t, c1)))
      return undecided;
    detail::CEvent<TBound> in, out;
    const bool side_in = side[k].lo.finite && side[k].lo.t.t > c0.t;
    in.t = side_in ? side[k].lo.t : c0;
    in.surf = side_in ? detail::Surf::side : s0;
    const bool side_out = side[k].hi.finite && side[k].hi.t.t < c1.t;
    out.t = side_out ? side[k].hi.t : c1;
    out.surf = side_out ? detail::Surf::side : s1;
    out.kind = EventKind::leave;
    if (!clear(in.t, out.t)) return undecided;
    if (in.t.t > out.t.t) continue;  // this interval and the slab do not meet
    for (const auto* e : {&in, &out}) {
      const double lo = e->t.t - e->t.err, hi = e->t.t + e->t.err;
      if (!exact_range) {
        if (e->t.t > r.tmax) return miss;
        if (lo >= r.tmin) return {Q::hit, *e};
        continue;
      }
      if (lo > r.tmax) return miss;
      if (lo >= r.tmin && hi <= r.tmax) return {Q::hit, *e};
      if (!(hi < r.tmin)) return undecided;  // within its bound of tmin or tmax
    }
  }
  return miss;
}

}  // namespace

namespace certified {
namespace {
using detail::B;
using detail::BV;
using detail::croots;
}  // namespace

namespace {

// The side's set from bounded coefficients; empty optional: undecided.
// With t0 ≠ 0, solved from the origin moved to P(t0) (detail::shifted_origin), the
// roots moved back.
template <class R, bool cone>
std::optional<detail::SideSet<B>> side_set_b(const R& r, double t0) {
  using S = detail::SideSet<B>;
  const BV o = detail::shifted_origin(r, t0), d = detail::dir_of(r);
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
    s.r0 = -C / (Bc * 2.0) + B::exact(t0);
    if (!std::isfinite(s.r0.err)) return std::nullopt;
    s.kind = sb > 0 ? S::below : S::above;
    return s;
  }
  const B D = Bc * Bc - A * C;
  int n;
  B t[2];
  bool tangent;
  if (!croots(A, Bc, C, D, n, t, tangent)) return std::nullopt;
  if (t0 != 0)
    for (int k = 0; k < n; ++k) t[k] = t[k] + B::exact(t0);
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

// The vertex of the side's quadratic along the ray, in double (see detail::vertex_shift).
template <class R, bool cone>
double side_vertex_shift(const R& r) {
  const BV o = detail::origin_of(r), d = detail::dir_of(r);
  double a = d.x.v.hi * d.x.v.hi + d.y.v.hi * d.y.v.hi, b = o.x.v.hi * d.x.v.hi + o.y.v.hi * d.y.v.hi;
  if constexpr (cone) {
    a -= d.z.v.hi * d.z.v.hi;
    b -= o.z.v.hi * d.z.v.hi;
  }
  return detail::vertex_shift(a, b);
}

template <class S, class R>
auto certified_events(const S& s, const R& r, bool* inside, double t0 = 0)
    -> std::optional<detail::Few<detail::CEvent<B>, 6>> {
  const auto side = side_set_b<R, is_cone<S>>(r, t0);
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
  if constexpr (std::is_same_v<R, Ray>) {
    if constexpr (std::is_same_v<S, Cylinder>)
      if (cylinder_clear_miss(r)) return {Verdict::miss, {}};  // a miss costs less than a hit
    // the cheap stage decides the miss or the first event; its t from one Newton step (the
    // side) or the cap's quotient in double-double
    const QuickEvent qe = quick_event(s, r, true);
    if (qe.what == QuickEvent::miss) return {Verdict::miss, {}};
    if (qe.what == QuickEvent::hit) {
      if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
      detail::CEvent<B> e;
      e.surf = qe.e.surf;
      e.kind = qe.e.kind;
      bool ok = true;
      if (e.surf == detail::Surf::side) {
        constexpr int cyl[3] = {1, 1, 0}, cone[3] = {1, 1, -1};
        ok = detail::newton_step(r, Vec3d{0, 0, 0}, is_cone<S> ? cone : cyl, DD{is_cone<S> ? 0.0 : 1.0, 0}, qe.e.t.t,
                                 qe.e.t.err, e.t);
      } else {
        e.t = (B::exact(e.surf == detail::Surf::lo ? s.zmin : s.zmax) - B::exact(r.origin.z)) / B::exact(r.dir.z);
      }
      Filtered g;
      if (ok && certified_event_hit(s, r, q, e, g.hit)) {
        g.t = e.t;
        g.verdict = Verdict::hit;
        return g;
      }
    }
  }
  auto from = [&](double t0) -> Filtered {
    const auto ev = certified_events(s, r, nullptr, t0);
    if (!ev) return {};
    if (ev->empty()) return {Verdict::miss, {}};
    if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
    Filtered g;
    if (!certified_event_hit(s, r, q, ev->front(), g.hit)) return {};
    g.t = ev->front().t;
    g.verdict = Verdict::hit;
    return g;
  };
  // a far origin's discriminant cancels: solved from near the axis (detail::with_shift)
  return detail::with_shift(r, side_vertex_shift<R, is_cone<S>>(r), from,
                            [](const Filtered& g) { return g.verdict == Verdict::undecided; });
}

template <class S, class R>
std::optional<Crossings> capped_crossings_filter(const S& s, const R& r, Query q, std::vector<B>* ts = nullptr) {
  if (!detail::ray_in_range(r) || !in_certified_range(std::isinf(s.zmin) ? 0 : s.zmin) ||
      !in_certified_range(std::isinf(s.zmax) ? 0 : s.zmax))
    return std::nullopt;
  auto from = [&](double t0) -> std::optional<Crossings> {
    Crossings x;
    x.solid = true;
    const auto ev = certified_events(s, r, &x.inside_at_tmin, t0);
    if (!ev) return std::nullopt;
    for (const auto& e : *ev) {
      Hit h;
      if (!certified_event_hit(s, r, Query{Mode::all, q.outputs | out::t}, e, h)) return std::nullopt;
      x.events.push_back({h, e.kind, -1});
    }
    if (ts)
      for (const auto& e : *ev) ts->push_back(e.t);
    return x;
  };
  return detail::with_shift(r, side_vertex_shift<R, is_cone<S>>(r), from,  // as capped_filter
                            [](const std::optional<Crossings>& x) { return !x; });
}

}  // namespace

Filtered filter(const Cylinder& s, const Ray& r, Query q, long*) { return capped_filter(s, r, q); }
Filtered filter(const Cone& s, const Ray& r, Query q, long*) { return capped_filter(s, r, q); }
Filtered filter(const Cylinder& s, const BRay& r, Query q, long*) { return capped_filter(s, r, q); }
Filtered filter(const Cone& s, const BRay& r, Query q, long*) { return capped_filter(s, r, q); }

FilteredCrossings filter_crossings(const Cylinder& s, const Ray& r, Query q) {
  return decided(capped_crossings_filter(s, r, q));
}
FilteredCrossings filter_crossings(const Cone& s, const Ray& r, Query q) { return decided(capped_crossings_filter(s, r, q)); }
FilteredCrossings filter_crossings(const Cylinder& s, const BRay& r, Query q, std::vector<Bounded>* ts) {
  return decided(capped_crossings_filter(s, r, q, ts));
}
FilteredCrossings filter_crossings(const Cone& s, const BRay& r, Query q, std::vector<Bounded>* ts) {
  return decided(capped_crossings_filter(s, r, q, ts));
}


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

// robust's cheap stage (quick_event above): the event's hit, or a miss
template <class S>
std::optional<std::optional<Hit>> capped_quick(const S& s, const Ray& r, Query q) {
  const QuickEvent qe = quick_event(s, r, false);
  if (qe.what == QuickEvent::undecided) return std::nullopt;
  if (qe.what == QuickEvent::miss) return std::optional<Hit>{};
  return std::optional<Hit>{robust_event_hit(s, r, q, qe.e)};
}

template <class S>
std::optional<Hit> capped_intersect(const S& s, const Ray& r, Query q) {
  if constexpr (std::is_same_v<S, Cylinder>)
    if (cylinder_clear_miss(r)) return std::nullopt;
  if (auto quick = capped_quick(s, r, q)) return *quick;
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
