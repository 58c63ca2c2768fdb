#include "raycert/exact/trace.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "raycert/exact/exact.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/scene/dispatch_impl.h"

namespace raycert {
namespace {

using dispatch::has_crossings;
using dispatch::is_quadric;
using dispatch::with_prim;

// certified and exact on an untransformed shape
template <class S>
std::optional<Hit> tier_hit(const S& s, const Ray& r, Query q, Tier tier, certified::Stats* st, long* prim) {
  if (tier == Tier::certified) {
    if constexpr (with_prim<S>) return certified::intersect(s, r, q, st, prim);
    else return certified::intersect(s, r, q, st);
  }
  std::optional<exact::ExactHit> e;
  if constexpr (with_prim<S>) e = exact::intersect_exact(s, r, q, prim);
  else e = exact::intersect_exact(s, r, q);
  if (!e) return std::nullopt;
  return e->hit;
}

template <class S>
Crossings tier_crossings(const S& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if constexpr (has_crossings<S>) {
    if (tier == Tier::certified) return certified::crossings(s, r, q, st);
    if constexpr (is_quadric<S>) return exact::crossings(s, exact::exact_ray(r), q);
    else return exact::crossings(s, r, q);
  } else {
    return dispatch::one_crossing(tier_hit(s, r, Query{Mode::first, q.outputs | out::t}, tier, st, nullptr));
  }
}

// --- transformed objects ---------------------------------------------------------------
// exact: the ray mapped by the exact M⁻¹ (rationals); the point rounded from the exact t
// on the world ray; the normal (M⁻¹)ᵀ·n exactly, then normalised in MPFR.
std::optional<exact::ExactHit> exact_transformed(const Object& o, const Ray& r, Query q, long* prim) {
  const exact::ExactInverse inv = exact::exact_inverse(*o.transform);
  const exact::ExactRay er = exact::to_object(inv, r);
  bool quadric = false;
  auto e = std::visit(
      [&](const auto& s) -> std::optional<exact::ExactHit> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (is_quadric<S>) {
          quadric = true;
          auto h = exact::intersect_quadric(s, er, q);
          if (!h) return std::nullopt;
          // the point on the world ray and the normal (M⁻¹)ᵀ·∇F, both from the exact root
          if (q.wants(out::point))
            for (int i = 0; i < 3; ++i)
              h->e.hit.point[i] = exact::nearest_double(exact::affine(r.origin[i], r.dir[i], h->t));
          if (q.wants(out::normal)) {
            std::array<exact::QuadNum, 3> w;
            for (std::size_t i = 0; i < 3; ++i) {
              w[i].d = h->gradient[0].d;
              for (std::size_t j = 0; j < 3; ++j) {
                w[i].p += inv.normal[3 * i + j] * h->gradient[j].p;
                w[i].q += inv.normal[3 * i + j] * h->gradient[j].q;
              }
            }
            h->e.hit.normal = exact::unit_of(w);
          }
          if (prim) *prim = -1;
          return h->e;
        } else if constexpr (with_prim<S>) {
          return exact::intersect_exact(s, er, q, prim);
        } else {
          return exact::intersect_exact(s, er, q);
        }
      },
      o.shape);
  if (!e || quadric) return e;
  if (q.wants(out::point)) e->hit.point = exact::point_on(r, e->t);
  if (q.wants(out::normal)) {
    e->normal_exact = exact::normal_to_world(inv, e->normal_exact);
    e->hit.normal = exact::unit_vector(e->normal_exact);
  }
  return e;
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
  const certified::Filtered f = std::visit(
      [&](const auto& s) -> certified::Filtered {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box>) return certified::filter(s.planes, br, qo, prim);
        else if constexpr (is_quadric<S>) return certified::filter(s, br, qo);
        else if constexpr (with_prim<S>) return certified::filter(s, br, qo, prim);
        else return certified::filter(s, br, qo);
      },
      o.shape);
  if (f.verdict == certified::Verdict::miss) return std::nullopt;
  if (f.verdict == certified::Verdict::hit) {
    Hit h = f.hit;
    bool ok = true;
    if (q.wants(out::point)) {
      for (int i = 0; i < 3 && ok; ++i)
        ok = certified::decide_rounding(Bounded::exact(r.origin[i]) + f.t * r.dir[i], h.point[i]);
      h.has |= out::point;
    }
    if (ok) {
      if (h.has & out::normal) h.normal = normal_to_world(*o.transform, h.normal);
      return h;
    }
  }
  if (st) ++st->fallbacks;
  auto e = exact_transformed(o, r, q, prim);
  if (!e) return std::nullopt;
  return e->hit;
}

// The exact normal of face/plane `prim` of a polyhedral shape, or of triangle `prim` of a mesh.
std::array<mpq_class, 3> face_normal(const Shape& sh, long prim) {
  if (const auto* m = std::get_if<Mesh>(&sh)) {
    const auto k = std::size_t(prim);
    return exact::exact_normal(m->corner(k, 0), m->corner(k, 1), m->corner(k, 2));
  }
  Vec3d n{0, 0, 1};
  if (const auto* p = std::get_if<ParallelPlanes>(&sh)) n = p->normal;
  else if (const auto* c = std::get_if<ConvexPolyhedron>(&sh)) n = c->planes[std::size_t(prim)].n;
  else if (const auto* b = std::get_if<Box>(&sh)) n = b->planes.planes[std::size_t(prim)].n;
  return {mpq_class(n.x), mpq_class(n.y), mpq_class(n.z)};
}

