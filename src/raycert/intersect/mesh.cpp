// The robust tier of the triangle mesh, and the certified filter of a transformed one.
#include "raycert/intersect/mesh.h"

#include <cmath>
#include <limits>
#include <optional>

#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/robust_detail.h"

namespace raycert::fast {

}  // namespace raycert::fast

namespace raycert::robust {

namespace {
// robust::intersect(Triangle) at leaf position k: the classification on the corners, then the
// triangle's data for t (bit for bit what make_triangle stores: the double-double normal
// alone unless the normal or [u,v] is asked for).
// The ray's sheared frame, made at the first triangle test (a ray that reaches no leaf
// pays nothing for it).
struct LazyShear {
  const Ray& r;
  std::optional<detail::Shear> sh;
  const detail::Shear& get() {
    if (!sh) sh.emplace(r.dir);
    return *sh;
  }
};

std::optional<Hit> face_hit(const Mesh& m, std::uint32_t k, const Ray& r, LazyShear& sh, Query q) {
  const Vec3d &v0 = detail::face_corner(m, k, 0), &v1 = detail::face_corner(m, k, 1), &v2 = detail::face_corner(m, k, 2);
  if (!classify(v0, v1, v2, r, sh.get())) return std::nullopt;
  if (q.wants(out::normal) || q.wants(out::uv)) return finish(trusted_triangle(v0, v1, v2), r, q);
  return finish(v0, trusted_normal(v0, v1, v2), r, q);
}
}  // namespace

std::optional<Hit> intersect(const Mesh& m, const Ray& r, Query q, long* prim) {
  std::optional<Hit> best;
  std::uint32_t best_prim = 0;
  double tmax = r.tmax;
  LazyShear sh{r, std::nullopt};
  detail::walk_conservative(m, r, tmax, [&](std::uint32_t f) {
    auto h = face_hit(m, f, r, sh, q);
    if (!h) return true;
    const std::uint32_t k = m.bvh.prims[f];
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
  LazyShear sh{r, std::nullopt};
  detail::walk_conservative(m, r, r.tmax, [&](std::uint32_t f) {
    if (auto h = face_hit(m, f, r, sh, q)) x.events.push_back({*h, EventKind::cross, long(m.bvh.prims[f])});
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

// certified::filter(Triangle) at leaf position k.
Filtered face_filter(const Mesh& m, std::uint32_t k, const BRay& r, Query q) {
  return filter_triangle(detail::face_corner(m, k, 0), detail::face_corner(m, k, 1), detail::face_corner(m, k, 2), r, q);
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
    detail::walk_interval(m, sr, r.tmin, r.tmax, [&](std::uint32_t f) {
      const Filtered c = face_filter(m, f, r, q);
      if (c.verdict == Verdict::undecided) open = true;
      if (c.verdict != Verdict::hit) return true;
      found = c;
      found_prim = long(m.bvh.prims[f]);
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
  std::uint32_t best_k = 0;         // the best hit's leaf position
  bool tie = false;                 // another hit rounds to the best t: the order is unknown
  std::vector<std::uint32_t> open;  // leaf positions the filter left undecided
  double tmax = r.tmax;
  detail::walk_interval(m, sr, r.tmin, tmax, [&](std::uint32_t k) {
    const Filtered c = face_filter(m, k, r, t_only);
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
    const Aabb box = bounds(detail::face_corner(m, k, 0), detail::face_corner(m, k, 1), detail::face_corner(m, k, 2));
    if (slab_interval(box, sr, r.tmin, tmax, tn)) return undecided;
  }
  if (best.verdict != Verdict::hit) return {Verdict::miss, {}};
  if ((q.outputs & ~out::t) != 0) {
    const Bounded t = best.t;
    best = face_filter(m, best_k, r, Query{Mode::first, q.outputs | out::t});
    if (best.verdict != Verdict::hit) return undecided;  // an output the bound cannot round
    best.t = t;
  }
  if (prim) *prim = long(m.bvh.prims[best_k]);
  return best;
}

}  // namespace raycert::certified
