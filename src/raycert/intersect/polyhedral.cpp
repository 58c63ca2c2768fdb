// robust and certified tiers of parallel planes, convex polyhedron and box.
#include "raycert/intersect/box.h"
#include "raycert/intersect/convex_polyhedron.h"
#include "raycert/intersect/parallel_planes.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "raycert/core/expansion.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"

namespace raycert {
using namespace detail;
namespace {

// The axis of n when n = ±e_i exactly (a box's faces, axis-aligned faces of a polyhedron),
// else −1.
int unit_axis(const Vec3d& n) {
  for (int i = 0; i < 3; ++i)
    if ((n[i] == 1 || n[i] == -1) && n[(i + 1) % 3] == 0 && n[(i + 2) % 3] == 0) return i;
  return -1;
}

// N = −(n·P0 + d), D = n·p1 with n, d exact, both as compensated dot products; on a face
// n = s·e_i directly: D = s·p1_i is exact and t = −fl(s·P0_i + d) / D takes two roundings,
// so |t − t*| ≤ γ(2)·|t*| (Higham, Thm 2.2) — bounded here by γ(3)·|t|, plus 2^-1073 for a
// quotient in the subnormal range. A third of the work of the dot products.
TBound half_space_t(const Vec3d& n, double d, const Ray& r, double& den_out) {
  if (const int i = unit_axis(n); i >= 0) {
    const double sgn = n[i];
    const double num = sgn * r.origin[i] + d, den = sgn * r.dir[i];
    den_out = den;
    const double t = -num / den;
    if (!std::isfinite(t)) return {t, inf};
    return {t, gamma(3) * std::abs(t) + 0x1p-1073};
  }
  CompensatedDot num, den;
  for (int i = 0; i < 3; ++i) {
    num.add(n[i], r.origin[i]);
    den.add(n[i], r.dir[i]);
  }
  num.add(d);
  const double nv = num.value(), dv = den.value();
  den_out = dv;
  return finish(-nv, dv, num.bound(nv), den.bound(dv));
}

Hit robust_hit(const TBound& tb, const Vec3d& normal, const Ray& r, Query q) {
  Hit h;
  h.t = tb.t;
  h.t_err = tb.err;
  h.has = out::t;
  if (q.wants(out::point)) robust_point(r, tb, h);
  if (q.wants(out::normal)) { h.normal = normal; h.has |= out::normal; }
  return h;
}

// robust clip: the seed's algorithm on t's with bounds (the bounds ride along).
struct RClip {
  TBound tin, tout;
  long kin = -1, kout = -1;
  long on_face = -1;  // the ray lies in this face's plane (exact sign of n·P0 + d is 0)
};

std::optional<RClip> robust_clip(const ConvexPolyhedron& s, const Ray& r) {
  RClip c{{r.tmin, 0}, {r.tmax, 0}};
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    double den;
    const TBound tb = half_space_t(s.planes[k].n, s.planes[k].d, r, den);
    if (den == 0) {
      // exactly parallel: outside iff n·P0 + d > 0 (tb.t = ±inf or NaN carries the sign poorly)
      const HalfSpace& h = s.planes[k];
      const DD a = two_prod(h.n.x, r.origin.x), b = two_prod(h.n.y, r.origin.y), e = two_prod(h.n.z, r.origin.z);
      const int side = exact_sign_of_sum({a.lo, b.lo, e.lo, a.hi, b.hi, e.hi, h.d});
      if (side > 0) return std::nullopt;
      if (side == 0 && c.on_face < 0) c.on_face = long(k);
      continue;
    }
    if (den < 0) {
      if (!(tb.t < c.tin.t)) { c.tin = tb; c.kin = long(k); }
    } else if (!(c.tout.t < tb.t)) {
      c.tout = tb;
      c.kout = long(k);
    }
    if (c.tout.t < c.tin.t) return std::nullopt;
  }
  return c;
}

// The same clip for a box without the general half-space's work per face: its planes are
// box_planes' (+x, −x, +y, −y, +z, −z: x_i − max_i ≤ 0 and −x_i + min_i ≤ 0), so each face's
// t is half_space_t's unit-axis quotient −(±P0_i + d)/(±p1_i) with the same roundings, and
// the parallel case's exact sign is a comparison of P0_i with the face. Face by face in the
// same order, it gives robust_clip(box.planes)'s answer bit for bit (box_test checks it).
std::optional<RClip> robust_clip_box(const Box& s, const Ray& r) {
  RClip c{{r.tmin, 0}, {r.tmax, 0}};
  for (int i = 0; i < 3; ++i) {
    const double o = r.origin[i], dir = r.dir[i];
    for (int side = 0; side < 2; ++side) {
      const long k = 2 * i + side;
      const double sgn = side == 0 ? 1.0 : -1.0, d = side == 0 ? -s.max[i] : s.min[i];
      const double num = sgn * o + d, den = sgn * dir;
      if (den == 0) {
        if (num > 0) return std::nullopt;  // outside this face's half-space
        if (num == 0 && c.on_face < 0) c.on_face = k;
        continue;
      }
      const double t = -num / den;
      const TBound tb = std::isfinite(t) ? TBound{t, gamma(3) * std::abs(t) + 0x1p-1073} : TBound{t, inf};
      if (den < 0) {
        if (!(tb.t < c.tin.t)) { c.tin = tb; c.kin = k; }
      } else if (!(c.tout.t < tb.t)) {
        c.tout = tb;
        c.kout = k;
      }
      if (c.tout.t < c.tin.t) return std::nullopt;
    }
  }
  return c;
}

// ---------------------------------------------------------------------------------
// certified: each half-space's t as a double-double interval.
struct CFace {
  B t;
  int side;  // −1 entering, +1 leaving
  long k;
};

// An enclosure [lo, hi] of a double-double value, rounded outwards.
struct Span {
  double lo, hi;
};
Span span(const B& t) {
  const double w = (t.err + std::abs(t.v.lo)) * (1 + 0x1p-50);
  return {std::nextafter(t.v.hi - w, -INFINITY), std::nextafter(t.v.hi + w, INFINITY)};
}

// The extreme (max of the entering faces, min of the leaving ones) as an enclosure, and
// its rounding when every face that could be the extreme rounds to the same double.
// `unique`: only one face can be the extreme (its t, point and normal are the answer).
struct Extreme {
  bool exists = false, decided = false, unique = false;
  // every face that can be the extreme has the same exact t (no error at all): the
  // extreme is exactly that t and k is the lowest such face (as in exact)
  bool exact_tie = false;
  Span at{0, 0};
  B t;  // the t of a face that can be the extreme (the extreme itself when unique)
  double rounded = 0;
  long k = -1;
};

Extreme extreme(const std::vector<CFace>& faces, int side) {
  Extreme e;
  const bool want_max = side < 0;
  for (const CFace& f : faces) {
    if (f.side != side) continue;
    const Span sp = span(f.t);
    if (!e.exists) {
      e.at = sp;
      e.t = f.t;
      e.k = f.k;
      e.exists = true;
      continue;
    }
    if (want_max ? sp.lo > e.at.lo : sp.hi < e.at.hi) {
      e.t = f.t;
      e.k = f.k;
    }
    e.at = want_max ? Span{std::max(e.at.lo, sp.lo), std::max(e.at.hi, sp.hi)}
                    : Span{std::min(e.at.lo, sp.lo), std::min(e.at.hi, sp.hi)};
  }
  if (!e.exists) return e;
  int candidates = 0;
  double r0 = 0;
  bool all_exact = true;
  long lowest = -1;
  for (const CFace& f : faces) {
    if (f.side != side) continue;
    const Span sp = span(f.t);
    if (want_max ? sp.hi < e.at.lo : sp.lo > e.at.hi) continue;  // cannot be the extreme
    double r;
    if (!certified::decide_rounding(f.t, r)) return e;
    all_exact = all_exact && f.t.err == 0 && f.t.v.lo == 0;
    if (candidates++ == 0) {
      r0 = r;
      lowest = f.k;
    } else if (r != r0) {
      return e;
    }
  }
  e.decided = true;
  e.unique = candidates == 1;
  e.rounded = r0;
  if (all_exact) {  // the same exact double for every candidate
    e.exact_tie = true;
    e.k = lowest;
    e.t = B::exact(r0);
  }
  return e;
}

// Builds the faces; returns false when a parallel face is undecided or the ray lies in a
// face plane (exact decides), sets `outside` when a parallel face excludes the ray.
// Stage 1, plain double with static bounds: decides clear misses in a few flops per face,
// and spares stage 2 the double-double division of every face that cannot be the entry
// or the exit. den = n·p1 and num = n·P0 + d are dot products of exact inputs:
// |fl − exact| ≤ γ(3)·Σ|n_i p1_i| and γ(4)·(Σ|n_i P0_i| + |d|) (Higham §3.1). For |den|
// above twice its bound,
//   |t̂ − t| ≤ (|num|·e_den + |den|·e_num)/(|den|·(|den| − e_den)) + u|t̂|
// (the quotient rule of docs/guarantees.md), inflated by 1 + 8u for its own rounding.
// The entry E is at least the largest lower end over entering faces, the exit X at most
// the smallest upper end over leaving ones: max(E_lo, tmin) > min(X_hi, tmax) is a miss;
// an entering face whose upper end lies below E_lo cannot be the entry (nor a leaving one
// above X_hi the exit) and is skipped. Skipping only drops faces that cannot be extremes,
// so E, X, their faces and every later decision are unchanged.
struct Stage1 {
  bool miss = false;
  const std::vector<char>* skip = nullptr;  // per face (thread-local storage)
};

Stage1 stage1(const ConvexPolyhedron& s, const Ray& r) {
  Stage1 out;
  const std::size_t K = s.planes.size();
  // scratch per face, on the stack for up to 32 faces
  constexpr std::size_t small = 32;
  double lo_s[small], hi_s[small];
  signed char side_s[small] = {};
  thread_local std::vector<double> lo_v, hi_v;
  thread_local std::vector<signed char> side_v;
  thread_local std::vector<char> skip;
  double* lo = lo_s;
  double* hi = hi_s;
  signed char* side = side_s;
  if (K > small) {
    lo_v.resize(K);
    hi_v.resize(K);
    side_v.assign(K, 0);
    lo = lo_v.data();
    hi = hi_v.data();
    side = side_v.data();
  }
  const double g3 = gamma(3) * (1 + 4 * u), g4 = gamma(4) * (1 + 4 * u);
  double e_lo = -INFINITY, x_hi = INFINITY;
  for (std::size_t k = 0; k < K; ++k) {
    const HalfSpace& h = s.planes[k];
    const double den = h.n.x * r.dir.x + h.n.y * r.dir.y + h.n.z * r.dir.z;
    const double num = h.n.x * r.origin.x + h.n.y * r.origin.y + h.n.z * r.origin.z + h.d;
    const double eden =
        g3 * (std::abs(h.n.x * r.dir.x) + std::abs(h.n.y * r.dir.y) + std::abs(h.n.z * r.dir.z));
    const double enum_ = g4 * (std::abs(h.n.x * r.origin.x) + std::abs(h.n.y * r.origin.y) +
                               std::abs(h.n.z * r.origin.z) + std::abs(h.d));
    const double ad = std::abs(den);
    if (!(ad > 2 * eden)) {
      // (nearly) parallel: outside for the whole line when num is surely positive
      if (ad == 0 && eden == 0 && num - enum_ > 0) {
        out.miss = true;
        return out;
      }
      continue;  // no information from this face
    }
    const double t = -num / den;
    const double et = ((std::abs(num) * eden + ad * enum_) / (ad * (ad - eden)) + u * std::abs(t)) * (1 + 8 * u);
    if (!std::isfinite(et)) return out;  // no skipping, no miss
    lo[k] = t - et;
    hi[k] = t + et;
    side[k] = den < 0 ? -1 : 1;
    if (den < 0) e_lo = std::max(e_lo, lo[k]);
    else x_hi = std::min(x_hi, hi[k]);
    if (std::max(e_lo, r.tmin) > std::min(x_hi, r.tmax)) {  // early exit
      out.miss = true;
      return out;
    }
  }
  skip.assign(K, 0);
  for (std::size_t k = 0; k < K; ++k)
    if ((side[k] < 0 && hi[k] < e_lo) || (side[k] > 0 && lo[k] > x_hi)) skip[k] = 1;
  out.skip = &skip;
  return out;
}

template <class R>
bool cfaces(const ConvexPolyhedron& s, const R& r, std::vector<CFace>& faces, bool& outside,
            const std::vector<char>* skip = nullptr) {
  outside = false;
  if (!ray_in_range(r)) return false;
  const BV& o = origin_of(r);
  const BV& d = dir_of(r);
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    const HalfSpace& h = s.planes[k];
    if (!vec_in_range(h.n) || !certified::in_certified_range(h.d)) return false;
    if (skip && (*skip)[k]) continue;  // cannot be the entry or the exit (stage 1)
    B den, num;
    if (const int i = unit_axis(h.n); i >= 0) {  // n = ±e_i: no products but the sign
      const double sg = h.n[i];
      den = d[i] * sg;
      num = o[i] * sg + B::exact(h.d);
    } else {
      const BV n = bv(h.n);
      den = bdot(n, d);
      num = bdot(n, o) + B::exact(h.d);
    }
    if (den.is_exact_zero()) {
      const int sn = num.sign();
      if (sn > 0) { outside = true; return true; }
      if (sn < 0) continue;
      return false;  // in the face plane, or undecided
    }
    const int sd = den.sign();
    if (sd == 0) return false;
    faces.push_back({-num / den, sd < 0 ? -1 : 1, long(k)});
  }
  return true;
}