Crossings exact_crossings_transformed(const Object& o, const Ray& r, Query q) {
  const exact::ExactInverse inv = exact::exact_inverse(*o.transform);
  const exact::ExactRay er = exact::to_object(inv, r);
  std::vector<mpq_class> ts;
  Crossings x = std::visit(
      [&](const auto& s) -> Crossings {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, ParallelPlanes> || std::is_same_v<S, ConvexPolyhedron> ||
                      std::is_same_v<S, Box> || std::is_same_v<S, Mesh>) {
          return exact::crossings(s, er, q, &ts);
        } else if constexpr (is_quadric<S>) {
          std::vector<exact::QuadNum> qts;
          Crossings c = exact::crossings(s, er, Query{q.mode, q.outputs & ~(out::point | out::normal)}, &qts);
          for (std::size_t k = 0; k < c.events.size(); ++k) {
            if (q.wants(out::point)) {
              for (int i = 0; i < 3; ++i)
                c.events[k].hit.point[i] = exact::nearest_double(exact::affine(r.origin[i], r.dir[i], qts[k]));
              c.events[k].hit.has |= out::point;
            }
          }
          return c;  // events of a transformed quadric carry t and the point, no normal
        } else {
          Crossings c;
          if (auto h = exact_transformed(o, r, Query{Mode::first, q.outputs | out::t}, nullptr))
            c.events.push_back({h->hit, h->hit.degenerate ? EventKind::touch : EventKind::cross, -1});
          return c;
        }
      },
      o.shape);
  if (!ts.empty())
    for (std::size_t k = 0; k < x.events.size(); ++k) {
      Hit& h = x.events[k].hit;
      if (q.wants(out::point)) h.point = exact::point_on(r, ts[k]);
      if (q.wants(out::normal))
        h.normal = exact::unit_vector(exact::normal_to_world(inv, face_normal(o.shape, x.events[k].prim)));
    }
  return x;
}

// The exact t of object o's hit (o is known to be hit), as a quadratic-field number.
exact::QuadNum exact_t(const Object& o, const Ray& r) {
  const bool quadric = std::visit([](const auto& s) { return is_quadric<std::decay_t<decltype(s)>>; }, o.shape);
  if (o.transform && !quadric)
    return exact::QuadNum::rational(exact_transformed(o, r, Query{Mode::first, out::t}, nullptr)->t);
  return std::visit(
      [&](const auto& s) -> exact::QuadNum {
        using S = std::decay_t<decltype(s)>;
        if constexpr (is_quadric<S>) {
          const exact::ExactRay er =
              o.transform ? exact::to_object(exact::exact_inverse(*o.transform), r) : exact::exact_ray(r);
          return exact::intersect_quadric(s, er, Query{Mode::first, out::t})->t;
        } else if constexpr (with_prim<S>) {
          return exact::QuadNum::rational(exact::intersect_exact(s, r, Query{Mode::first, out::t}, nullptr)->t);
        } else {
          return exact::QuadNum::rational(exact::intersect_exact(s, r, Query{Mode::first, out::t})->t);
        }
      },
      o.shape);
}

}  // namespace

std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st, long* prim) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::intersect(o, r, q, tier, prim);
  if (prim) *prim = -1;
  if (!o.transform)
    return std::visit([&](const auto& s) { return tier_hit(s, r, q, tier, st, prim); }, o.shape);
  if (tier == Tier::certified) return certified_transformed(o, r, q, st, prim);
  auto e = exact_transformed(o, r, q, prim);
  if (!e) return std::nullopt;
  return e->hit;
}

Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::crossings(o, r, q, tier);
  if (!o.transform) return std::visit([&](const auto& s) { return tier_crossings(s, r, q, tier, st); }, o.shape);
  // mode all on a transformed object: certified asks exact (a filter for the mapped ray's
  // event lists is not built yet), counted as a fallback
  if (tier == Tier::certified && st) {
    ++st->rays;
    ++st->fallbacks;
  }
  return exact_crossings_transformed(o, r, q);
}

std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::trace_first(s, r, q, tier);
  // equal rounded t's: the exact t's decide
  return first_of(
      s, q, [&](std::size_t i, long* prim) { return intersect(s.objects[i], r, q, tier, st, prim); },
      [&](std::size_t i, std::size_t j) {
        return exact::compare(exact_t(s.objects[i], r), exact_t(s.objects[j], r)) < 0;
      });
}

SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if (tier == Tier::fast || tier == Tier::robust) return floating::trace_all(s, r, q, tier);
  return events_of(s, [&](std::size_t i) { return crossings(s.objects[i], r, q, tier, st); });
}

}  // namespace raycert
