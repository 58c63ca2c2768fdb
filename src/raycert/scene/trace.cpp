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
  if (h.has & out::normal) h.normal = normal_to_world(T, h.normal, q.normal_map);
}

// A CSG object: its children's events merged (csg.h), equal t's being equal doubles;
// origin[k]: where event k lies in its leaf's own event list.
struct CsgEvents {
  Crossings x;
  std::vector<std::size_t> origin;
};

CsgEvents csg_events(const Object& o, const Ray& r, Query q, Tier tier) {
  count_work(true, true, q);
  const Csg& c = *o.csg;
  if (!csg::may_meet(c, r)) return {csg::empty_crossings(), {}};  // the box alone
  const Query cq = csg::child_query(q);
  csg::Gathered g = csg::gather(c, [&](const Object& ch) {
    if (ch.is_csg()) {
      CsgEvents e = csg_events(ch, r, cq, tier);
      return std::pair{std::move(e.x), std::move(e.origin)};
    }
    Crossings x = crossings(ch, r, cq, tier);
    return std::pair{x, csg::identity_origin(x.events.size())};
  });
  if (g.settled_empty) return {csg::empty_crossings(), {}};
  const csg::Ordered ord = csg::order_by_t(csg::tag(c, g.xs));
  csg::Combined m = csg::combine(c.op, g.in, ord.sorted, ord.group);
  return {std::move(m.x), csg::merged_origin(g.origin, ord.index, m.from)};
}

// mode first and any: the children's events with t only; then the winning event's leaf
// again with the outputs asked for (one normal per ray, not one per child event)
std::optional<Hit> csg_first(const Object& o, const Ray& r, Query q, Tier tier, long* prim) {
  const CsgEvents e = csg_events(o, r, Query{Mode::all, out::t}, tier);
  auto h = csg::first_hit(e.x, prim);
  if (!h || (q.outputs & ~out::t) == 0) return h;
  const csg::Leaf leaf = csg::leaf_at(o, std::size_t(e.x.events.front().prim));
  const Crossings lx = crossings(*leaf.object, r, csg::child_query(q), tier);
  Hit full = lx.events.at(e.origin.front()).hit;
  if (leaf.flipped && (full.has & out::normal)) full.normal = -full.normal;
  return full;
}

}  // namespace

std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, long* prim) {
  require_floating(tier);
  if (prim) *prim = -1;
  count_work(false, o.is_csg(), q);
  if (o.is_csg()) [[unlikely]]
    return csg_first(o, r, q, tier, prim);
  // untransformed: straight to the shape (the hot path copies nothing)
  if (!o.transform) return std::visit([&](const auto& s) { return tier_hit(s, o.fast, r, q, tier, prim); }, o.shape);
  const Ray ro = to_object(*o.transform, r);
  auto h = std::visit([&](const auto& s) { return tier_hit(s, o.fast, ro, q, tier, prim); }, o.shape);
  if (h) to_world(*o.transform, r, q, *h);
  return h;
}

void intersect_batch(const Object& o, std::span<const Ray> rays, Query q, Tier tier,
                     std::span<std::optional<Hit>> out, std::span<long> prims) {
  require_floating(tier);
  if (out.size() != rays.size() || (!prims.empty() && prims.size() != rays.size()))
    throw InputError("batch", "one answer (and one prim, when asked for) per ray");
  if (o.is_csg() || o.transform) {  // per ray: the one-ray path
    for (std::size_t i = 0; i < rays.size(); ++i) out[i] = intersect(o, rays[i], q, tier, prims.empty() ? nullptr : &prims[i]);
    return;
  }
  count_work(false, false, q, long(rays.size()));
  std::visit(
      [&](const auto& s) {
        const auto run = [&](auto&& one) {
          for (std::size_t i = 0; i < rays.size(); ++i) {
            long prim = -1;
            out[i] = one(rays[i], &prim);
            if (!prims.empty()) prims[i] = prim;
          }
        };
        if (tier == Tier::fast) run([&](const Ray& r, long* prim) { return dispatch::fast_hit(s, o.fast, r, q, prim); });
        else run([&](const Ray& r, long* prim) { return dispatch::robust_hit(s, r, q, prim); });
      },
      o.shape);
}

Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier) {
  require_floating(tier);
  if (o.is_csg()) return csg_events(o, r, q, tier).x;
  count_work(true, false, q);
  if (!o.transform) return std::visit([&](const auto& s) { return tier_crossings(s, o.fast, r, q, tier); }, o.shape);
  const Ray ro = to_object(*o.transform, r);
  Crossings x = std::visit([&](const auto& s) { return tier_crossings(s, o.fast, ro, q, tier); }, o.shape);
  for (Event& e : x.events) to_world(*o.transform, r, q, e.hit);
  return x;
}

std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier) {
  require_floating(tier);
  return first_of(
      s, r, q, [&](std::size_t i, Query qi, long* prim) { return intersect(s.objects[i], r, qi, tier, prim); },
      [](std::size_t i, std::size_t j) { return i < j; });  // equal t: the lower index
}

SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier) {
  require_floating(tier);
  return events_of(s, r, [&](std::size_t i) { return crossings(s.objects[i], r, q, tier); });
}

}  // namespace raycert::floating

namespace raycert {
WorkCounts& work_counts() {
  thread_local WorkCounts w;
  return w;
}
}  // namespace raycert