template <class R>
Hit certified_hit(const Extreme& e, const ConvexPolyhedron& s, const R& r, Query q, bool& ok) {
  Hit h;
  ok = false;
  h.t = e.rounded;
  h.has = out::t;
  // the hit is on an edge or a vertex exactly when faces tie: when the filter cannot tell a
  // tie from a near one, exact decides (so that `boundary` is exact, as in the exact tier)
  if (!e.unique && !e.exact_tie) return h;
  h.boundary = !e.unique;
  if (q.wants(out::point)) {
    if (!e.unique && !e.exact_tie) return h;  // the point needs the one exact t
    // on an axis-aligned face n_a·x_a + d = 0 the point's x_a is −d/n_a exactly: taken as
    // it is when that quotient is a double (a face at x = 0 would otherwise straddle 0)
    const HalfSpace& f = s.planes[std::size_t(e.k)];
    int axis = -1;
    for (int i = 0; i < 3; ++i)
      if (f.n[i] != 0) axis = axis == -1 ? i : 3;
    for (int i = 0; i < 3; ++i) {
      if (i == axis && std::is_same_v<R, Ray>) {
        const double x = -f.d / f.n[i];
        if (std::isfinite(x) && std::fma(x, f.n[i], f.d) == 0 && (x != 0 || f.d == 0)) {
          h.point[i] = x + 0.0;  // no −0
          continue;
        }
      }
      if (!certified::decide_rounding(point_coord(r, e.t, i), h.point[i])) return h;
    }
    h.has |= out::point;
  }
  if (q.wants(out::normal)) {
    if (!e.unique && !e.exact_tie) return h;  // an edge or a vertex: which face? exact decides
    h.normal = s.unit_normals[std::size_t(e.k)];
    h.has |= out::normal;
  }
  ok = true;
  return h;
}

