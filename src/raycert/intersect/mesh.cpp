// The robust tier of the triangle mesh, and the certified filter of a transformed one.
#include "raycert/intersect/mesh.h"

#include <cmath>
#include <limits>

#include "raycert/intersect/certified_detail.h"

namespace raycert::robust {

std::optional<Hit> intersect(const Mesh& m, const Ray& r, Query q, long* prim) {
  std::optional<Hit> best;
  std::uint32_t best_prim = 0;
  double tmax = r.tmax;
  detail::walk_conservative(m, r, tmax, [&](std::uint32_t k) {
    auto h = intersect(m.triangles[k], r, q);
    if (!h) return true;
    if (!best || h->t < best->t || (h->t == best->t && k < best_prim)) {
      best = h;
      best_prim = k;
      // the exact t of the best hit is at most t + t_err: keep every box that may hold a
      // triangle at or before it (rounded up by one step)
      tmax = std::min(r.tmax, std::nextafter(best->t + best->t_err, INFINITY));
    }
    return q.mode != Mode::any;
  });
  if (best && prim) *prim = long(best_prim);
  return best;
}

Crossings crossings(const Mesh& m, const Ray& r, Query q) {
  Crossings x;
  detail::walk_conservative(m, r, r.tmax, [&](std::uint32_t k) {
    if (auto h = intersect(m.triangles[k], r, q)) x.events.push_back({*h, EventKind::cross, long(k)});
    return true;
  });
  std::sort(x.events.begin(), x.events.end(), [](const Event& a, const Event& b) {
    return a.hit.t < b.hit.t || (a.hit.t == b.hit.t && a.prim < b.prim);
  });
  return x;
}

}  // namespace raycert::robust

namespace raycert::certified {
namespace {

// [lo, hi] ∋ the exact value of x: |exact − (hi + lo)| ≤ err, widened by |lo| (the sum
// rounded up by the factor) and rounded outwards by one step.
void enclose(const Bounded& x, double& lo, double& hi) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!std::isfinite(x.v.hi) || !std::isfinite(x.err)) {
    lo = -inf;
    hi = inf;
    return;
  }
  const double w = (x.err + std::abs(x.v.lo)) * (1 + 0x1p-50);
  lo = std::nextafter(x.v.hi - w, -inf);
  hi = std::nextafter(x.v.hi + w, inf);
}

}  // namespace

Filtered filter(const Mesh& m, const BRay& r, Query q, long* prim) {
  Filtered undecided;
  if (!detail::ray_in_range(r)) return undecided;
  Vec3d olo, ohi, dlo, dhi;
  for (int i = 0; i < 3; ++i) {
    enclose(r.o[i], olo[i], ohi[i]);
    enclose(r.d[i], dlo[i], dhi[i]);
  }
  const IntervalSlabRay sr = interval_slab_ray(olo, ohi, dlo, dhi, m.bvh.boxes_in_slab_range);

  if (q.mode == Mode::any) {
    // some decided hit answers; else a miss only if no triangle stayed open
    Filtered found;
    long found_prim = -1;
    bool open = false;
    detail::walk_interval(m, sr, r.tmin, r.tmax, [&](std::uint32_t k) {
      const Filtered c = filter(m.triangles[k], r, q);
      if (c.verdict == Verdict::undecided) open = true;
      if (c.verdict != Verdict::hit) return true;
      found = c;
      found_prim = long(k);
      return false;
    });
    if (found.verdict == Verdict::hit) {
      if (prim) *prim = found_prim;
      return found;
    }
    return open ? undecided : Filtered{Verdict::miss, {}};
  }

  // first: every triangle for t alone, the winner again for the other outputs
  const Query t_only{Mode::first, out::t};
  Filtered best;
  std::uint32_t best_k = 0;
  bool tie = false;                 // another hit rounds to the best t: the order is unknown
  std::vector<std::uint32_t> open;  // triangles the filter left undecided
  double tmax = r.tmax;
  detail::walk_interval(m, sr, r.tmin, tmax, [&](std::uint32_t k) {
    const Filtered c = filter(m.triangles[k], r, t_only);
    if (c.verdict == Verdict::undecided) open.push_back(k);
    if (c.verdict != Verdict::hit) return true;
    if (best.verdict != Verdict::hit || c.hit.t < best.hit.t) {
      // each decided t is the double nearest its exact t, and rounding is monotone: a
      // smaller rounded t is a smaller exact t (earlier hits all round above it)
      best = c;
      best_k = k;
      tie = false;
      // an exact t at or below the best exact one rounds at most to best.t, so lies
      // below nextafter(best.t): cull boxes beyond that
      tmax = std::min(r.tmax, std::nextafter(best.hit.t, std::numeric_limits<double>::infinity()));
    } else if (c.hit.t == best.hit.t) {
      tie = true;
    }
    return true;
  });
  if (tie) return undecided;
  // an open triangle matters unless its own box shows it cannot be hit at or before the best
  for (std::uint32_t k : open) {
    double tn;
    if (slab_interval(bounds(m.triangles[k]), sr, r.tmin, tmax, tn)) return undecided;
  }
  if (best.verdict != Verdict::hit) return {Verdict::miss, {}};
  if ((q.outputs & ~out::t) != 0) {
    const Bounded t = best.t;
    best = filter(m.triangles[best_k], r, Query{Mode::first, q.outputs | out::t});
    if (best.verdict != Verdict::hit) return undecided;  // an output the bound cannot round
    best.t = t;
  }
  if (prim) *prim = long(best_k);
  return best;
}

}  // namespace raycert::certified
