// The implicit surface's exact tier (the reference) and its certified tier.
//
// exact: the ray clipped to the box and [tmin, tmax] in rationals. A polynomial formula
// goes to the algebraic machinery (implicit_exact.h): exact roots, multiplicities, t
// correctly rounded. Any other formula: implicit_search.h's search in MPFI intervals at
// 128 bits (the t floor 2^-64 relative), again at 320 bits (floor 2^-106) when the first
// answer is not decided; each isolated root is then narrowed by interval Newton at growing
// precision (up to 2048 bits) until its enclosure rounds to one double (t, and each point
// coordinate asked for) and lies on one side of each clip end. What stays open is
// `undecided`: an unresolved region (a tangency, roots closer than the floor, the work
// limit), or a root that sits on a rounding boundary or a clip end to 2048 bits. The
// rational t of ExactHit is the centre of the final enclosure (within 2^-(p−8)·|t| of the
// root): the one place where the reference holds an approximation (docs/guarantees.md).
//
// certified: robust's search in double intervals (implicit.cpp); the first item, when it is
// an isolated root certainly inside the clip, narrowed from its double enclosure by interval
// Newton on balls with a double-double centre (core/ball.h; two or three steps, about 100
// bits) until t and the point round to one double each, or, where that stalls, in 128-bit
// MPFI. Everything else goes to exact.
#include <mpfi.h>
#include <mpfr.h>

#include <gmpxx.h>

#include <algorithm>
#include <cmath>

#include "raycert/core/ball.h"
#include "raycert/exact/certified_impl.h"
#include "raycert/exact/implicit_exact.h"
#include "raycert/exact/mpfi_num.h"
#include "raycert/intersect/implicit.h"
#include "raycert/intersect/implicit_stats.h"

namespace raycert::exact {
namespace {

// --- the search's operations on MPFI -----------------------------------------------------
struct MpfiOps {
  long floor_bits = 64;  // X is split while its width exceeds 2^-floor_bits · max(|X|, 2^-1000)