// The entry E and exit X as enclosures; nullopt when E ≤ X is undecided.
struct CInterval {
  Extreme in, out;
  bool empty = false;
  bool touch = false;  // E = X exactly: the line only touches an edge or a vertex
};

template <class R>
std::optional<CInterval> cinterval(const ConvexPolyhedron& s, const R& r) {
  // per thread, reused: no allocation per ray (cinterval calls nothing that reenters it)
  thread_local std::vector<CFace> faces;
  faces.clear();
  bool outside = false;
  CInterval c;
  if constexpr (std::is_same_v<R, Ray>) {
    if (!ray_in_range(r)) return std::nullopt;
    // stage 1's static bounds hold only inside the certified range (no underflow): the
    // planes' data too, before it may call a miss
    for (const HalfSpace& h : s.planes)
      if (!vec_in_range(h.n) || !certified::in_certified_range(h.d)) return std::nullopt;
    const Stage1 st = stage1(s, r);
    if (st.miss) {
      c.empty = true;
      return c;
    }
    if (!cfaces(s, r, faces, outside, st.skip)) return std::nullopt;
  } else if (!cfaces(s, r, faces, outside)) {
    return std::nullopt;
  }
  if (outside) {
    c.empty = true;
    return c;
  }
  c.in = extreme(faces, -1);
  c.out = extreme(faces, +1);
  if (c.in.exists && c.out.exists) {
    if (c.in.at.lo > c.out.at.hi) c.empty = true;       // E > X: the line misses
    else if (!(c.in.at.hi < c.out.at.lo)) {
      if (!(c.in.exact_tie && c.out.exact_tie && c.in.rounded == c.out.rounded)) return std::nullopt;  // too close
      c.touch = true;  // E = X exactly
    }
  }
  return c;
}

