// Internal to exact/ (not installed): the certified tier's one body for a shape whose
// filter (raycert::certified::filter, and filter_crossings where it has events of its
// own) lives in src/raycert/intersect/P.h. What the filter decides is the answer; what it
// leaves undecided goes to exact's intersect_exact / crossings on the same ray, counted
// as a fallback. A shape's exact file (P_exact.cpp) defines certified::intersect and
// certified::crossings for it with RAYCERT_CERTIFIED_BY_FILTER(P) (a shape with an event
// filter) or RAYCERT_CERTIFIED_SURFACE(P) (a surface met once at most).
#pragma once

#include <optional>

#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/verdict.h"

namespace raycert::certified::detail {

// `filter` is the shape's certified::filter (the macros below pass it in, resolved where
// each shape's overloads are known).
template <class S, class Filter>
std::optional<Hit> by_filter(const S& s, const Ray& r, Query q, Stats* st, long* prim, Filter&& filter) {
  if (st) ++st->rays;
  const Filtered f = filter(s, r, q, prim);
  if (f.verdict == Verdict::hit) return f.hit;
  if (f.verdict == Verdict::miss) return std::nullopt;
  if (st) ++st->fallbacks;
  auto e = exact::intersect_exact(s, r, q, prim);
  if (!e) return std::nullopt;
  return e->hit;
}

// mode all by the shape's event filter `filter_crossings`, exact where it is undecided
template <class S, class FilterCrossings>
Crossings crossings_by_filter(const S& s, const Ray& r, Query q, Stats* st, FilterCrossings&& filter_crossings) {
  if (st) ++st->rays;
  FilteredCrossings f = filter_crossings(s, r, q);
  if (f.decided) return std::move(f.crossings);
  if (st) ++st->fallbacks;
  return exact::crossings(s, exact::exact_ray(r), q);
}

}  // namespace raycert::certified::detail

// The first or any hit: the filter, exact where it is undecided.
#define RAYCERT_CERTIFIED_INTERSECT(S)                                                                        \
  std::optional<raycert::Hit> raycert::certified::intersect(const S& s, const Ray& r, Query q, Stats* st,     \
                                                            long* prim) {                                     \
    return detail::by_filter(s, r, q, st, prim, [](const S& a, const Ray& b, Query c, long* d) {              \
      return filter(a, b, c, d);                                                                              \
    });                                                                                                       \
  }

// A solid, or a family of surfaces, with an event filter of its own.
#define RAYCERT_CERTIFIED_BY_FILTER(S)                                                                        \
  RAYCERT_CERTIFIED_INTERSECT(S)                                                                              \
  raycert::Crossings raycert::certified::crossings(const S& s, const Ray& r, Query q, Stats* st) {            \
    return detail::crossings_by_filter(s, r, q, st,                                                           \
                                       [](const S& a, const Ray& b, Query c) { return filter_crossings(a, b, c); }); \
  }

// A surface met once at most: mode all is its certified first hit as the one event.
#define RAYCERT_CERTIFIED_SURFACE(S)                                                                          \
  RAYCERT_CERTIFIED_INTERSECT(S)                                                                              \
  raycert::Crossings raycert::certified::crossings(const S& s, const Ray& r, Query q, Stats* st) {            \
    return single_crossing(intersect(s, r, Query{Mode::first, q.outputs | out::t}, st, nullptr));            \
  }