  [[nodiscard]] Mpfi hull(const Mpfi& a, const Mpfi& b) const {
    if (a.is_empty()) return b;
    if (b.is_empty()) return a;
    Mpfi r;
    mpfi_union(r.get(), a.get(), b.get());
    return r;
  }
  [[nodiscard]] Mpfi meet(const Mpfi& a, const Mpfi& b) const {
    if (a.is_empty() || b.is_empty()) return Mpfi::empty();
    if (mpfr_cmp(a.hi(), b.lo()) < 0 || mpfr_cmp(b.hi(), a.lo()) < 0) return Mpfi::empty();
    Mpfi r;
    mpfi_intersect(r.get(), a.get(), b.get());
    return r;
  }
  [[nodiscard]] bool empty(const Mpfi& a) const { return a.is_empty(); }
  [[nodiscard]] bool has_zero(const Mpfi& a) const { return a.has_zero(); }
  [[nodiscard]] bool positive(const Mpfi& a) const { return !a.is_empty() && mpfr_sgn(a.lo()) > 0; }
  [[nodiscard]] bool unbounded(const Mpfi& a) const { return !a.is_empty() && (mpfr_inf_p(a.lo()) || mpfr_inf_p(a.hi())); }
  [[nodiscard]] Mpfi mid(const Mpfi& x) const {
    Mpfi m;
    mpfr_t c;
    mpfr_init2(c, mpfi_get_prec(x.get()));
    mpfi_mid(c, x.get());
    mpfi_set_fr(m.get(), c);
    mpfr_clear(c);
    return m;
  }
  // max(|lo|, |hi|, 2^-1000) · 2^-bits
  void floor_width(mpfr_t out, const Mpfi& x, long bits) const {
    mpfr_t a;
    mpfr_init2(a, 64);
    mpfr_abs(out, x.lo(), MPFR_RNDU);
    mpfr_abs(a, x.hi(), MPFR_RNDU);
    mpfr_max(out, out, a, MPFR_RNDU);
    mpfr_set_ui_2exp(a, 1, -1000, MPFR_RNDU);
    mpfr_max(out, out, a, MPFR_RNDU);
    mpfr_mul_2si(out, out, -bits, MPFR_RNDU);
    mpfr_clear(a);
  }
  [[nodiscard]] bool wider_than(const Mpfi& x, long bits) const {
    mpfr_t w, f;
    mpfr_inits2(64, w, f, static_cast<mpfr_ptr>(nullptr));
    mpfi_diam_abs(w, x.get());
    floor_width(f, x, bits);
    const bool r = mpfr_cmp(w, f) > 0;
    mpfr_clears(w, f, static_cast<mpfr_ptr>(nullptr));
    return r;
  }
  [[nodiscard]] bool splittable(const Mpfi& x) const {
    if (!mpfr_number_p(x.lo()) || !mpfr_number_p(x.hi())) return false;
    const Mpfi m = mid(x);
    return mpfr_cmp(m.lo(), x.lo()) > 0 && mpfr_cmp(m.lo(), x.hi()) < 0 && wider_than(x, floor_bits);
  }
  [[nodiscard]] std::pair<Mpfi, Mpfi> split(const Mpfi& x) const {
    const Mpfi m = mid(x);
    Mpfi a = x, b = x;
    mpfr_set(&a.get()->right, m.lo(), MPFR_RNDU);
    mpfr_set(&b.get()->left, m.lo(), MPFR_RNDD);
    return {a, b};
  }
  [[nodiscard]] bool inside(const Mpfi& n, const Mpfi& x) const {
    return mpfr_cmp(n.lo(), x.lo()) > 0 && mpfr_cmp(n.hi(), x.hi()) < 0;
  }
  [[nodiscard]] bool shrank(const Mpfi& xn, const Mpfi& x) const {
    mpfr_t a, b;
    mpfr_inits2(64, a, b, static_cast<mpfr_ptr>(nullptr));
    mpfi_diam_abs(a, xn.get());
    mpfi_diam_abs(b, x.get());
    mpfr_mul_d(b, b, 0.875, MPFR_RNDD);
    const bool r = mpfr_cmp(a, b) < 0;
    mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
    return r;
  }
  [[nodiscard]] bool near_floor(const Mpfi& x) const { return !wider_than(x, floor_bits - 3); }
  [[nodiscard]] bool touch(const Mpfi& h, const Mpfi& p) const { return mpfr_cmp(p.lo(), h.hi()) <= 0; }
  [[nodiscard]] Mpfi inflate(const Mpfi& h) const {
    mpfr_t w;
    mpfr_init2(w, mpfi_get_prec(h.get()));
    mpfi_diam_abs(w, h.get());
    Mpfi r = h;
    mpfr_sub(&r.get()->left, h.lo(), w, MPFR_RNDD);
    mpfr_add(&r.get()->right, h.hi(), w, MPFR_RNDU);
    mpfr_clear(w);
    return r;
  }
  [[nodiscard]] bool overlap(const Mpfi& a, const Mpfi& b) const {
    return !(mpfr_cmp(a.hi(), b.lo()) < 0 || mpfr_cmp(b.hi(), a.lo()) < 0);
  }
};

// --- the clip in rationals ------------------------------------------------------------------
struct ExactClip {
  bool miss = true;
  mpq_class enter, exit;
};

ExactClip exact_clip(const Implicit& s, const ExactRay& r) {
  ExactClip c;
  mpq_class enter = r.tmin;
  std::optional<mpq_class> exit = r.tmax;
  for (std::size_t k = 0; k < 3; ++k) {
    const mpq_class lo(s.lo[int(k)]), hi(s.hi[int(k)]);
    const mpq_class& o = r.origin[k];
    const mpq_class& d = r.dir[k];
    if (sgn(d) == 0) {
      if (o < lo || o > hi) return c;
      continue;
    }
    mpq_class a = (lo - o) / d, b = (hi - o) / d;
    if (sgn(d) < 0) std::swap(a, b);
    if (a > enter) enter = a;
    if (!exit || b < *exit) exit = b;
  }
  if (!exit || enter > *exit) return c;  // (a ray with a direction always leaves the box)
  c.miss = false;
  c.enter = enter;
  c.exit = *exit;
  return c;
}

std::array<Mpfi, 3> mpfi3(const std::array<mpq_class, 3>& v) { return {Mpfi(v[0]), Mpfi(v[1]), Mpfi(v[2])}; }

int cmp_q(mpfr_srcptr x, const mpq_class& q) { return mpfr_cmp_q(x, q.get_mpq_t()); }

// --- narrowing an isolated root ----------------------------------------------------------
constexpr mpfr_prec_t max_precision = 2048;

struct Narrowed {
  bool decided = false;   // t (and the asked point) rounded, inside the clip
  bool outside = false;   // proved outside the clip: not a hit
  double t = 0;
  Vec3d point{};
  mpq_class t_q;          // the enclosure's centre
};

// X encloses exactly one simple root of F* (proved). Narrow it by interval Newton from
// precision p, raising it up to p_max, until every decision is taken (the clip's, when c is
// given: certified has decided it already).
Narrowed narrow(const Implicit& s, const ExactRay& r, const ExactClip* c, Query q, Mpfi X, mpfr_prec_t p,
                mpfr_prec_t p_max = max_precision) {
  Narrowed out;
  const MpfiOps ops;
  // the decisions on the current X: 1 decided, −1 outside the clip, 0 open
  const auto decide = [&](mpfr_prec_t prec) {
    bool ok = true;
    if (c) {
      if (cmp_q(X.hi(), c->enter) < 0 || cmp_q(X.lo(), c->exit) > 0) return -1;
      ok = cmp_q(X.lo(), c->enter) >= 0 && cmp_q(X.hi(), c->exit) <= 0;
    }
    const double tl = mpfr_get_d(X.lo(), MPFR_RNDN), th = mpfr_get_d(X.hi(), MPFR_RNDN);
    ok = ok && tl == th;
    Vec3d P{};
    if (ok && q.wants(out::point))
      for (std::size_t k = 0; k < 3 && ok; ++k) {
        const Mpfi pk = Mpfi(r.origin[k]) + X * Mpfi(r.dir[k]);
        const double a = mpfr_get_d(pk.lo(), MPFR_RNDN), b = mpfr_get_d(pk.hi(), MPFR_RNDN);
        ok = a == b;
        P[int(k)] = a;
      }
    if (!ok) return 0;
    out.decided = true;
    out.t = tl;
    out.point = P;
    mpfr_t mid;
    mpfr_init2(mid, prec);
    mpfi_mid(mid, X.get());
    mpfr_get_q(out.t_q.get_mpq_t(), mid);
    mpfr_clear(mid);
    return 1;
  };
  // certified (no clip given) stops at the first Newton step that decides; exact narrows
  // on until Newton stalls, so that its rational t is the centre of a 2^-(p−8)-wide enclosure
  const bool tight = c != nullptr;
  for (;;) {
    const MpfiPrecision guard(p);
    {  // X at this precision (outward)
      Mpfi Y;
      mpfi_set(Y.get(), X.get());
      X = Y;
    }
    ImplicitAlong<Mpfi> F(*s.f, mpfi3(r.origin), mpfi3(r.dir));
    for (int iter = 0; iter < 40; ++iter) {
      const Dual<Mpfi, 1> b = F.both(X, ops);
      if (b.d[0].has_zero() || b.d[0].is_empty() || !F.continuous) break;
      const Mpfi m = ops.mid(X);
      const Mpfi N = m - F.value(m) / b.d[0];
      const Mpfi Xn = ops.meet(X, N);
      if (Xn.is_empty()) break;  // (cannot happen: X holds the root)
      const bool progress = ops.shrank(Xn, X);
      X = Xn;
      if (!progress) break;
      if (!tight && decide(p) == 1) return out;
    }
    const int d = decide(p);
    if (d == 1) return out;
    if (d == -1) {
      out.outside = true;
      return out;
    }
    if (p >= p_max) {
      out.t = mpfr_get_d(X.lo(), MPFR_RNDN);
      mpfr_get_q(out.t_q.get_mpq_t(), X.lo());
      return out;
    }
    p *= 2;
  }
}

// The normal at the exact hit: ∇F on the point's enclosure at 256 bits, its centre.
void implicit_normal(const Implicit& s, const ExactRay& r, const mpq_class& t, ExactHit& e) {
  const MpfiPrecision guard(256);
  using D = Dual<Mpfi, 3>;
  std::vector<D> scratch;
  std::array<D, 3> x;
  for (std::size_t k = 0; k < 3; ++k) x[k] = D::variable(Mpfi(mpq_class(r.origin[k] + t * r.dir[k])), int(k));
  const D g = eval(*s.f, x[0], x[1], x[2], scratch);
  mpfr_t m;
  mpfr_init2(m, 256);
  for (std::size_t k = 0; k < 3; ++k) {
    mpq_class v = 0;
    if (!g.d[k].is_empty() && mpfr_number_p(g.d[k].lo()) && mpfr_number_p(g.d[k].hi())) {
      mpfi_mid(m, g.d[k].get());
      mpfr_get_q(v.get_mpq_t(), m);
    }
    e.normal_exact[k] = QuadNum(v);
  }
  mpfr_clear(m);
  if (sgn(e.normal_exact[0].p) != 0 || sgn(e.normal_exact[1].p) != 0 || sgn(e.normal_exact[2].p) != 0) {
    e.hit.normal = unit_of(e.normal_exact);
    e.hit.has |= out::normal;
  }
}

ExactHit make_implicit_hit(const Implicit& s, const ExactRay& r, Query q, const Narrowed& n) {
  ExactHit e;
  e.t = QuadNum(n.t_q);
  e.hit.t = n.t;
  e.hit.has = out::t;
  if (q.wants(out::point)) {
    if (n.decided) e.hit.point = n.point;
    else
      for (std::size_t k = 0; k < 3; ++k) e.hit.point[int(k)] = mpq_class(r.origin[k] + n.t_q * r.dir[k]).get_d();
    e.hit.has |= out::point;
  }
  if (q.wants(out::normal)) implicit_normal(s, r, n.t_q, e);
  e.hit.undecided = !n.decided;
  return e;
}

// An unresolved region's answer: undecided, t its centre, t_err its half width.
ExactHit unresolved_hit(const Implicit& s, const ExactRay& r, Query q, const Mpfi& X) {
  Narrowed n;
  mpfr_t m;
  mpfr_init2(m, mpfi_get_prec(X.get()));
  mpfi_mid(m, X.get());
  n.t = mpfr_get_d(m, MPFR_RNDN);
  mpfr_get_q(n.t_q.get_mpq_t(), m);
  mpfi_diam_abs(m, X.get());
  const double w = mpfr_get_d(m, MPFR_RNDU);
  mpfr_clear(m);
  ExactHit e = make_implicit_hit(s, r, q, n);
  e.hit.t_err = w * 0.5 * (1 + 0x1p-50) + std::fabs(n.t) * 0x1p-53;
  e.hit.tangent = true;
  return e;
}

// The hits of the MPFI search (mode first: the first), as ExactHits in increasing t.
std::vector<ExactHit> transcendental_hits(const Implicit& s, const ExactRay& r, const ExactClip& c, Query q, Mode mode) {
  std::vector<ExactHit> hits;
  // (precision, t floor in bits): the second pass only where the first left the answer open
  for (const auto& [p, floor_bits] : {std::pair<mpfr_prec_t, long>{128, 64}, std::pair<mpfr_prec_t, long>{320, 106}}) {
    hits.clear();
    const MpfiPrecision guard(p);
    const MpfiOps ops{floor_bits};
    ImplicitAlong<Mpfi> F(*s.f, mpfi3(r.origin), mpfi3(r.dir));
    const RootSearch<Mpfi> found = find_roots(F, ops, Mpfi(c.enter, c.exit), mode);
    if (found.work_limit) count_implicit_work_limit_hit();
    bool open = false;  // an undecided answer that more precision might settle
    for (const RootItem<Mpfi>& it : found.items) {
      if (!it.isolated) {
        hits.push_back(unresolved_hit(s, r, q, it.enc));
        open = open || !found.work_limit;
      } else {
        const Narrowed n = narrow(s, r, &c, q, it.enc, p);
        if (n.outside) {
          // a root proved just outside the clip (the search's inflation): the first hit may
          // come after it, which a first-mode search did not look for
          if (mode != Mode::all) {
            auto all = transcendental_hits(s, r, c, q, Mode::all);
            if (all.size() > 1) all.resize(1);
            return all;
          }
          continue;
        }
        hits.push_back(make_implicit_hit(s, r, q, n));
        open = open || !n.decided;
      }
      if (mode != Mode::all) break;
    }
    if (!open) break;
  }
  return hits;
}

ExactRay clipped_ray(const ExactRay& r, const ExactClip& c) {
  ExactRay out = r;
  out.tmin = c.enter;
  out.tmax = c.exit;
  return out;
}

}  // namespace

std::optional<ExactHit> intersect_exact(const Implicit& s, const ExactRay& r, Query q, long*) {
  const ExactClip c = exact_clip(s, r);
  if (c.miss) return std::nullopt;
  if (s.f->polynomial()) {
    try {
      return implicit_polynomial_first(s, clipped_ray(r, c), q);
    } catch (const PolynomialDividesByZero&) {
      return std::nullopt;  // F undefined everywhere
    }
  }
  auto hits = transcendental_hits(s, r, c, q, Mode::first);
  if (hits.empty()) return std::nullopt;
  return std::move(hits.front());
}

Crossings crossings(const Implicit& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x;
  const ExactClip c = exact_clip(s, r);
  if (c.miss) return x;
  if (s.f->polynomial()) {
    try {
      return implicit_polynomial_crossings(s, clipped_ray(r, c), q, ts, normals);
    } catch (const PolynomialDividesByZero&) {
      return x;
    }
  }
  for (ExactHit& e : transcendental_hits(s, r, c, q, Mode::all)) {
    if (ts) ts->push_back(e.t);
    if (normals) normals->push_back(e.normal_exact);
    x.events.push_back({e.hit, e.hit.undecided ? EventKind::touch : EventKind::cross, -1});
  }
  return x;
}

}  // namespace raycert::exact