// Where an extreme lies against a bound b: −1 below, +1 above, 0 undecided or equal.
int side_of(const Extreme& e, double b) {
  if (e.at.lo > b) return 1;
  if (e.at.hi < b) return -1;
  return 0;
}

}  // namespace

// ---------------------------------------------------------------------------------
namespace robust {

std::optional<Hit> intersect(const ParallelPlanes& s, const Ray& r, Query q, long* prim) {
  CompensatedDot den, np0;
  for (int i = 0; i < 3; ++i) {
    den.add(s.normal[i], r.dir[i]);
    np0.add(s.normal[i], r.origin[i]);
  }
  const double dv = den.value();
  if (dv == 0) return std::nullopt;
  const double ed = den.bound(dv);
  std::optional<Hit> best;
  for (std::size_t i = 0; i < s.d.size(); ++i) {
    CompensatedDot num = np0;
    num.add(s.d[i]);
    const double nv = num.value();
    const TBound tb = finish(-nv, dv, num.bound(nv), ed);
    if (!robust_range(tb, r) || (best && !(tb.t < best->t))) continue;
    best = robust_hit(tb, s.unit_normal, r, q);
    if (prim) *prim = long(i);
    if (q.mode == Mode::any) break;
  }
  return best;
}

Crossings crossings(const ParallelPlanes& s, const Ray& r, Query q) {
  Crossings x;
  CompensatedDot den, np0;
  for (int i = 0; i < 3; ++i) {
    den.add(s.normal[i], r.dir[i]);
    np0.add(s.normal[i], r.origin[i]);
  }
  const double dv = den.value();
  if (dv == 0) return x;
  for (std::size_t i = 0; i < s.d.size(); ++i) {
    CompensatedDot num = np0;
    num.add(s.d[i]);
    const double nv = num.value();
    const TBound tb = finish(-nv, dv, num.bound(nv), den.bound(dv));
    if (robust_range(tb, r)) x.events.push_back({robust_hit(tb, s.unit_normal, r, q), EventKind::cross, long(i)});
  }
  std::stable_sort(x.events.begin(), x.events.end(), [](const Event& a, const Event& b) { return a.hit.t < b.hit.t; });
  return x;
}

namespace {
// The first hit from a robust clip of solid s (a polyhedron or a box).
std::optional<Hit> clip_hit(const std::optional<RClip>& c, const ConvexPolyhedron& s, const Ray& r, Query q, long* prim) {
  if (!c) return std::nullopt;
  if (c->on_face >= 0) {  // the ray lies in a face: the first point of the overlap
    if (prim) *prim = c->on_face;
    Hit h = robust_hit(c->tin, s.unit_normals[std::size_t(c->on_face)], r, q);
    h.degenerate = true;
    return h;
  }
  const bool from_inside = c->kin < 0;
  if (from_inside && c->kout < 0) return std::nullopt;
  const TBound& tb = from_inside ? c->tout : c->tin;
  const long k = from_inside ? c->kout : c->kin;
  if (prim) *prim = k;
  return robust_hit(tb, s.unit_normals[std::size_t(k)], r, q);
}
}  // namespace

std::optional<Hit> intersect(const ConvexPolyhedron& s, const Ray& r, Query q, long* prim) {
  return clip_hit(robust_clip(s, r), s, r, q, prim);
}

Crossings crossings(const ConvexPolyhedron& s, const Ray& r, Query q) {
  Crossings x;
  x.solid = true;
  const auto c = robust_clip(s, r);
  if (!c) return x;
  x.inside_at_tmin = c->kin < 0;
  if (c->on_face >= 0) {
    Hit h = robust_hit(c->tin, s.unit_normals[std::size_t(c->on_face)], r, q);
    h.degenerate = true;
    x.events.push_back({h, EventKind::touch, c->on_face});
    return x;
  }
  if (c->kin >= 0 && c->kout >= 0 && !(c->tin.t < c->tout.t)) {
    x.events.push_back({robust_hit(c->tin, s.unit_normals[std::size_t(c->kin)], r, q), EventKind::touch, c->kin});
    return x;
  }
  if (c->kin >= 0) x.events.push_back({robust_hit(c->tin, s.unit_normals[std::size_t(c->kin)], r, q), EventKind::enter, c->kin});
  if (c->kout >= 0) x.events.push_back({robust_hit(c->tout, s.unit_normals[std::size_t(c->kout)], r, q), EventKind::leave, c->kout});
  return x;
}

std::optional<Hit> intersect(const Box& s, const Ray& r, Query q, long* prim) {
  return clip_hit(robust_clip_box(s, r), s.planes, r, q, prim);
}
Crossings crossings(const Box& s, const Ray& r, Query q) { return crossings(s.planes, r, q); }

}  // namespace robust

