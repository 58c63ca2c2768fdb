#include "raycert/scene/trace.h"

#include <algorithm>
#include <cmath>

#include "raycert/core/error.h"
#include "raycert/core/fp_constants.h"
#include "raycert/csg/csg.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/triangle.h"
#include "raycert/scene/dispatch_impl.h"

namespace raycert::floating {
namespace {

[[gnu::cold, gnu::noinline]] void refuse_tier(Tier tier) {
  throw InputError("tier", std::string(tier_name(tier)) + " needs the exact library (raycert::exact, raycert/exact/trace.h)");
}
inline void require_floating(Tier tier) {
  if (tier != Tier::fast && tier != Tier::robust) [[unlikely]]
    refuse_tier(tier);
}

template <class S>
std::optional<Hit> tier_hit(const S& s, const FastData& fd, const Ray& r, Query q, Tier tier, long* prim) {
  if (tier == Tier::fast) return dispatch::fast_hit(s, fd, r, q, prim);
  return dispatch::robust_hit(s, r, q, prim);
}

template <class S>
Crossings tier_crossings(const S& s, const FastData& fd, const Ray& r, Query q, Tier tier) {
  if (tier == Tier::fast) return dispatch::fast_crossings(s, fd, r, q);
  return robust::crossings(s, r, q);
}

// the point on the world ray at t (with robust's bound), the normal by (M⁻¹)ᵀ
void to_world(const Transform& T, const Ray& r, Query q, Hit& h) {
  if (q.wants(out::point) && (h.has & out::point)) {
    double e = 0;
    for (int i = 0; i < 3; ++i) {
      const double td = h.t * r.dir[i];
      h.point[i] = r.origin[i] + td;
      e = std::max(e, std::abs(r.dir[i]) * h.t_err + fp::unit_roundoff * (std::abs(td) + std::abs(h.point[i])));
    }
    h.point_err = e * (1 + 0x1p-50);
  }
  if (h.has & out::normal) h.normal = normal_to_world(T, h.normal);
}

// A CSG object: its children's events merged (csg.h), equal t's being equal doubles.
Crossings csg_crossings(const Object& o, const Ray& r, Query q, Tier tier) {
  const Csg& c = *o.csg;
  const Query cq = csg::child_query(q);
  std::vector<Crossings> xs;
  std::vector<char> in;
  for (std::size_t i = 0; i < c.children.size(); ++i) {
    Crossings x = crossings(c.children[i], r, cq, tier);
    if (csg::settles_empty(c.op, i, x)) return csg::empty_crossings();
    in.push_back(x.inside_at_tmin ? 1 : 0);
    xs.push_back(std::move(x));
  }
  const csg::Ordered ord = csg::order_by_t(csg::tag(c, xs));
  return csg::combine(c.op, in, ord.sorted, ord.group).x;
}

}  // namespace

std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, long* prim) {
  require_floating(tier);
  if (prim) *prim = -1;
  if (o.is_csg()) [[unlikely]]
    return csg::first_hit(csg_crossings(o, r, q, tier), prim);
  // untransformed: straight to the shape (the hot path copies nothing)
  if (!o.transform) return std::visit([&](const auto& s) { return tier_hit(s, o.fast, r, q, tier, prim); }, o.shape);
  const Ray ro = to_object(*o.transform, r);
  auto h = std::visit([&](const auto& s) { return tier_hit(s, o.fast, ro, q, tier, prim); }, o.shape);
  if (h) to_world(*o.transform, r, q, *h);
  return h;
}

Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier) {
  require_floating(tier);
  if (o.is_csg()) return csg_crossings(o, r, q, tier);
  if (!o.transform) return std::visit([&](const auto& s) { return tier_crossings(s, o.fast, r, q, tier); }, o.shape);
  const Ray ro = to_object(*o.transform, r);
  Crossings x = std::visit([&](const auto& s) { return tier_crossings(s, o.fast, ro, q, tier); }, o.shape);
  for (Event& e : x.events) to_world(*o.transform, r, q, e.hit);
  return x;
}

std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier) {
  require_floating(tier);
  return first_of(
      s, q, [&](std::size_t i, long* prim) { return intersect(s.objects[i], r, q, tier, prim); },
      [](std::size_t, std::size_t) { return false; });  // equal t: the lower index keeps it
}

SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier) {
  require_floating(tier);
  return events_of(s, [&](std::size_t i) { return crossings(s.objects[i], r, q, tier); });
}

}  // namespace raycert::floating
