#include "raycert/exact/trace.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "raycert/core/error.h"
#include "raycert/core/parallel.h"
#include "raycert/csg/csg.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/scene/dispatch_impl.h"

namespace raycert {
namespace {

// certified and exact on an untransformed shape: every shape has the same entry points
template <class S>
std::optional<Hit> tier_hit(const S& s, const Ray& r, Query q, Tier tier, certified::Stats* st, long* prim) {
  if (tier == Tier::certified) return certified::intersect(s, r, q, st, prim);
  auto e = exact::intersect_exact(s, r, q, prim);  // exact_ray(r), or a shape's own world-ray path
  if (!e) return std::nullopt;
  return e->hit;
}

template <class S>
Crossings tier_crossings(const S& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::certified) return certified::crossings(s, r, q, st);
  return exact::crossings(s, exact::exact_ray(r), q);
}

// --- transformed objects ---------------------------------------------------------------
// exact: the ray mapped by the exact M⁻¹ (rationals); the point rounded from the exact t
// on the world ray; the normal (M⁻¹)ᵀ·n exactly, then normalised in MPFR.
std::optional<exact::ExactHit> exact_transformed(const Object& o, const Ray& r, Query q, long* prim) {
  const exact::ExactInverse inv = exact::exact_inverse(*o.transform);
  const exact::ExactRay er = exact::to_object(inv, r);
  auto e = std::visit([&](const auto& s) { return exact::intersect_exact(s, er, q, prim); }, o.shape);
  if (!e) return e;
  if (q.wants(out::point)) e->hit.point = exact::point_on(r, e->t);
  if (q.wants(out::normal)) {
    e->normal_exact = exact::normal_to_world(inv, e->normal_exact);
    e->hit.normal = exact::unit_of(e->normal_exact);
  }
  return e;
}

// A certified hit of a transformed object in world space, from its bounded t: the point
// (when asked) rounded on the world ray, the normal mapped back. False when a coordinate's
// rounding is undecided.
bool certified_to_world(const Object& o, const Ray& r, Query q, const Bounded& t, Hit& h) {
  if (q.wants(out::point)) {
    for (int i = 0; i < 3; ++i)
      if (!certified::decide_rounding(Bounded::exact(r.origin[i]) + t * r.dir[i], h.point[i])) return false;
    h.has |= out::point;
  }
  if (h.has & out::normal) h.normal = normal_to_world(*o.transform, h.normal, q.normal_map);
  return true;
}

// certified: the double-double filter on the ray mapped by the bounded M⁻¹ (the exact
// mapped ray lies within the bounds, so every decision the filter takes is the exact
// one); the point is rounded on the world ray from the filter's bounded t. Whatever the
// filter cannot decide goes to exact_transformed.
std::optional<Hit> certified_transformed(const Object& o, const Ray& r, Query q, certified::Stats* st, long* prim) {
  if (st) ++st->rays;
  const certified::BRay br = to_object_bounded(*o.transform, r);
  Query qo = q;
  if (q.wants(out::point)) qo.outputs = (qo.outputs & ~out::point) | out::t;
  const certified::Filtered f =
      std::visit([&](const auto& s) { return certified::filter(s, br, qo, prim); }, o.shape);
  if (f.verdict == certified::Verdict::miss) return std::nullopt;
  if (f.verdict == certified::Verdict::hit) {
    Hit h = f.hit;
    if (certified_to_world(o, r, q, f.t, h)) return h;
  }
  if (st) ++st->fallbacks;
  auto e = exact_transformed(o, r, q, prim);
  if (!e) return std::nullopt;
  return e->hit;
}

// exact mode all: each event's point from its exact t on the world ray, its normal (when
// asked for) from its exact normal by (M⁻¹)ᵀ; every shape gives both for every event.
// `ts` (when given) receives each event's exact t.
Crossings exact_crossings_transformed(const Object& o, const Ray& r, Query q, std::vector<exact::QuadNum>* ts_out = nullptr) {
  const exact::ExactInverse inv = exact::exact_inverse(*o.transform);
  const exact::ExactRay er = exact::to_object(inv, r);
  std::vector<exact::QuadNum> local;
  std::vector<exact::QuadNum>& ts = ts_out ? *ts_out : local;
  std::vector<std::array<exact::QuadNum, 3>> normals;
  const bool normal = q.wants(out::normal);
  Crossings x = std::visit([&](const auto& s) { return exact::crossings(s, er, q, &ts, normal ? &normals : nullptr); },
                           o.shape);
  assert(ts.size() == x.events.size() && (!normal || normals.size() == x.events.size()));
  for (std::size_t k = 0; k < x.events.size(); ++k) {
    Hit& h = x.events[k].hit;
    if (q.wants(out::point)) {
      h.point = exact::point_on(r, ts[k]);
      h.has |= out::point;
    }
    if (normal) h.normal = exact::unit_of(exact::normal_to_world(inv, normals[k]));
  }
  return x;
}

// certified mode all on a transformed object: the shape's event filter on the ray mapped
// by the bounded M⁻¹ where it has one (the capped cylinder and cone), each point rounded on
// the world ray from the event's bounded t; every other shape, and anything undecided, goes
// to exact_crossings_transformed (counted).
Crossings certified_crossings_transformed(const Object& o, const Ray& r, Query q, certified::Stats* st) {
  if (st) ++st->rays;
  const certified::BRay br = to_object_bounded(*o.transform, r);
  Query qo = q;
  if (q.wants(out::point)) qo.outputs = (qo.outputs & ~out::point) | out::t;
  std::optional<Crossings> got = std::visit(
      [&](const auto& s) -> std::optional<Crossings> {
        if constexpr (requires(std::vector<Bounded>* ts) { certified::filter_crossings(s, br, qo, ts); }) {
          std::vector<Bounded> ts;
          certified::FilteredCrossings f = certified::filter_crossings(s, br, qo, &ts);
          if (!f.decided || ts.size() != f.crossings.events.size()) return std::nullopt;
          for (std::size_t k = 0; k < ts.size(); ++k)
            if (!certified_to_world(o, r, q, ts[k], f.crossings.events[k].hit)) return std::nullopt;
          return std::move(f.crossings);
        } else {
          return std::nullopt;
        }
      },
      o.shape);
  if (got) return std::move(*got);
  if (st) ++st->fallbacks;
  return exact_crossings_transformed(o, r, q);
}

// --- CSG ---------------------------------------------------------------------------------
// exact: the children's exact events merged on their exact t's (csg.h), so coincident faces
// group exactly. certified: the children's certified events (correctly rounded t's, the
// same events as exact's) merged on the rounded t's when no two are equal, since then the
// exact order is the rounded order and no two exact t's are equal; otherwise the whole CSG
// goes to exact.
struct ExactEvents {
  Crossings x;
  std::vector<exact::QuadNum> ts;   // each event's exact t
  std::vector<std::size_t> origin;  // where each event lies in its leaf's own event list
};

ExactEvents exact_events(const Object& o, const Ray& r, Query q) {
  count_work(true, o.is_csg(), q);
  ExactEvents out;
  if (!o.is_csg()) {
    if (o.transform) {
      out.x = exact_crossings_transformed(o, r, q, &out.ts);
    } else {
      const exact::ExactRay er = exact::exact_ray(r);
      out.x = std::visit([&](const auto& s) { return exact::crossings(s, er, q, &out.ts); }, o.shape);
    }
    out.origin = csg::identity_origin(out.x.events.size());
    return out;
  }
  const Csg& c = *o.csg;
  if (!csg::may_meet(c, r)) {  // the box alone (conservative: exact cannot meet the CSG)
    out.x = csg::empty_crossings();
    return out;
  }
  const Query cq = csg::child_query(q);
  std::vector<exact::QuadNum> ts;  // in tag() order
  csg::Gathered g = csg::gather(c, [&](const Object& ch) {
    ExactEvents e = exact_events(ch, r, cq);
    for (auto& t : e.ts) ts.push_back(std::move(t));
    return std::pair{std::move(e.x), std::move(e.origin)};
  });
  if (g.settled_empty) {
    out.x = csg::empty_crossings();
    return out;
  }
  const csg::Ordered ord =
      csg::order_by(csg::tag(c, g.xs), [&](std::size_t a, std::size_t b) { return exact::compare(ts[a], ts[b]); });
  csg::Combined m = csg::combine(c.op, g.in, ord.sorted, ord.group);
  out.x = std::move(m.x);
  for (std::size_t f : m.from) out.ts.push_back(ts[ord.index[f]]);
  out.origin = csg::merged_origin(g.origin, ord.index, m.from);
  return out;
}

struct CertifiedEvents {
  Crossings x;
  std::vector<std::size_t> origin;
};

CertifiedEvents certified_csg(const Object& o, const Ray& r, Query q, bool& fell_back) {
  count_work(true, true, q);
  const Csg& c = *o.csg;
  if (!csg::may_meet(c, r)) return {csg::empty_crossings(), {}};  // the box alone
  const Query cq = csg::child_query(q);
  csg::Gathered g = csg::gather(c, [&](const Object& ch) {
    if (ch.is_csg()) {
      CertifiedEvents e = certified_csg(ch, r, cq, fell_back);
      return std::pair{std::move(e.x), std::move(e.origin)};
    }
    certified::Stats st;
    Crossings x = crossings(ch, r, cq, Tier::certified, &st);
    fell_back = fell_back || st.fallbacks > 0;
    return std::pair{x, csg::identity_origin(x.events.size())};
  });
  if (g.settled_empty) return {csg::empty_crossings(), {}};
  const csg::Ordered ord = csg::order_by_t(csg::tag(c, g.xs));
  const bool tie = ord.sorted.size() > 1 && ord.group.back() + 1 != ord.sorted.size();
  bool undecided = false;
  for (const csg::Tagged& t : ord.sorted) undecided = undecided || t.e.hit.undecided;
  if (tie || undecided) {
    fell_back = true;
    ExactEvents e = exact_events(o, r, q);
    return {std::move(e.x), std::move(e.origin)};
  }
  csg::Combined m = csg::combine(c.op, g.in, ord.sorted, ord.group);
  return {std::move(m.x), csg::merged_origin(g.origin, ord.index, m.from)};
}

// A CSG object's events in certified or exact; `fell_back` says whether certified asked exact.
CertifiedEvents csg_events(const Object& o, const Ray& r, Query q, Tier tier, bool& fell_back) {
  if (tier == Tier::exact) {
    ExactEvents e = exact_events(o, r, q);
    return {std::move(e.x), std::move(e.origin)};
  }
  return certified_csg(o, r, q, fell_back);
}

void count_csg(certified::Stats* st, Tier tier, bool fell_back) {
  if (!st || tier != Tier::certified) return;
  ++st->rays;
  if (fell_back) ++st->fallbacks;
}

Crossings csg_crossings(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  bool fell_back = false;
  Crossings x = csg_events(o, r, q, tier, fell_back).x;
  count_csg(st, tier, fell_back);
  return x;
}

// mode first and any: the children's events with t only; then the winning event's leaf
// again with the outputs asked for (one normal per ray, not one per child event)
std::optional<Hit> csg_first(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st, long* prim) {
  bool fell_back = false;
  const CertifiedEvents e = csg_events(o, r, Query{Mode::all, out::t}, tier, fell_back);
  auto h = csg::first_hit(e.x, prim);
  if (h && (q.outputs & ~out::t) != 0) {
    const csg::Leaf leaf = csg::leaf_at(o, std::size_t(e.x.events.front().prim));
    Crossings lx;
    if (tier == Tier::exact) {
      lx = exact_events(*leaf.object, r, csg::child_query(q)).x;
    } else {
      certified::Stats ls;
      lx = crossings(*leaf.object, r, csg::child_query(q), Tier::certified, &ls);
      fell_back = fell_back || ls.fallbacks > 0;
    }
    h = lx.events.at(e.origin.front()).hit;
    if (leaf.flipped && (h->has & out::normal)) h->normal = -h->normal;
  }
  count_csg(st, tier, fell_back);
  return h;
}

// The exact t of object o's hit (o is known to be hit).
exact::QuadNum exact_t(const Object& o, const Ray& r) {
  if (o.is_csg()) return std::move(exact_events(o, r, Query{Mode::all, out::t}).ts.front());
  const exact::ExactRay er = o.transform ? exact::to_object(exact::exact_inverse(*o.transform), r) : exact::exact_ray(r);
  return std::visit(
      [&](const auto& s) { return std::move(exact::intersect_exact(s, er, Query{Mode::first, out::t})->t); }, o.shape);
}

}  // namespace