// ---------------------------------------------------------------------------------
namespace certified {

namespace {
struct CPlanes {
  bool ok = false;
  B den;
  std::vector<B> t;
};
template <class R>
CPlanes cplanes(const ParallelPlanes& s, const R& r) {
  CPlanes c;
  if (!ray_in_range(r) || !vec_in_range(s.normal)) return c;
  const BV n = bv(s.normal);
  c.den = bdot(n, dir_of(r));
  const B np0 = bdot(n, origin_of(r));
  if (c.den.is_exact_zero()) {
    // exactly parallel: no crossing unless the ray lies in a plane (exact decides that)
    for (double d : s.d)
      if ((np0 + B::exact(d)).sign() == 0) return c;
    c.ok = true;
    return c;
  }
  if (c.den.sign() == 0) return c;  // nearly parallel: exact decides
  for (double d : s.d) {
    if (!in_certified_range(d)) return c;
    c.t.push_back(-(np0 + B::exact(d)) / c.den);
  }
  c.ok = true;
  return c;
}
}  // namespace

template <class R>
Filtered planes_filter(const ParallelPlanes& s, const R& r, Query q, long* prim) {
  Filtered f;
  const CPlanes c = cplanes(s, r);
  if (!c.ok) return f;
  // the in-range t's; the least of them must be decided
  std::vector<CFace> in;
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    Conditions cond;
    check_range(c.t[i], r, cond);
    if (cond.failed) continue;
    if (cond.undecided) return f;
    in.push_back({c.t[i], +1, long(i)});
  }
  if (in.empty()) return {Verdict::miss, {}};
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  const Extreme e = extreme(in, +1);
  if (!e.decided || (!e.unique && prim)) return f;
  Hit& h = f.hit;
  h.t = e.rounded;
  h.has = out::t;
  if (q.wants(out::point)) {
    if (!e.unique) return f;
    for (int i = 0; i < 3; ++i)
      if (!decide_rounding(point_coord(r, e.t, i), h.point[i])) return f;
    h.has |= out::point;
  }
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  if (prim) *prim = e.k;
  f.verdict = Verdict::hit;
  if (e.unique) f.t = e.t;
  return f;
}

