// The certified and exact tiers of the triangle mesh: the BVH with the conservative slab
// test (bvh.h), and per triangle the certified filter with its exact fallback, or the
// exact test. No CGAL here: exact::intersect_exact(Triangle) does the exact work.
//
// Culling after a hit: the best hit's t is the double nearest its exact t, so the exact t
// may lie up to half an ulp ABOVE the rounded one. A triangle with the same exact t (a
// tie, which must still be seen to give it to the lower prim) or a smaller one could
// therefore lie beyond best.t; it cannot lie beyond nextafter(best.t, +inf), which is
// more than half an ulp above. So the boxes are culled against that, never best.t.
#include <algorithm>
#include <cmath>

#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"

namespace raycert {
namespace {

const Query t_only{Mode::first, out::t};

struct Candidate {
  Hit hit;
  std::uint32_t prim = 0;
  std::optional<mpq_class> t;  // the exact t, once it is known
};

const mpq_class& exact_t(const Mesh& m, const Ray& r, Candidate& c, certified::Stats* st) {
  if (!c.t) {
    if (st) ++st->fallbacks;
    c.t = exact::intersect_exact(m.triangles[c.prim], r, t_only)->t;  // known to be hit
  }
  return *c.t;
}

// a before b: the lesser exact t, then the lower prim. Rounding to nearest is monotone,
// so different rounded t's already order the exact ones; equal ones need the exact t's.
bool before(const Mesh& m, const Ray& r, Candidate& a, Candidate& b, certified::Stats* st) {
  if (a.hit.t < b.hit.t) return true;
  if (b.hit.t < a.hit.t) return false;
  const int c = cmp(exact_t(m, r, a, st), exact_t(m, r, b, st));
  return c != 0 ? c < 0 : a.prim < b.prim;
}

// What certified::intersect(Triangle) does (filter, then the exact fallback), keeping
// the exact t when the fallback ran.
std::optional<Candidate> certified_triangle(const Mesh& m, std::uint32_t k, const Ray& r, Query q,
                                            certified::Stats* st) {
  if (st) ++st->rays;
  const certified::Filtered f = certified::filter(m.triangles[k], r, q);
  if (f.verdict == certified::Verdict::hit) return Candidate{f.hit, k, std::nullopt};
  if (f.verdict == certified::Verdict::miss) return std::nullopt;
  if (st) ++st->fallbacks;
  auto e = exact::intersect_exact(m.triangles[k], r, q);
  if (!e) return std::nullopt;
  return Candidate{e->hit, k, std::move(e->t)};
}

std::optional<Candidate> exact_triangle(const Mesh& m, std::uint32_t k, const Ray& r, Query q, certified::Stats*) {
  auto e = exact::intersect_exact(m.triangles[k], r, q);
  if (!e) return std::nullopt;
  return Candidate{e->hit, k, std::move(e->t)};
}

// The first hit through the BVH with `test` per triangle (certified_triangle or
// exact_triangle). Candidates are tested for t only; the winner again for the outputs.
template <class Test>
std::optional<Candidate> first_hit(const Mesh& m, const Ray& r, Query q, certified::Stats* st, Test&& test) {
  std::optional<Candidate> best;
  double tmax = r.tmax;
  if (q.mode == Mode::any) {
    detail::walk_conservative(m, r, tmax, [&](std::uint32_t k) {
      best = test(m, k, r, q, st);
      return !best;
    });
    return best;
  }
  detail::walk_conservative(m, r, tmax, [&](std::uint32_t k) {
    auto c = test(m, k, r, t_only, st);
    if (c && (!best || before(m, r, *c, *best, st))) {
      best = std::move(c);
      tmax = std::min(r.tmax, std::nextafter(best->hit.t, INFINITY));  // see the file comment
    }
    return true;
  });
  if (best && (q.outputs & ~out::t) != 0) {
    auto full = test(m, best->prim, r, q, st);
    best->hit = full->hit;  // the same triangle, hit in every query
  }
  return best;
}

// Every triangle hit, sorted by exact t then prim.
template <class Test>
Crossings all_hits(const Mesh& m, const Ray& r, Query q, certified::Stats* st, Test&& test) {
  std::vector<Candidate> cs;
  const Query qa{Mode::first, q.outputs | out::t};
  detail::walk_conservative(m, r, r.tmax, [&](std::uint32_t k) {
    if (auto c = test(m, k, r, qa, st)) cs.push_back(std::move(*c));
    return true;
  });
  std::sort(cs.begin(), cs.end(), [](const Candidate& a, const Candidate& b) {
    return a.hit.t < b.hit.t || (!(b.hit.t < a.hit.t) && a.prim < b.prim);
  });
  // runs of equal rounded t: order by the exact t
  for (std::size_t i = 0; i < cs.size();) {
    std::size_t j = i + 1;
    while (j < cs.size() && !(cs[i].hit.t < cs[j].hit.t)) ++j;
    if (j - i > 1) {
      for (std::size_t k = i; k < j; ++k) (void)exact_t(m, r, cs[k], st);
      std::sort(cs.begin() + long(i), cs.begin() + long(j), [](const Candidate& a, const Candidate& b) {
        const int c = cmp(*a.t, *b.t);
        return c != 0 ? c < 0 : a.prim < b.prim;
      });
    }
    i = j;
  }
  Crossings x;
  for (const Candidate& c : cs)
    x.events.push_back({c.hit, c.hit.degenerate ? EventKind::touch : EventKind::cross, long(c.prim)});
  return x;
}

}  // namespace

namespace certified {

std::optional<Hit> intersect(const Mesh& s, const Ray& r, Query q, Stats* st, long* prim) {
  auto c = first_hit(s, r, q, st, certified_triangle);
  if (!c) return std::nullopt;
  if (prim) *prim = long(c->prim);
  return c->hit;
}

Crossings crossings(const Mesh& s, const Ray& r, Query q, Stats* st) {
  return all_hits(s, r, q, st, certified_triangle);
}

}  // namespace certified

namespace exact {

std::optional<ExactHit> intersect_exact(const Mesh& s, const Ray& r, Query q, long* prim) {
  auto c = first_hit(s, r, q, nullptr, exact_triangle);
  if (!c) return std::nullopt;
  if (prim) *prim = long(c->prim);
  return ExactHit{c->hit, std::move(*c->t)};  // exact_triangle always keeps the exact t
}

Crossings crossings(const Mesh& s, const Ray& r, Query q) { return all_hits(s, r, q, nullptr, exact_triangle); }

}  // namespace exact
}  // namespace raycert