std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st, long* prim) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::intersect(o, r, q, tier, prim);
  if (prim) *prim = -1;
  count_work(false, o.is_csg(), q);
  if (o.is_csg()) return csg_first(o, r, q, tier, st, prim);
  if (!o.transform)
    return std::visit([&](const auto& s) { return tier_hit(s, r, q, tier, st, prim); }, o.shape);
  if (tier == Tier::certified) return certified_transformed(o, r, q, st, prim);
  auto e = exact_transformed(o, r, q, prim);
  if (!e) return std::nullopt;
  return e->hit;
}

Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::crossings(o, r, q, tier);
  if (o.is_csg()) return csg_crossings(o, r, q, tier, st);
  count_work(true, false, q);
  if (!o.transform) return std::visit([&](const auto& s) { return tier_crossings(s, r, q, tier, st); }, o.shape);
  if (tier == Tier::certified) return certified_crossings_transformed(o, r, q, st);
  return exact_crossings_transformed(o, r, q);
}

std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::trace_first(s, r, q, tier);
  // equal rounded t's: the exact t's decide
  return first_of(
      s, r, q, [&](std::size_t i, Query qi, long* prim) { return intersect(s.objects[i], r, qi, tier, st, prim); },
      [&](std::size_t i, std::size_t j) {
        const int c = exact::compare(exact_t(s.objects[i], r), exact_t(s.objects[j], r));
        return c < 0 || (c == 0 && i < j);
      });
}

SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::trace_all(s, r, q, tier);
  return events_of(s, r, [&](std::size_t i) { return crossings(s.objects[i], r, q, tier, st); });
}

void intersect_batch(const Object& o, std::span<const Ray> rays, Query q, Tier tier, std::span<std::optional<Hit>> out,
                     certified::Stats* st, std::span<long> prims, std::span<std::uint8_t> fell_back) {
  if (out.size() != rays.size() || (!prims.empty() && prims.size() != rays.size()) ||
      (!fell_back.empty() && fell_back.size() != rays.size()))
    throw InputError("batch", "one answer (and one prim and fallback flag, when asked for) per ray");
  if (tier == Tier::fast || tier == Tier::robust) {
    floating::intersect_batch(o, rays, q, tier, out, prims);
    std::fill(fell_back.begin(), fell_back.end(), std::uint8_t{0});
    return;
  }
  certified::Stats local;
  certified::Stats& stats = st ? *st : local;
  // one ray: the answer, its prim and whether it fell back
  const auto each = [&](auto&& one) {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      long prim = -1;
      const long long before = stats.fallbacks;
      out[i] = one(rays[i], &prim);
      if (!prims.empty()) prims[i] = prim;
      if (!fell_back.empty()) fell_back[i] = stats.fallbacks > before;
    }
  };
  if (o.is_csg() || o.transform) {  // the one-ray path
    each([&](const Ray& r, long* prim) { return intersect(o, r, q, tier, &stats, prim); });
    return;
  }
  count_work(false, false, q, long(rays.size()));
  std::visit([&](const auto& s) { each([&](const Ray& r, long* prim) { return tier_hit(s, r, q, tier, &stats, prim); }); },
             o.shape);
}