FilteredCrossings filter_crossings(const ParallelPlanes& s, const Ray& r, Query q) {
  FilteredCrossings f;
  const CPlanes c = cplanes(s, r);
  if (!c.ok) return f;
  std::vector<std::pair<B, long>> in;
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    Conditions cond;
    check_range(c.t[i], r, cond);
    if (cond.failed) continue;
    if (cond.undecided) return f;
    in.emplace_back(c.t[i], long(i));
  }
  for (const auto& [t, i] : in) {
    Event e;
    e.prim = i;
    if (!decide_rounding(t, e.hit.t)) return f;
    e.hit.has = out::t;
    if (q.wants(out::point)) {
      for (int k = 0; k < 3; ++k)
        if (!decide_rounding(point_coord(r, t, k), e.hit.point[k])) return f;
      e.hit.has |= out::point;
    }
    if (q.wants(out::normal)) { e.hit.normal = s.unit_normal; e.hit.has |= out::normal; }
    f.crossings.events.push_back(e);
  }
  // the order must be the exact one: equal doubles from different planes go to exact
  std::stable_sort(f.crossings.events.begin(), f.crossings.events.end(),
                   [](const Event& a, const Event& b) { return a.hit.t < b.hit.t; });
  for (std::size_t i = 1; i < f.crossings.events.size(); ++i)
    if (f.crossings.events[i].hit.t == f.crossings.events[i - 1].hit.t) return f;
  f.decided = true;
  return f;
}