// --- certified ---------------------------------------------------------------------------
namespace raycert::certified {
namespace {

using exact::Mpfi;

// What the smooth_on test asks of balls.
struct BallOps {
  [[nodiscard]] bool has_zero(const Ball& a) const { return a.sign() == 0; }
  [[nodiscard]] bool positive(const Ball& a) const { return a.sign() > 0; }
  [[nodiscard]] bool unbounded(const Ball& a) const { return a.is_whole(); }
};

struct Rounded {
  double t = 0;
  Vec3d point{};
};

// The double every point of b rounds to, if there is one.
std::optional<double> rounds_to(const Ball& b) {
  if (b.is_whole()) return std::nullopt;
  const double lo = nearest(lower(b)), hi = nearest(upper(b));
  if (lo != hi) return std::nullopt;
  return lo;
}

// robust's enclosure of an isolated simple root, narrowed by interval Newton on balls with
// a double-double centre (core/ball.h) until t, and the point when asked, round to one
// double each; nothing when F' may vanish on it, F is not smooth on it, or Newton stalls
// before that (then MPFI narrows it).
std::optional<Rounded> narrow_on_balls(const Implicit& s, const Ray& r, Query q, const Interval& enc) {
  std::array<Ball, 3> o, d;
  for (int k = 0; k < 3; ++k) {
    o[std::size_t(k)] = Ball(r.origin[k]);
    d[std::size_t(k)] = Ball(r.dir[k]);
  }
  ImplicitAlong<Ball> F(*s.f, o, d);
  const BallOps ops;
  Ball X = ball_between(DD{enc.lo, 0}, DD{enc.hi, 0});
  const auto decided = [&]() -> std::optional<Rounded> {
    Rounded out;
    const auto t = rounds_to(X);
    if (!t) return std::nullopt;
    out.t = *t;
    if (q.wants(out::point))
      for (std::size_t k = 0; k < 3; ++k) {
        const auto p = rounds_to(o[k] + X * d[k]);
        if (!p) return std::nullopt;
        out.point[int(k)] = *p;
      }
    return out;
  };
  for (int iter = 0; iter < 8; ++iter) {
    const Dual<Ball, 1> b = F.both(X, ops);
    if (!F.continuous || ops.has_zero(b.d[0])) return std::nullopt;
    const Ball m = centre(X);
    const Ball N = m - F.value(m) / b.d[0];
    bool empty = false;
    const Ball Xn = meet(X, N, empty);
    if (empty) return std::nullopt;  // (cannot happen: X holds the root)
    const bool progress = Xn.b.err < 0.75 * X.b.err;
    X = Xn;
    if (auto out = decided()) return out;
    if (!progress) return std::nullopt;
  }
  return std::nullopt;
}

// One decided hit from an isolated item inside the clip, or nothing (undecided).
std::optional<Hit> decided_hit(const Implicit& s, const Ray& r, Query q, const implicit_detail::Clip& c,
                               const RootItem<Interval>& it) {
  if (!it.isolated || !c.certainly_inside(it.enc)) return std::nullopt;
  // the enclosure narrowed on double-double balls, else by Newton in 128-bit MPFI, until t
  // and the point round
  Rounded n;
  auto b = narrow_on_balls(s, r, q, it.enc);
  count_implicit_narrowing(b.has_value());
  if (b) {
    n = *b;
  } else {
    const exact::MpfiPrecision guard(128);
    const exact::Narrowed m =
        exact::narrow(s, exact::exact_ray(r), nullptr, q, Mpfi(mpq_class(it.enc.lo), mpq_class(it.enc.hi)), 128, 128);
    if (!m.decided) return std::nullopt;
    n = {m.t, m.point};
  }
  Hit h;
  h.t = n.t;
  h.has = out::t;
  if (q.wants(out::point)) {
    h.point = n.point;
    h.has |= out::point;
  }
  if (q.wants(out::normal)) {
    Hit n = h;
    implicit_detail::outputs(s, r, Query{Mode::first, out::normal}, n);
    h.normal = n.normal;
    h.has |= n.has & out::normal;
  }
  return h;
}

}  // namespace

Filtered filter(const Implicit& s, const Ray& r, Query q, long*) {
  Filtered f;
  const auto c = implicit_detail::clip(s, r);
  if (c.miss) {
    f.verdict = Verdict::miss;
    return f;
  }
  const auto found = implicit_detail::search(s, r, c, Mode::first);
  if (found.items.empty()) {
    f.verdict = Verdict::miss;
    return f;
  }
  if (auto h = decided_hit(s, r, q, c, found.items.front())) {
    f.verdict = Verdict::hit;
    f.hit = *h;
  }
  return f;
}

// A transformed object's ray, known to within bounds: a miss is proved by the same search
// with interval origin and direction (the exact mapped ray lies inside them); a hit is left
// to exact (narrowing needs the exact ray).
Filtered filter(const Implicit& s, const BRay& r, Query, long*) {
  Filtered f;
  const auto enclose = [](const Bounded& b) {
    return Interval(b.v.hi) + (Interval(b.v.lo) + Interval(-b.err, b.err));
  };
  std::array<Interval, 3> o, d;
  for (int k = 0; k < 3; ++k) {
    o[std::size_t(k)] = enclose(r.o[k]);
    d[std::size_t(k)] = enclose(r.d[k]);
  }
  Interval enter(r.tmin), exit(r.tmax);
  for (std::size_t k = 0; k < 3; ++k) {
    const Interval lo(s.lo[int(k)]), hi(s.hi[int(k)]);
    if (d[k].contains_zero()) {
      // no clip on this axis; a constant coordinate outside the slab is a miss
      if (d[k].lo == 0 && d[k].hi == 0 && (o[k].hi < lo.lo || o[k].lo > hi.hi)) {
        f.verdict = Verdict::miss;
        return f;
      }
      continue;
    }
    Interval a = (lo - o[k]) / d[k], b = (hi - o[k]) / d[k];
    if (d[k].hi < 0) std::swap(a, b);
    enter = {std::max(enter.lo, a.lo), std::max(enter.hi, a.hi)};
    exit = {std::min(exit.lo, b.lo), std::min(exit.hi, b.hi)};
  }
  if (enter.lo > exit.hi) {
    f.verdict = Verdict::miss;
    return f;
  }
  if (!std::isfinite(enter.lo) || !std::isfinite(exit.hi)) return f;
  ImplicitAlong<Interval> F(*s.f, o, d);
  const auto found = find_roots(F, IntervalSearchOps{}, Interval(enter.lo, exit.hi), Mode::first);
  if (found.items.empty()) f.verdict = Verdict::miss;
  return f;
}

FilteredCrossings filter_crossings(const Implicit& s, const Ray& r, Query q) {
  const auto c = implicit_detail::clip(s, r);
  if (c.miss) return {true, {}};
  const auto found = implicit_detail::search(s, r, c, Mode::all);
  Crossings x;
  for (const auto& it : found.items) {
    auto h = decided_hit(s, r, q, c, it);
    if (!h) return {};
    x.events.push_back({*h, EventKind::cross, -1});
  }
  return {true, std::move(x)};
}

}  // namespace raycert::certified

RAYCERT_CERTIFIED_BY_FILTER(Implicit)