void trace_first_batch(const Scene& s, std::span<const Ray> rays, Query q, Tier tier,
                       std::span<std::optional<SceneHit>> out, int threads, certified::Stats* st,
                       std::span<std::uint8_t> fell_back) {
  if (out.size() != rays.size() || (!fell_back.empty() && fell_back.size() != rays.size()))
    throw InputError("batch", "one answer (and one fallback flag, when asked for) per ray");
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  constexpr std::size_t block = 256;
  const std::size_t blocks = (rays.size() + block - 1) / block;
  threads = int(std::min<std::size_t>(std::size_t(threads), std::max<std::size_t>(blocks, 1)));
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  certified::Stats total;
  run_on_threads(threads, [&](int) {
    certified::Stats mine;
    std::vector<std::optional<Hit>> hits;
    std::vector<long> prims;
    for (;;) {
      const std::size_t b = next.fetch_add(1);
      if (b >= blocks) break;
      const std::size_t lo = b * block, n = std::min(block, rays.size() - lo);
      const auto rs = rays.subspan(lo, n);
      const auto fb = fell_back.empty() ? std::span<std::uint8_t>{} : fell_back.subspan(lo, n);
      if (s.objects.size() == 1) {  // the object's own batch (no scene loop, no deferred outputs)
        hits.resize(n);
        prims.resize(n);
        intersect_batch(s.objects.front(), rs, q, tier, hits, &mine, prims, fb);
        for (std::size_t i = 0; i < n; ++i)
          out[lo + i] = hits[i] ? std::optional<SceneHit>(SceneHit{0, prims[i], *hits[i]}) : std::nullopt;
        continue;
      }
      for (std::size_t i = 0; i < n; ++i) {
        const long long before = mine.fallbacks;
        out[lo + i] = trace_first(s, rs[i], q, tier, &mine);
        if (!fb.empty()) fb[i] = mine.fallbacks > before;
      }
    }
    std::lock_guard lock(mu);
    total.rays += mine.rays;
    total.fallbacks += mine.fallbacks;
  });
  if (st) {
    st->rays += total.rays;
    st->fallbacks += total.fallbacks;
  }
}

}  // namespace raycert