template <class R>
Filtered poly_filter(const ConvexPolyhedron& s, const R& r, Query q, long* prim) {
  Filtered f;
  const auto c = cinterval(s, r);
  if (!c) return f;
  if (c->empty) return {Verdict::miss, {}};
  if (c->touch) {  // one boundary point, exactly E = X
    const double t = c->in.rounded;
    if (t < r.tmin || t > r.tmax) return {Verdict::miss, {}};
    if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
    bool ok;
    f.hit = certified_hit(c->in, s, r, q, ok);
    if (!ok) return f;
    f.hit.boundary = true;
    if (prim) *prim = c->in.k;
    f.verdict = Verdict::hit;
    f.t = c->in.t;
    return f;
  }
  // the entry if at or after tmin, else the exit
  const Extreme* pick = nullptr;
  if (c->in.exists) {
    const int s_in = side_of(c->in, r.tmin);
    if (s_in == 0) return f;
    if (s_in > 0) pick = &c->in;
  }
  if (!pick) {
    if (!c->out.exists) return {Verdict::miss, {}};  // inside to the end of the ray
    const int s_out = side_of(c->out, r.tmin);
    if (s_out == 0) return f;
    if (s_out < 0) return {Verdict::miss, {}};
    pick = &c->out;
  }
  if (!std::isinf(r.tmax)) {
    const int s_max = side_of(*pick, r.tmax);
    if (s_max == 0) return f;
    if (s_max > 0) return {Verdict::miss, {}};
  }
  if (q.mode == Mode::any && q.outputs == 0) return {Verdict::hit, {}};
  if (!pick->decided || (prim && !pick->unique)) return f;
  bool ok;
  f.hit = certified_hit(*pick, s, r, q, ok);
  if (!ok) return f;
  if (prim) *prim = pick->k;
  f.verdict = Verdict::hit;
  if (pick->unique) f.t = pick->t;
  return f;
}

// The box's cheap stage: each face's t = (bound − P0_i)/p1_i in double, within
// 2.01u·|t| + 2^-1073 (two roundings; underflow); the entry (the largest of tmin and the
// entering faces' t) and the exit (the smallest of tmax and the leaving faces') decided
// when each is clear of the runner-up by more than both bounds, and the entry clear of the
// exit. The hit face's t is then its quotient in double-double (exact pieces: one
// subtraction, one division), the point on that face exactly its bound. A ray parallel to a
// face and lying in its plane, or a tie of faces (an edge or a vertex), is left to the full
// filter. Empty: not decided here.
std::optional<Filtered> box_quick(const Box& s, const Ray& r, Query q, long* prim) {
  constexpr double u = fp::unit_roundoff;
  struct Cand {
    double t, e;
    long k;  // −1: tmin or tmax; −2: none
    int axis;
    double plane;
  };
  Cand in{r.tmin, 0, -1, -1, 0}, in2{-INFINITY, 0, -2, -1, 0}, out{r.tmax, 0, -1, -1, 0}, out2{INFINITY, 0, -2, -1, 0};
  for (int i = 0; i < 3; ++i) {
    const double o = r.origin[i], d = r.dir[i];
    if (d == 0) {
      if (o < s.min[i] || o > s.max[i]) return Filtered{Verdict::miss, {}};
      if (o == s.min[i] || o == s.max[i]) return std::nullopt;
      continue;
    }
    const double tlo = (s.min[i] - o) / d, thi = (s.max[i] - o) / d;
    const bool rising = d > 0;
    const Cand enter{rising ? tlo : thi, 0, rising ? 2 * i + 1 : 2 * i, i, rising ? s.min[i] : s.max[i]};
    const Cand leave{rising ? thi : tlo, 0, rising ? 2 * i : 2 * i + 1, i, rising ? s.max[i] : s.min[i]};
    for (int side = 0; side < 2; ++side) {
      Cand c = side == 0 ? enter : leave;
      if (!std::isfinite(c.t)) return std::nullopt;
      c.e = 2.01 * u * std::abs(c.t) + 0x1p-1073;
      if (side == 0) {
        if (c.t > in.t) in2 = in, in = c;
        else if (c.t > in2.t) in2 = c;
      } else {
        if (c.t < out.t) out2 = out, out = c;
        else if (c.t < out2.t) out2 = c;
      }
    }
  }
  if (!(in.t - in.e > in2.t + in2.e) || !(out.t + out.e < out2.t - out2.e)) return std::nullopt;
  if (out.t + out.e < in.t - in.e) return Filtered{Verdict::miss, {}};
  if (!(in.t + in.e < out.t - out.e)) return std::nullopt;
  const Cand* pick = in.k >= 0 ? &in : (out.k >= 0 ? &out : nullptr);
  if (!pick) return Filtered{Verdict::miss, {}};  // inside from tmin to tmax
  if (q.mode == Mode::any && q.outputs == 0) return Filtered{Verdict::hit, {}};
  const B t = (B::exact(pick->plane) - B::exact(r.origin[pick->axis])) / B::exact(r.dir[pick->axis]);
  Filtered f;
  if (!detail::round_outputs(t, r, q, f.hit, pick->axis, pick->plane)) return std::nullopt;
  if (q.wants(out::normal)) {
    f.hit.normal = s.planes.unit_normals[std::size_t(pick->k)];
    f.hit.has |= out::normal;
  }
  if (prim) *prim = pick->k;
  f.verdict = Verdict::hit;
  f.t = t;
  return f;
}

