// The certified and exact tiers of the triangle mesh: the BVH with the conservative slab
// test (bvh.h), and per triangle the certified filter with its exact fallback, or the
// exact test, on the triangle's corners (the mesh keeps no Triangle). No CGAL here:
// exact::intersect_exact_triangle does the exact work.
//
// Culling after a hit: the best hit's t is the double nearest its exact t, so the exact t
// may lie up to half an ulp ABOVE the rounded one. A triangle with the same exact t (a
// tie, which must still be seen to give it to the lower prim) or a smaller one could
// therefore lie beyond best.t; it cannot lie beyond nextafter(best.t, +inf), which is
// more than half an ulp above. So the boxes are culled against that, never best.t.
//
// On a rational ray (a transformed mesh, exact tier) the walk encloses the ray's origin
// and direction in doubles (each rational rounded outwards by comparing it with its
// truncation) and uses the interval slab test of bvh.h, so culling stays conservative.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "raycert/core/fp_constants.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/certified_detail.h"
#include "raycert/intersect/line_filter.h"
#include "raycert/intersect/mesh.h"
#include "raycert/intersect/triangle.h"

namespace raycert {
namespace {

const Query t_only{Mode::first, out::t};
constexpr double inf = std::numeric_limits<double>::infinity();

// Doubles below and above a rational (mpq_get_d truncates; a step outwards when it is not
// exact; beyond the double range, the largest double or an infinity).
double below(const mpq_class& x) {
  const double d = x.get_d();
  if (!std::isfinite(d)) return d > 0 ? std::numeric_limits<double>::max() : -inf;
  return mpq_class(d) > x ? std::nextafter(d, -inf) : d;
}
double above(const mpq_class& x) {
  const double d = x.get_d();
  if (!std::isfinite(d)) return d < 0 ? -std::numeric_limits<double>::max() : inf;
  return mpq_class(d) < x ? std::nextafter(d, inf) : d;
}

// The walk of the BVH for each kind of ray; `tmax` an upper bound of the exact tmax.
// A world ray whose rationals are made on first use (the first triangle whose box the
// double walk meets): a miss converts nothing.
struct LazyRay {
  const Ray& r;
  mutable std::optional<exact::ExactRay> e;
  const exact::ExactRay& get() const {
    if (!e) e = exact::exact_ray(r);
    return *e;
  }
};

double tmax_above(const Ray& r) { return r.tmax; }
double tmax_above(const LazyRay& r) { return r.r.tmax; }
double tmax_above(const exact::ExactRay& r) { return r.tmax ? above(*r.tmax) : inf; }
template <class F>
void walk(const Mesh& m, const Ray& r, const double& tmax, F&& f) {
  detail::walk_conservative(m, r, tmax, f);
}
template <class F>
void walk(const Mesh& m, const LazyRay& r, const double& tmax, F&& f) {
  detail::walk_conservative(m, r.r, tmax, f);
}
template <class F>
void walk(const Mesh& m, const exact::ExactRay& r, const double& tmax, F&& f) {
  Vec3d olo, ohi, dlo, dhi;
  for (int i = 0; i < 3; ++i) {
    olo[i] = below(r.origin[std::size_t(i)]);
    ohi[i] = above(r.origin[std::size_t(i)]);
    dlo[i] = below(r.dir[std::size_t(i)]);
    dhi[i] = above(r.dir[std::size_t(i)]);
  }
  const IntervalSlabRay sr = interval_slab_ray(olo, ohi, dlo, dhi, m.bvh.boxes_in_slab_range);
  detail::walk_interval(m, sr, below(r.tmin), tmax, f);
}

struct Candidate {
  Hit hit;
  std::uint32_t prim = 0;      // the triangle
  std::uint32_t face = 0;      // its place in leaf order: mesh.bvh.prims[face] == prim
  std::optional<mpq_class> t;  // the exact t, once it is known
};

// Corner j of the triangle at leaf position `face`.
const Vec3d& corner(const Mesh& m, std::uint32_t face, int j) { return detail::face_corner(m, face, j); }

std::optional<exact::ExactHit> exact_face(const Mesh& m, std::uint32_t f, const exact::ExactRay& r, Query q) {
  return exact::intersect_exact_triangle(corner(m, f, 0), corner(m, f, 1), corner(m, f, 2), r, q);
}
std::optional<exact::ExactHit> exact_face(const Mesh& m, std::uint32_t f, const LazyRay& r, Query q) {
  return exact_face(m, f, r.get(), q);
}
std::optional<exact::ExactHit> exact_face(const Mesh& m, std::uint32_t f, const Ray& r, Query q) {
  return exact_face(m, f, exact::exact_ray(r), q);
}

template <class R>
const mpq_class& exact_t(const Mesh& m, const R& r, Candidate& c, certified::Stats* st) {
  if (!c.t) {
    if (st) ++st->fallbacks;
    c.t = exact_face(m, c.face, r, t_only)->t.p;  // known to be hit (a rational)
  }
  return *c.t;
}

// a before b: the lesser exact t, then the lower prim. Rounding to nearest is monotone,
// so different rounded t's already order the exact ones; equal ones need the exact t's.
template <class R>
bool before(const Mesh& m, const R& r, Candidate& a, Candidate& b, certified::Stats* st) {
  if (a.hit.t < b.hit.t) return true;
  if (b.hit.t < a.hit.t) return false;
  const int c = cmp(exact_t(m, r, a, st), exact_t(m, r, b, st));
  return c != 0 ? c < 0 : a.prim < b.prim;
}

// What certified::intersect(Triangle) does (filter, then the exact fallback) on the
// triangle at leaf position k (m.bvh.prims[k]), keeping the exact t when the fallback ran.
// First the line's side of each edge in the ray's sheared frame (line_filter.h, made once
// per ray): a miss there is filter_triangle's miss, and a line through the interior goes
// straight to t from the double-double normal; the rest take the whole filter.
struct CertifiedTriangle {
  detail::LineFrame frame;
  explicit CertifiedTriangle(const Ray& r) : frame(r, detail::ray_in_range(r)) {}
  // the line test inlined into the walk; the rest (about one triangle a ray) out of line
  [[gnu::always_inline]] std::optional<Candidate> operator()(const Mesh& m, std::uint32_t k, const Ray& r, Query q,
                                                             certified::Stats* st) const {
    if (st) ++st->rays;
    const detail::LineVerdict lv = detail::line_verdict(frame, corner(m, k, 0), corner(m, k, 1), corner(m, k, 2));
    if (lv == detail::LineVerdict::miss) return std::nullopt;
    return decide(m, k, r, q, st, lv);
  }
  [[gnu::noinline]] static std::optional<Candidate> decide(const Mesh& m, std::uint32_t k, const Ray& r, Query q,
                                                           certified::Stats* st, detail::LineVerdict lv) {
    const Vec3d &v0 = corner(m, k, 0), &v1 = corner(m, k, 1), &v2 = corner(m, k, 2);
    if (lv == detail::LineVerdict::inside)
      if (const auto f = certified::filter_inside_triangle(v0, v1, v2, r, q)) {
        if (f->verdict == certified::Verdict::hit) return Candidate{f->hit, m.bvh.prims[k], k, std::nullopt};
        return std::nullopt;  // out of [tmin, tmax]
      }
    const certified::Filtered f = certified::filter_triangle(v0, v1, v2, r, q);
    if (f.verdict == certified::Verdict::hit) return Candidate{f.hit, m.bvh.prims[k], k, std::nullopt};
    if (f.verdict == certified::Verdict::miss) return std::nullopt;
    if (st) ++st->fallbacks;
    auto e = exact_face(m, k, r, q);
    if (!e) return std::nullopt;
    return Candidate{e->hit, m.bvh.prims[k], k, std::move(e->t.p)};
  }
};

thread_local long exact_triangle_tests = 0;

template <class R>
std::optional<Candidate> exact_triangle(const Mesh& m, std::uint32_t k, const R& r, Query q, certified::Stats*) {
  ++exact_triangle_tests;
  auto e = exact_face(m, k, r, q);
  if (!e) return std::nullopt;
  return Candidate{e->hit, m.bvh.prims[k], k, std::move(e->t.p)};
}

// Whether the triangle at leaf position k may meet the ray within [tmin, tmax]: the
// conservative slab test on the triangle's own (exact) box, tighter than its leaf's — a
// false never drops a triangle the ray meets, so the exact tier runs its exact test only
// on the few whose boxes the ray may meet (Bvh: a leaf holds up to four). A ray known only
// within bounds (a transformed mesh) is not culled here.
//
// Then the line's sides of the three edges: the ray's line meets the closed triangle
// (V0, V1, V2) only if the signed volumes D_e = p1·((A − P0) × (B − P0)) of its edges
// (A, B) = (V0, V1), (V1, V2), (V2, V0) have no two of opposite signs (Plücker's test). In
// double, with a = fl(A − P0), b = fl(B − P0) (each component within u of its exact
// value, relatively) and D̂ = fl(p1·(a × b)), the exact D_e lies within
// (2u + u² + γ5)(1 + γ6)·M < 16u·M of D̂, M = fl(|p1|·(|a| × |b|)) with the absolute values
// taken componentwise (Higham, Lemma 3.1 and §3.1, for the products and the sums; the
// subtractions' 2u + u² on each product a_j·b_k). Two edges with D̂ beyond ±16u·M of
// opposite signs prove a miss. Outside the model — M not finite, or below 2^-900 where
// products may underflow — nothing is culled.
bool line_surely_misses(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r) {
  const Vec3d a[3] = {v0 - r.origin, v1 - r.origin, v2 - r.origin};
  bool pos = false, neg = false;
  for (int e = 0; e < 3; ++e) {
    const Vec3d &x = a[e], &y = a[(e + 1) % 3];
    const Vec3d c{x.y * y.z - x.z * y.y, x.z * y.x - x.x * y.z, x.x * y.y - x.y * y.x};
    const double d = r.dir.x * c.x + r.dir.y * c.y + r.dir.z * c.z;
    const Vec3d ca{std::abs(x.y * y.z) + std::abs(x.z * y.y), std::abs(x.z * y.x) + std::abs(x.x * y.z),
                   std::abs(x.x * y.y) + std::abs(x.y * y.x)};
    const double mag = std::abs(r.dir.x) * ca.x + std::abs(r.dir.y) * ca.y + std::abs(r.dir.z) * ca.z;
    if (!(mag >= 0x1p-900 && mag <= 0x1p1000)) return false;  // NaN, overflow or underflow: no verdict
    const double bound = 16 * fp::unit_roundoff * mag;
    pos = pos || d > bound;
    neg = neg || d < -bound;
  }
  return pos && neg;
}

struct TriangleCull {
  std::optional<SlabRay> sr;
  const Ray* ray = nullptr;
  bool may_meet(const Mesh& m, std::uint32_t k, double tmax) const {
    if (!sr) return true;
    const Vec3d &v0 = corner(m, k, 0), &v1 = corner(m, k, 1), &v2 = corner(m, k, 2);
    double tn = 0;
    if (!slab_conservative(bounds(v0, v1, v2), *sr, ray->tmin, tmax, tn)) return false;
    return !line_surely_misses(v0, v1, v2, *ray);
  }
};
TriangleCull cull_for(const Mesh& m, const Ray& r) { return {slab_ray(r, m.bvh.boxes_in_slab_range), &r}; }
TriangleCull cull_for(const Mesh& m, const LazyRay& r) { return cull_for(m, r.r); }
TriangleCull cull_for(const Mesh&, const exact::ExactRay&) { return {}; }

// The first hit through the BVH with `test` per triangle (CertifiedTriangle or
// exact_triangle; `cull`: each triangle's own box tested first, for the exact one).
// Candidates are tested for t only; the winner again for the outputs.
template <class R, class Test>
std::optional<Candidate> first_hit(const Mesh& m, const R& r, Query q, certified::Stats* st, Test&& test,
                                   bool cull = false) {
  std::optional<Candidate> best;
  const double tmax_r = tmax_above(r);
  double tmax = tmax_r;
  const TriangleCull tc = cull ? cull_for(m, r) : TriangleCull{};
  if (q.mode == Mode::any) {
    walk(m, r, tmax, [&](std::uint32_t k) {
      if (!tc.may_meet(m, k, tmax)) return true;
      best = test(m, k, r, q, st);
      return !best;
    });
    return best;
  }
  walk(m, r, tmax, [&](std::uint32_t k) {
    if (!tc.may_meet(m, k, tmax)) return true;
    auto c = test(m, k, r, t_only, st);
    if (c && (!best || before(m, r, *c, *best, st))) {
      best = std::move(c);
      tmax = std::min(tmax_r, std::nextafter(best->hit.t, INFINITY));  // see the file comment
    }
    return true;
  });
  if (best && (q.outputs & ~out::t) != 0) {
    auto full = test(m, best->face, r, q, st);
    best->hit = full->hit;  // the same triangle, hit in every query
  }
  return best;
}

// ---------------------------------------------------------------------------------
// Mode all: one event per distinct exact t, decided by a symbolic perturbation.
//
// The triangles a ray meets at one exact t all contain the point X = P0 + t·p1. When X
// lies inside a single triangle the ray crosses the surface there. When it lies on an
// edge or a vertex (shared or not), or the ray lies in a triangle's plane, counting one
// crossing per triangle is wrong: through an edge shared by two triangles it gives two
// crossings where the ray crosses once (or, grazing a ridge, not at all).
//
// Rule. Move the ray's origin to P0 + δ, δ = (ε, ε², ε³) for an infinitesimal ε > 0
// (Edelsbrunner–Mücke, "Simulation of Simplicity", ACM TOG 9(1), 1990): the perturbed
// line, parallel to the ray, meets no edge, no vertex and no plane that contains p1.
// Let k be the number of triangles of the group whose interior the perturbed line
// crosses (tmin and tmax are not re-checked: X is in range, and for small ε the
// perturbed hits lie near X). The group gives ONE event: `cross` if k is odd, `touch`
// if k is even (0 included). Its hit and prim are the lowest prim's.
//
// Why. For ε small enough the perturbed line meets, near X, exactly the triangles of
// the group it crosses and no other triangle (those are at a positive distance from X),
// and it crosses each transversally. For a closed mesh (the boundary of a solid) a
// generic line changes from outside to inside at each transversal crossing, so the
// points P(t − η) and P(t + η) (0 < η, small, off the surface; for ε ≪ η the perturbed
// line's points near them are on the same sides) are on different sides iff k is odd.
// The unperturbed ray is therefore counted as the generic nearby ray is: the parity of
// the `cross` events over [tmin, tmax] is the change of inside/outside between P(tmin)
// and P(tmax), for rays through shared edges and vertices too. Through an edge shared
// by two triangles this is the orientation rule: the two opposite vertices c1, c2 on
// different sides of the plane through the edge and p1 (det(b − a, c_i − a, p1) of
// opposite signs) give k = 1; on the same side (a ridge grazed) k = 0 or 2. At a vertex
// k is the number of fan triangles whose projection along p1 holds the perturbed point.
// A triangle whose plane contains p1 (det = 0: the ray is parallel to it or lies in it)
// is never crossed by the perturbed line and adds 0; a ray lying in the surface is so
// counted, consistently, at the edges where it enters and leaves the coplanar triangles.
// The rule is geometric: it needs no shared indices, so an unwelded mesh (coincident
// vertices) and T-junctions get it too; interior hits of self-intersecting triangles at
// the same point add up by parity (the even-odd rule).
//
// Computation. With s = P0 − V0, e1 = V1 − V0, e2 = V2 − V0 (Möller–Trumbore),
// det = e1·(p1 × e2) does not depend on P0; the numerators are affine in P0:
//   Nu = s·(p1 × e2),  gradient gu = p1 × e2,
//   Nv = p1·(s × e1) = s·(e1 × p1),  gradient gv = e1 × p1,
//   Nw = det − Nu − Nv,  gradient −gu − gv.
// At P0 + δ, N + ε·g_x + ε²·g_y + ε³·g_z has the sign of N if N ≠ 0, else of the first
// non-zero g_i; g = p1 × (an edge) is not 0 when det ≠ 0 (an edge parallel to p1 would
// put p1 in the plane). The perturbed line crosses the triangle iff the three perturbed
// signs times sign(det) are positive. Every sign is exact (rationals), so two triangles
// sharing an edge evaluate the same affine function up to a constant factor, and the
// perturbed point lies on one side of it for both: each edge belongs to exactly one side.
namespace {

using QV = std::array<mpq_class, 3>;
QV q_sub(const QV& a, const QV& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
QV q_cross(const QV& a, const QV& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
mpq_class q_dot(const QV& a, const QV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
QV q_vec(const Vec3d& v) { return {mpq_class(v.x), mpq_class(v.y), mpq_class(v.z)}; }

// The sign of N + ε·g_x + ε²·g_y + ε³·g_z for an infinitesimal ε > 0.
// sign of n + ε·(g·b1) + ε²·(g·b2) + ε³·(g·b3): δ = ε·b1 + ε²·b2 + ε³·b3, with b_i the
// world axes in the ray's space (the identity for a world ray), so that a transformed mesh
// is perturbed as its world-space twin is
int perturbed_sign(const mpq_class& n, const QV& g, const exact::ExactRay& r) {
  if (const int s = sgn(n)) return s;
  for (int i = 0; i < 3; ++i)
    if (const int s = r.world_axes ? sgn(q_dot(g, (*r.world_axes)[std::size_t(i)])) : sgn(g[std::size_t(i)])) return s;
  return 0;
}

// Whether the line P0 + δ + t·p1 crosses the interior of the triangle of face k (see above).
bool perturbed_line_crosses(const Mesh& m, std::uint32_t k, const exact::ExactRay& r) {
  const QV v0 = q_vec(corner(m, k, 0));
  const QV e1 = q_sub(q_vec(corner(m, k, 1)), v0), e2 = q_sub(q_vec(corner(m, k, 2)), v0);
  const QV s = q_sub(r.origin, v0);
  const QV gu = q_cross(r.dir, e2);
  const mpq_class det = q_dot(e1, gu);
  const int sigma = sgn(det);
  if (sigma == 0) return false;  // p1 in the triangle's plane: the perturbed line misses it
  const QV gv = q_cross(e1, r.dir);
  const mpq_class nu = q_dot(s, gu), nv = q_dot(s, gv);
  const QV gw{-gu[0] - gv[0], -gu[1] - gv[1], -gu[2] - gv[2]};
  return perturbed_sign(nu, gu, r) == sigma && perturbed_sign(nv, gv, r) == sigma &&
         perturbed_sign(det - nu - nv, gw, r) == sigma;
}

const exact::ExactRay& as_exact_ray(const exact::ExactRay& r, std::optional<exact::ExactRay>&) { return r; }
const exact::ExactRay& as_exact_ray(const LazyRay& r, std::optional<exact::ExactRay>&) { return r.get(); }
const exact::ExactRay& as_exact_ray(const Ray& r, std::optional<exact::ExactRay>& cache) {
  if (!cache) cache = exact::exact_ray(r);
  return *cache;
}

}  // namespace

// Every triangle hit, grouped by exact t (ties ordered by prim), one event per group
// (the rule above); `ts`, when given, receives the exact t's.
template <class R, class Test>
Crossings all_hits(const Mesh& m, const R& r, Query q, certified::Stats* st, Test&& test,
                   std::vector<mpq_class>* ts = nullptr) {
  std::vector<Candidate> cs;
  const Query qa{Mode::first, q.outputs | out::t};
  const double tmax = tmax_above(r);
  walk(m, r, tmax, [&](std::uint32_t k) {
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
  std::optional<exact::ExactRay> er;
  for (std::size_t i = 0; i < cs.size();) {
    // the group of equal exact t (equal rounded t's have their exact t's by now)
    std::size_t j = i + 1;
    while (j < cs.size() && !(cs[i].hit.t < cs[j].hit.t) && *cs[i].t == *cs[j].t) ++j;
    EventKind kind = EventKind::cross;  // one triangle, X inside it: k = 1
    if (j - i > 1 || cs[i].hit.boundary) {
      if (st) ++st->fallbacks;  // the rule is exact work
      const exact::ExactRay& q_ray = as_exact_ray(r, er);
      long k = 0;
      for (std::size_t g = i; g < j; ++g) k += perturbed_line_crosses(m, cs[g].face, q_ray) ? 1 : 0;
      kind = k % 2 == 1 ? EventKind::cross : EventKind::touch;
    }
    x.events.push_back({cs[i].hit, kind, long(cs[i].prim)});
    if (ts) ts->push_back(exact_t(m, r, cs[i], st));
    i = j;
  }
  return x;
}

// The exact hit of the winner, with the triangle's exact normal when it is asked for.
std::optional<exact::ExactHit> exact_hit(const Mesh& s, std::optional<Candidate> c, Query q, long* prim) {
  if (!c) return std::nullopt;
  if (prim) *prim = long(c->prim);
  exact::ExactHit e{c->hit, exact::QuadNum(std::move(*c->t)), {}};  // exact_triangle always keeps the exact t
  if (q.wants(out::normal)) {
    const auto n = exact::exact_normal(corner(s, c->face, 0), corner(s, c->face, 1), corner(s, c->face, 2));
    for (std::size_t i = 0; i < 3; ++i) e.normal_exact[i] = n[i];
  }
  return e;
}

const auto exact_any = [](const Mesh& m, std::uint32_t k, const auto& r, Query q, certified::Stats* st) {
  return exact_triangle(m, k, r, q, st);
};

}  // namespace

namespace certified {

// Stats counts rays, as for every other shape: a ray falls back when any of its triangle
// tests or tie comparisons needed the exact tier.
namespace {
void count(Stats* st, const Stats& local) {
  if (!st) return;
  ++st->rays;
  if (local.fallbacks > 0) ++st->fallbacks;
}
}  // namespace

std::optional<Hit> intersect(const Mesh& s, const Ray& r, Query q, Stats* st, long* prim) {
  Stats local;
  auto c = first_hit(s, r, q, &local, CertifiedTriangle(r));
  count(st, local);
  if (!c) return std::nullopt;
  if (prim) *prim = long(c->prim);
  return c->hit;
}

Crossings crossings(const Mesh& s, const Ray& r, Query q, Stats* st) {
  Stats local;
  Crossings x = all_hits(s, r, q, &local, CertifiedTriangle(r));
  count(st, local);
  return x;
}

}  // namespace certified

namespace exact {

long mesh_triangle_tests() { return exact_triangle_tests; }

std::array<mpq_class, 3> exact_normal(const Triangle& t) { return exact_normal(t.v0, t.v1, t.v2); }
std::array<mpq_class, 3> exact_normal(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2) {
  std::array<mpq_class, 3> e1, e2, n;
  for (std::size_t i = 0; i < 3; ++i) {
    e1[i] = mpq_class(v1[int(i)]) - mpq_class(v0[int(i)]);
    e2[i] = mpq_class(v2[int(i)]) - mpq_class(v0[int(i)]);
  }
  for (std::size_t i = 0; i < 3; ++i) n[i] = e1[(i + 1) % 3] * e2[(i + 2) % 3] - e1[(i + 2) % 3] * e2[(i + 1) % 3];
  return n;
}

std::optional<ExactHit> intersect_exact(const Mesh& s, const Ray& r, Query q, long* prim) {
  if (prim) *prim = -1;
  const LazyRay lazy{r, std::nullopt};
  return exact_hit(s, first_hit(s, lazy, q, nullptr, exact_any, true), q, prim);
}

std::optional<ExactHit> intersect_exact(const Mesh& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return exact_hit(s, first_hit(s, r, q, nullptr, exact_any, true), q, prim);
}

Crossings crossings(const Mesh& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  std::vector<mpq_class> rts;
  Crossings x = all_hits(s, r, q, nullptr, exact_any, ts ? &rts : nullptr);
  if (ts)
    for (auto& t : rts) ts->push_back(QuadNum(std::move(t)));
  if (normals)
    for (const Event& e : x.events) {
      const auto k = std::size_t(e.prim);
      const auto n = exact_normal(s.corner(k, 0), s.corner(k, 1), s.corner(k, 2));
      normals->push_back({n[0], n[1], n[2]});
    }
  return x;
}

}  // namespace exact
}  // namespace raycert
