#include "raycert/exact/certified.h"

#include "raycert/exact/exact.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/shapes/registry.h"

namespace raycert::certified {
namespace {

template <class S>
std::optional<Hit> run(const S& s, const Ray& r, Query q, Stats* st) {
  if (st) ++st->rays;
  Filtered f = filter(s, r, q);
  if (f.verdict == Verdict::hit) return f.hit;
  if (f.verdict == Verdict::miss) return std::nullopt;
  if (st) ++st->fallbacks;
  auto e = exact::intersect_exact(s, r, q);
  if (!e) return std::nullopt;
  return e->hit;
}

template <class S>
std::optional<Hit> run_prim(const S& s, const Ray& r, Query q, Stats* st, long* prim) {
  if (st) ++st->rays;
  Filtered f = filter(s, r, q, prim);
  if (f.verdict == Verdict::hit) return f.hit;
  if (f.verdict == Verdict::miss) return std::nullopt;
  if (st) ++st->fallbacks;
  auto e = exact::intersect_exact(s, r, q, prim);
  if (!e) return std::nullopt;
  return e->hit;
}

// mode all: the event filter, or exact's events when one is undecided (counted)
template <class S>
Crossings run_crossings(const S& s, const Ray& r, Query q, Stats* st) {
  if (st) ++st->rays;
  FilteredCrossings f = filter_crossings(s, r, q);
  if (f.decided) return f.crossings;
  if (st) ++st->fallbacks;
  if constexpr (ShapeTraits<S>::family == ShapeFamily::quadratic_field) return exact::crossings(s, exact::exact_ray(r), q);
  else return exact::crossings(s, r, q);
}

}  // namespace

std::optional<Hit> intersect(const Cylinder& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Cone& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
Crossings crossings(const Cylinder& s, const Ray& r, Query q, Stats* st) { return run_crossings(s, r, q, st); }
Crossings crossings(const Cone& s, const Ray& r, Query q, Stats* st) { return run_crossings(s, r, q, st); }
Crossings crossings(const Sphere& s, const Ray& r, Query q, Stats* st) { return run_crossings(s, r, q, st); }
Crossings crossings(const Quadric& s, const Ray& r, Query q, Stats* st) { return run_crossings(s, r, q, st); }
std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Quadric& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Sphere& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Polygon& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const ParallelPlanes& s, const Ray& r, Query q, Stats* st, long* prim) {
  return run_prim(s, r, q, st, prim);
}
std::optional<Hit> intersect(const ConvexPolyhedron& s, const Ray& r, Query q, Stats* st, long* prim) {
  return run_prim(s, r, q, st, prim);
}
std::optional<Hit> intersect(const Box& s, const Ray& r, Query q, Stats* st, long* prim) {
  return run_prim(s.planes, r, q, st, prim);
}
Crossings crossings(const ParallelPlanes& s, const Ray& r, Query q, Stats* st) { return run_crossings(s, r, q, st); }
Crossings crossings(const ConvexPolyhedron& s, const Ray& r, Query q, Stats* st) { return run_crossings(s, r, q, st); }
Crossings crossings(const Box& s, const Ray& r, Query q, Stats* st) { return run_crossings(s.planes, r, q, st); }

}  // namespace raycert::certified