Filtered filter(const Box& s, const Ray& r, Query q, long* prim) {
  if (detail::ray_in_range(r) && detail::vec_in_range(s.min) && detail::vec_in_range(s.max))
    if (auto f = box_quick(s, r, q, prim)) return *f;
  return poly_filter(s.planes, r, q, prim);
}

Filtered filter(const ParallelPlanes& s, const Ray& r, Query q, long* prim) { return planes_filter(s, r, q, prim); }
Filtered filter(const ParallelPlanes& s, const BRay& r, Query q, long* prim) { return planes_filter(s, r, q, prim); }
Filtered filter(const ConvexPolyhedron& s, const Ray& r, Query q, long* prim) { return poly_filter(s, r, q, prim); }
Filtered filter(const ConvexPolyhedron& s, const BRay& r, Query q, long* prim) { return poly_filter(s, r, q, prim); }

FilteredCrossings filter_crossings(const ConvexPolyhedron& s, const Ray& r, Query q) {
  FilteredCrossings f;
  f.crossings.solid = true;
  const auto c = cinterval(s, r);
  if (!c) return f;
  if (c->empty) {
    f.decided = true;
    return f;
  }
  if (c->touch) {  // E = X exactly: one touch, and P(tmin) inside only if it is that point
    const double t = c->in.rounded;
    f.crossings.inside_at_tmin = t == r.tmin;
    if (t >= r.tmin && t <= r.tmax) {
      bool ok;
      Event ev{certified_hit(c->in, s, r, q, ok), EventKind::touch, c->in.k};
      if (!ok) return f;
      ev.hit.boundary = true;
      f.crossings.events.push_back(ev);
    }
    f.decided = true;
    return f;
  }
  // inside at tmin: E ≤ tmin ≤ X
  const int e_tmin = c->in.exists ? side_of(c->in, r.tmin) : -1;
  const int x_tmin = c->out.exists ? side_of(c->out, r.tmin) : 1;
  if ((c->in.exists && e_tmin == 0) || (c->out.exists && x_tmin == 0)) return f;
  f.crossings.inside_at_tmin = e_tmin < 0 && x_tmin > 0;
  auto add = [&](const Extreme& e, EventKind kind) {
    if (!std::isinf(r.tmax)) {
      const int sm = side_of(e, r.tmax);
      if (sm == 0) return false;
      if (sm > 0) return true;
    }
    if (!e.decided || !e.unique) return false;
    bool ok;
    Event ev{certified_hit(e, s, r, q, ok), kind, e.k};
    if (!ok) return false;
    f.crossings.events.push_back(ev);
    return true;
  };
  if (c->in.exists && e_tmin > 0 && !add(c->in, EventKind::enter)) return f;
  if (c->out.exists && x_tmin > 0 && !add(c->out, EventKind::leave)) return f;
  f.decided = true;
  return f;
}

}  // namespace certified
}  // namespace raycert
