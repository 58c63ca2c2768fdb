#include "raycert/exact/certified.h"

#include "raycert/exact/exact.h"

namespace raycert::certified {
namespace {

template <class S>
std::optional<Hit> run(const S& s, const Ray& r, Query q, Stats* st) {
  if (st) ++st->rays;
  Filtered f = filter(s, r, q);
  if (f.verdict == Verdict::hit) return f.hit;
  if (f.verdict == Verdict::miss) return std::nullopt;
  if (st) ++st->fallbacks;
  return exact::intersect(s, r, q);
}

}  // namespace

std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }
std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q, Stats* st) { return run(s, r, q, st); }

}  // namespace raycert::certified
