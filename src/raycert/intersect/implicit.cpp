// The implicit surface's fast and robust tiers and the helpers certified shares
// (intersect/implicit.h).
#include "raycert/intersect/implicit.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "raycert/intersect/implicit_stats.h"

namespace raycert {

// --- the interval operations of the search -----------------------------------------------
Interval IntervalSearchOps::mid(const Interval& x) const {
  double m;
  if (std::isinf(x.lo) || std::isinf(x.hi)) m = x.mid();
  else m = x.lo + (x.hi - x.lo) * 0.5;
  if (!(m >= x.lo)) m = x.lo;
  if (!(m <= x.hi)) m = x.hi;
  return Interval(m);
}
bool IntervalSearchOps::splittable(const Interval& x) const {
  const double m = mid(x).lo;
  return m > x.lo && m < x.hi;
}
std::pair<Interval, Interval> IntervalSearchOps::split(const Interval& x) const {
  const double m = mid(x).lo;
  return {Interval(x.lo, m), Interval(m, x.hi)};
}
// within 8 ulps: splitting further cannot narrow what rounding blurs
bool IntervalSearchOps::near_floor(const Interval& x) const {
  const double a = std::max(std::fabs(x.lo), std::fabs(x.hi));
  const double ulp = std::nextafter(a, INFINITY) - a;
  return x.width() <= 8 * ulp;
}
Interval IntervalSearchOps::inflate(const Interval& h) const {
  const double w = h.width();
  return {std::nextafter(h.lo - w, -INFINITY), std::nextafter(h.hi + w, INFINITY)};
}

namespace {
std::atomic<long> work_limit_hits{0};
}  // namespace
long implicit_work_limit_hits() { return work_limit_hits.load(std::memory_order_relaxed); }
void count_implicit_work_limit_hit() { work_limit_hits.fetch_add(1, std::memory_order_relaxed); }

namespace {
std::atomic<long> ball_narrowings{0}, mpfi_narrowings{0};
}  // namespace
ImplicitNarrowings implicit_narrowings() {
  return {ball_narrowings.load(std::memory_order_relaxed), mpfi_narrowings.load(std::memory_order_relaxed)};
}
void count_implicit_narrowing(bool on_balls) {
  (on_balls ? ball_narrowings : mpfi_narrowings).fetch_add(1, std::memory_order_relaxed);
}

namespace implicit_detail {

namespace {
std::array<Interval, 3> as_intervals(const Vec3d& v) { return {Interval(v.x), Interval(v.y), Interval(v.z)}; }
}  // namespace

Clip clip(const Implicit& s, const Ray& r) {
  Clip c;
  Interval enter(r.tmin), exit(r.tmax);
  for (int k = 0; k < 3; ++k) {
    const double o = r.origin[k], d = r.dir[k];
    if (d == 0) {
      if (o < s.lo[k] || o > s.hi[k]) return c;  // parallel to the slab, outside: exact
      continue;
    }
    Interval a = (Interval(s.lo[k]) - Interval(o)) / Interval(d);
    Interval b = (Interval(s.hi[k]) - Interval(o)) / Interval(d);
    if (d < 0) std::swap(a, b);
    enter = {std::max(enter.lo, a.lo), std::max(enter.hi, a.hi)};
    exit = {std::min(exit.lo, b.lo), std::min(exit.hi, b.hi)};
  }
  if (enter.lo > exit.hi) return c;  // certainly empty
  c.miss = false;
  c.enter = enter;
  c.exit = exit;
  return c;
}

RootSearch<Interval> search(const Implicit& s, const Ray& r, const Clip& c, Mode mode) {
  ImplicitAlong<Interval> F(*s.f, as_intervals(r.origin), as_intervals(r.dir));
  auto found = find_roots(F, IntervalSearchOps{}, c.range(), mode);
  if (found.work_limit) count_implicit_work_limit_hit();
  return found;
}

double polish(const Implicit& s, const Ray& r, const Interval& enc) {
  std::vector<Dual<double, 1>> scratch;
  double t = IntervalSearchOps{}.mid(enc).lo;
  for (int i = 0; i < 4; ++i) {
    std::array<Dual<double, 1>, 3> x;
    for (int k = 0; k < 3; ++k) x[std::size_t(k)] = Dual<double, 1>(r.origin[k] + t * r.dir[k], {r.dir[k]});
    const Dual<double, 1> f = eval(*s.f, x[0], x[1], x[2], scratch);
    if (!std::isfinite(f.v) || !std::isfinite(f.d[0]) || f.d[0] == 0) break;
    const double tn = t - f.v / f.d[0];
    if (!(tn >= enc.lo && tn <= enc.hi) || tn == t) break;
    t = tn;
  }
  return t;
}

void outputs(const Implicit& s, const Ray& r, Query q, Hit& h) {
  if (!q.wants(out::point) && !q.wants(out::normal)) return;
  const Vec3d p = r.origin + h.t * r.dir;
  if (q.wants(out::point)) {
    h.point = p;
    h.has |= out::point;
  }
  if (q.wants(out::normal)) {
    std::vector<Dual<double, 3>> scratch;
    const Dual<double, 3> g = eval(*s.f, Dual<double, 3>::variable(p.x, 0), Dual<double, 3>::variable(p.y, 1),
                                   Dual<double, 3>::variable(p.z, 2), scratch);
    const Vec3d n{g.d[0], g.d[1], g.d[2]};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (len > 0 && std::isfinite(len)) {
      h.normal = (1 / len) * n;
      h.has |= out::normal;
    }
  }
}

Hit item_hit(const Implicit& s, const Ray& r, Query q, const RootItem<Interval>& it) {
  Hit h;
  if (it.isolated) {
    h.t = polish(s, r, it.enc);
    h.t_err = std::max(h.t - it.enc.lo, it.enc.hi - h.t);
  } else {
    h.t = IntervalSearchOps{}.mid(it.enc).lo;
    h.t_err = std::max(h.t - it.enc.lo, it.enc.hi - h.t);
    h.undecided = true;
    h.tangent = true;  // a possible tangency (or roots too close to separate)
  }
  h.has = out::t;
  outputs(s, r, q, h);
  // |P − P*| ≤ |p1|·t_err + the rounding of o + t·d (one ulp of each coordinate's size)
  if (h.has & out::point) {
    double e = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = std::fabs(r.origin[k]) + std::fabs(h.t * r.dir[k]);
      e = std::max(e, std::fabs(r.dir[k]) * h.t_err * (1 + 0x1p-50) + a * 0x1p-51);
    }
    h.point_err = e;
  }
  return h;
}

}  // namespace implicit_detail

