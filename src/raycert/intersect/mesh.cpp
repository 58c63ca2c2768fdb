// The robust tier of the triangle mesh.
#include "raycert/intersect/mesh.h"

#include <cmath>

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
