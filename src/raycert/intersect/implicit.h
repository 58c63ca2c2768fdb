// Implicit surface (shapes/implicit.h) in the fast, robust and certified tiers
// (SEED-NOTES §8). Every tier first clips the ray to the box and [tmin, tmax].
//   fast: F*(t) sampled at the user's step (Implicit::step, along the ray), a sign change
//     bisected to adjacent doubles; a root between samples with no sign change (a
//     tangency, two close roots) is missed: measured, not trusted.
//   robust: interval Newton with bisection in double interval arithmetic
//     (intersect/implicit_search.h) over the clipped range: no root is missed; the first
//     item is an isolated root (t from Newton in double, t_err the distance to the far end
//     of its proved enclosure) or an unresolved region (hit.undecided, t its centre, t_err
//     its half width).
//   certified (defined in exact/raycert/exact/implicit_exact.cpp): the same search; the
//     first root, when isolated and inside the clip, rounded by deciding the sign of F* at
//     the rounding boundaries next to it in 128-bit MPFI; anything else goes to exact.
// The normal is ∇F at the point by forward-mode differentiation in double (not flipped).
#pragma once

#include <optional>

#include "raycert/core/interval.h"
#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/implicit_search.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/implicit.h"

namespace raycert {

// Interval as expr.h's and dual.h's number type: x^n tight (interval.h's pow), and the sign
// of x as an interval ([−1, 1] where x may be 0) for |x|'.
[[nodiscard]] inline Interval ipow(const Interval& x, int n) { return pow(x, n); }
[[nodiscard]] inline Interval sign_of(const Interval& x) {
  if (x.is_empty()) return x;
  if (x.lo > 0) return Interval(1.0);
  if (x.hi < 0) return Interval(-1.0);
  return {-1.0, 1.0};
}

// The interval operations of the search on Interval (implicit_search.h).
struct IntervalSearchOps {
  [[nodiscard]] Interval hull(const Interval& a, const Interval& b) const { return raycert::hull(a, b); }
  [[nodiscard]] Interval meet(const Interval& a, const Interval& b) const { return raycert::intersect(a, b); }
  [[nodiscard]] bool empty(const Interval& a) const { return a.is_empty(); }
  [[nodiscard]] bool has_zero(const Interval& a) const { return a.contains_zero(); }
  [[nodiscard]] bool positive(const Interval& a) const { return a.certainly_positive(); }
  [[nodiscard]] bool unbounded(const Interval& a) const { return std::isinf(a.lo) || std::isinf(a.hi); }
  [[nodiscard]] Interval mid(const Interval& x) const;
  [[nodiscard]] bool splittable(const Interval& x) const;
  [[nodiscard]] std::pair<Interval, Interval> split(const Interval& x) const;
  [[nodiscard]] bool inside(const Interval& n, const Interval& x) const { return n.lo > x.lo && n.hi < x.hi; }
  [[nodiscard]] bool shrank(const Interval& xn, const Interval& x) const { return xn.width() < 0.875 * x.width(); }
  [[nodiscard]] bool near_floor(const Interval& x) const;
  [[nodiscard]] bool touch(const Interval& h, const Interval& p) const { return p.lo <= h.hi; }
  [[nodiscard]] Interval inflate(const Interval& h) const;
  [[nodiscard]] bool overlap(const Interval& a, const Interval& b) const { return !(a.hi < b.lo || b.hi < a.lo); }
};

namespace implicit_detail {

// The ray clipped to the box and [tmin, tmax], with enclosures of its two ends: every t of
// the exact clip lies in [enter.lo, exit.hi], every t in [enter.hi, exit.lo] is in it.
struct Clip {
  bool miss = true;  // certainly empty
  Interval enter, exit;
  [[nodiscard]] Interval range() const { return {enter.lo, exit.hi}; }
  // the enclosure lies certainly inside the exact clip
  [[nodiscard]] bool certainly_inside(const Interval& e) const { return e.lo >= enter.hi && e.hi <= exit.lo; }
};
[[nodiscard]] Clip clip(const Implicit& s, const Ray& r);

// robust's search on the clipped range
[[nodiscard]] RootSearch<Interval> search(const Implicit& s, const Ray& r, const Clip& c, Mode mode);

// a root's t in double: Newton from the enclosure's centre, kept inside it
[[nodiscard]] double polish(const Implicit& s, const Ray& r, const Interval& enc);

// point (o + t·d in double) and normal (∇F there, unit) as asked
void outputs(const Implicit& s, const Ray& r, Query q, Hit& h);

// The hit robust reports for one item (t_err from the enclosure)
[[nodiscard]] Hit item_hit(const Implicit& s, const Ray& r, Query q, const RootItem<Interval>& it);

}  // namespace implicit_detail

namespace fast {

template <class T>
struct ImplicitT {
  Implicit s;
};
template <class T>
[[nodiscard]] ImplicitT<T> prepare(const Implicit& s) {
  return {s};
}
[[nodiscard]] std::optional<Hit> intersect(const ImplicitT<double>& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const ImplicitT<double>& s, const Ray& r, Query q);

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Implicit& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Implicit& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
// Defined in exact/ (they round through MPFI). On a transformed object's bounded ray the
// filter proves misses only (the search with interval origin and direction); hits go to exact.
[[nodiscard]] Filtered filter(const Implicit& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Implicit& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const Implicit& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