// --- fast: sampling ----------------------------------------------------------------------
namespace fast {

namespace {

// The most samples per ray (a step far smaller than the box is clamped to this).
constexpr long max_samples = 1L << 20;

struct Sampler {
  const Implicit& s;
  const Ray& r;
  std::vector<double> scratch;
  double f(double t) {
    const Vec3d p = r.origin + t * r.dir;
    return eval(*s.f, p.x, p.y, p.z, scratch);
  }
  // a sign change on [a, b] (fa·fb < 0) bisected to adjacent doubles
  double bisect(double a, double b, double fa) {
    for (int i = 0; i < 200; ++i) {
      const double m = a + (b - a) * 0.5;
      if (m <= a || m >= b) break;
      const double fm = f(m);
      if (fm == 0) return m;
      if ((fm < 0) == (fa < 0)) {
        a = m;
        fa = fm;
      } else {
        b = m;
      }
    }
    return a + (b - a) * 0.5;
  }
};

// every root found by sampling (mode first: the first), increasing
template <class Emit>
void sample_roots(const Implicit& s, const Ray& r, bool first, Emit&& emit) {
  double t0 = r.tmin, t1 = r.tmax;
  for (int k = 0; k < 3; ++k) {
    const double o = r.origin[k], d = r.dir[k];
    if (d == 0) {
      if (o < s.lo[k] || o > s.hi[k]) return;
      continue;
    }
    double a = (s.lo[k] - o) / d, b = (s.hi[k] - o) / d;
    if (d < 0) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (!(t0 <= t1)) return;
  const double len = std::sqrt(dot(r.dir, r.dir));
  const double dt = s.step / len;
  const double span = t1 - t0;
  long n = std::isfinite(span / dt) ? long(std::ceil(span / dt)) : max_samples;
  n = std::clamp(n, 1L, max_samples);
  Sampler sm{s, r, {}};
  double ta = t0, fa = sm.f(t0);
  if (fa == 0) {
    emit(t0);
    if (first) return;
  }
  for (long i = 1; i <= n; ++i) {
    const double tb = i == n ? t1 : t0 + span * (double(i) / double(n));
    const double fb = sm.f(tb);
    if (fb == 0) {
      emit(tb);
      if (first) return;
    } else if (fa != 0 && std::isfinite(fa) && std::isfinite(fb) && (fa < 0) != (fb < 0)) {
      emit(sm.bisect(ta, tb, fa));
      if (first) return;
    }
    ta = tb;
    fa = fb;
  }
}

}  // namespace

std::optional<Hit> intersect(const ImplicitT<double>& p, const Ray& r, Query q, long*) {
  std::optional<Hit> h;
  sample_roots(p.s, r, true, [&](double t) {
    Hit x;
    x.t = t;
    x.has = out::t;
    implicit_detail::outputs(p.s, r, q, x);
    h = x;
  });
  return h;
}

Crossings crossings(const ImplicitT<double>& p, const Ray& r, Query q) {
  Crossings c;
  sample_roots(p.s, r, false, [&](double t) {
    Hit x;
    x.t = t;
    x.has = out::t;
    implicit_detail::outputs(p.s, r, q, x);
    c.events.push_back({x, EventKind::cross, -1});
  });
  return c;
}

}  // namespace fast

// --- robust: the interval search ---------------------------------------------------------
namespace robust {

std::optional<Hit> intersect(const Implicit& s, const Ray& r, Query q, long*) {
  const auto c = implicit_detail::clip(s, r);
  if (c.miss) return std::nullopt;
  const auto found = implicit_detail::search(s, r, c, Mode::first);
  if (found.items.empty()) return std::nullopt;
  return implicit_detail::item_hit(s, r, q, found.items.front());
}

Crossings crossings(const Implicit& s, const Ray& r, Query q) {
  Crossings x;
  const auto c = implicit_detail::clip(s, r);
  if (c.miss) return x;
  const auto found = implicit_detail::search(s, r, c, Mode::all);
  for (const auto& it : found.items)
    x.events.push_back({implicit_detail::item_hit(s, r, q, it), it.isolated ? EventKind::cross : EventKind::touch, -1});
  return x;
}

}  // namespace robust

}  // namespace raycert
