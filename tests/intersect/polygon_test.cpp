// General planar polygon in all four tiers: the fast tier's operation counts and typed
// cases; exact against an independent rule (unions of closed rectangles); certified
// against exact, bit for bit, on rays exactly through the reflex vertex and along/through
// edges, k ulp beside them, nearly parallel, lying in the plane, and uniform; robust
// within its bound; two polygons sharing an edge (watertight); bad input.
// Polygons are embedded as X = V0 + a·U + b·V with integer U, V and small dyadic a, b, so
// their vertices are exactly coplanar doubles and every constructed target is exact.
#include <gtest/gtest.h>

#include "four_tiers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "../support/compare.h"
#include "../support/exact_value.h"
#include "../support/random.h"
#include "raycert/core/counting.h"
#include "raycert/core/error.h"
#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/rounding.h"
#include "raycert/intersect/polygon.h"

namespace raycert {
namespace {

using test::same_bits;
using test::same_hit;
using P2 = std::pair<double, double>;

const Query t_point{Mode::first, out::t | out::point};

struct Rect {
  double a0, b0, a1, b1;
};

// A 2D outline, optionally with the closed rectangles whose union it bounds.
struct Outline {
  std::string name;
  std::vector<P2> pts;
  std::vector<Rect> rects;  // empty: no independent rule
};

// L: [0,4]×[0,2] ∪ [0,2]×[0,4]; the reflex vertex is (2,2), index 3.
Outline l_shape() { return {"L", {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}, {{0, 0, 4, 2}, {0, 0, 2, 4}}}; }
// Comb: base [0,5]×[0,1], teeth [0,1], [2,3], [4,5] × [1,3]; clockwise order.
Outline comb() {
  std::vector<P2> p{{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  std::reverse(p.begin(), p.end());
  return {"comb", p, {{0, 0, 5, 1}, {0, 1, 1, 3}, {2, 1, 3, 3}, {4, 1, 5, 3}}};
}
// A four-pointed star, 8 vertices, reflex at (±1, ±1)/2 scaled.
Outline star() {
  return {"star", {{4, 0}, {0.75, 0.75}, {0, 4}, {-0.75, 0.75}, {-4, 0}, {-0.75, -0.75}, {0, -4}, {0.75, -0.75}}, {}};
}

struct Embedding {
  std::string name;
  Vec3d v0, u, v;
  [[nodiscard]] Vec3d at(double a, double b) const { return v0 + a * u + b * v; }
  [[nodiscard]] Vec3d normal() const { return cross(u, v); }  // integer, exact
};

const Embedding flat{"flat", {0.5, -0.25, 1}, {1, 0, 0}, {0, 1, 0}};
const Embedding tilted{"tilted", {0.75, -1.5, 2.25}, {2, 1, -1}, {-1, 3, 2}};
const Embedding steep{"steep", {-1.25, 0.5, 0.125}, {1, -2, 3}, {3, 1, -1}};

Polygon embed(const Outline& o, const Embedding& e) {
  std::vector<Vec3d> v;
  for (auto [a, b] : o.pts) v.push_back(e.at(a, b));
  return make_polygon(v);
}

// The independent rule: in the union of closed rectangles; on its boundary when some
// diagonal neighbour at distance 1/8 is outside (features lie on integers, targets on a
// 1/4 grid).
bool in_union(const Outline& o, double a, double b) {
  for (const Rect& r : o.rects)
    if (r.a0 <= a && a <= r.a1 && r.b0 <= b && b <= r.b1) return true;
  return false;
}
bool on_union_boundary(const Outline& o, double a, double b) {
  if (!in_union(o, a, b)) return false;
  for (double da : {-0.125, 0.125})
    for (double db : {-0.125, 0.125})
      if (!in_union(o, a + da, b + db)) return true;
  return false;
}

// certified and exact agree bit for bit (t, point, degenerate) and on the boundary flag.
void expect_agree(const Polygon& p, const Ray& r, Query q, certified::Stats* st) {
  const auto c = certified::intersect(p, r, q, st);
  const auto e = exact::intersect_exact(p, r, q);
  ASSERT_TRUE(same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, q.outputs)) << test::describe(r);
  if (c && e) EXPECT_EQ(c->boundary, e->hit.boundary) << test::describe(r);
}

double nudge(double x, int k) {
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, k > 0 ? INFINITY : -INFINITY);
  return x;
}

// ---------------------------------------------------------------------------------
// fast: operation counts
using C = Counted<double>;

TEST(PolygonOpCounts, PlanePartIsTheSeedsAndThe2DTestAddsPerVertexAndPerStraddlingEdge) {
  const auto pg = fast::prepare<C>(embed(l_shape(), flat));  // plane z = 1, projection (x, y)
  // the hit point (1.5, 2.75) and the notch point (3.5, 2.75): vertex y − (−0.25) is
  // 0, 0, 2, 2, 4, 4 against 3, so edges 3 and 5 straddle (S = 2), M = 6
  const auto inside = fast::convert<C>(Ray{{1.5, 2.75, 5}, {0, 0, -1}});
  const auto notch = fast::convert<C>(Ray{{3.5, 2.75, 5}, {0, 0, -1}});
  const long M = 6, S = 2;
  const long plane_add = 5 + 3, plane_mul = 6 + 3, plane_div = 1;  // seed §5: 8± 9* 1/
  const long test_add = 3 * S, test_mul = 2 * S, test_cmp = M + S;  // the 2D crossing test
  for (const auto& [ray, hits] : {std::pair{inside, true}, std::pair{notch, false}}) {
    op_counts = {};
    EXPECT_EQ(fast::intersect(pg, ray, Query{}).has_value(), hits);
    EXPECT_EQ(op_counts.add, plane_add + test_add);
    EXPECT_EQ(op_counts.mul, plane_mul + test_mul);
    EXPECT_EQ(op_counts.div, plane_div);
    EXPECT_EQ(op_counts.cmp, 1 + test_cmp) << "the parallel test, then the 2D test";
    EXPECT_EQ(op_counts.range_cmp, 2);
    EXPECT_EQ(op_counts.sqrt, 0);
  }
  // a parallel ray is rejected after 2± 3*; a normal and a point cost nothing more
  op_counts = {};
  EXPECT_FALSE(fast::intersect(pg, fast::convert<C>(Ray{{1, 1, 5}, {1, 2, 0}}), Query{}));
  EXPECT_EQ(op_counts.add, 2);
  EXPECT_EQ(op_counts.mul, 3);
  EXPECT_EQ(op_counts.cmp, 1);
  op_counts = {};
  EXPECT_TRUE(fast::intersect(pg, inside, Query{Mode::first, out::t | out::point | out::normal}));
  EXPECT_EQ(op_counts.add, plane_add + test_add);
  EXPECT_EQ(op_counts.mul, plane_mul + test_mul);
}

// ---------------------------------------------------------------------------------
// fast: typed over scalars, dyadic cases exact in each
template <class T>
class FastPolygon : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(FastPolygon, Scalars);

TYPED_TEST(FastPolygon, LShapeHitsArmsMissesNotch) {
  using T = TypeParam;
  const Polygon poly = embed(l_shape(), flat);
  const auto pg = fast::prepare<T>(poly);
  const Query all{Mode::first, out::t | out::point | out::normal};
  auto down = [](double a, double b) { return fast::convert<T>(Ray{flat.at(a, b) + Vec3d{0, 0, 2}, {0, 0, -0.5}}); };
  auto h = fast::intersect(pg, down(1, 3), all);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, T(4));
  EXPECT_EQ(h->point.x, T(1.5));
  EXPECT_EQ(h->point.y, T(2.75));
  EXPECT_EQ(h->point.z, T(1));
  EXPECT_EQ(h->normal.z, T(1));
  EXPECT_TRUE(fast::intersect(pg, down(3, 1), all));
  EXPECT_TRUE(fast::intersect(pg, down(0.5, 0.5), all));
  EXPECT_FALSE(fast::intersect(pg, down(3, 3), all));      // the notch
  EXPECT_FALSE(fast::intersect(pg, down(-0.5, 1), all));   // left of it
  EXPECT_FALSE(fast::intersect(pg, down(1, 4.5), all));    // above it
  auto r = down(1, 3);
  r.tmax = T(3.5);
  EXPECT_FALSE(fast::intersect(pg, r, all));
  EXPECT_FALSE(fast::intersect(pg, fast::convert<T>(Ray{{1, 1, 3}, {1, 0, 0}}), all));  // parallel
  // a tilted plane and the comb: well inside a tooth, inside a gap
  const auto cb = fast::prepare<T>(embed(comb(), tilted));
  const Vec3d o = tilted.at(2.5, 2) + 3 * tilted.normal();
  EXPECT_TRUE(fast::intersect(cb, fast::convert<T>(Ray{o, tilted.at(2.5, 2) - o}), all));
  const Vec3d g = tilted.at(3.5, 2);
  EXPECT_FALSE(fast::intersect(cb, fast::convert<T>(Ray{o, g - o}), all));
}

// ---------------------------------------------------------------------------------
// exact: against the union of rectangles, rays exactly through every quarter-grid point
TEST(PolygonExact, AgreesWithUnionOfRectanglesOnGridTargets) {
  test::Rng rng(501);
  long boundary = 0, hits = 0;
  for (const Outline& o : {l_shape(), comb()})
    for (const Embedding* e : {&flat, &tilted, &steep}) {
      const Polygon p = embed(o, *e);
      for (double a = -0.5; a <= 5.5; a += 0.25)
        for (double b = -0.5; b <= 4.5; b += 0.25) {
          const Vec3d target = e->at(a, b);
          const Vec3d origin = target + Vec3d{rng.integer(-8, 8) / 4.0, rng.integer(-8, 8) / 4.0, 3};
          const Ray r{origin, target - origin};
          if (dot(e->normal(), r.dir) == 0) continue;
          const auto h = exact::intersect_exact(p, r, Query{Mode::first, out::t | out::point | out::normal});
          ASSERT_EQ(h.has_value(), in_union(o, a, b)) << o.name << " " << e->name << " " << a << "," << b;
          if (!h) continue;
          ++hits;
          EXPECT_EQ(test::rational(h->t), 1);
          EXPECT_EQ(h->hit.point, target);
          EXPECT_EQ(h->hit.boundary, on_union_boundary(o, a, b)) << o.name << " " << a << "," << b;
          boundary += h->hit.boundary;
          // the exact normal is the Newell normal: 2·area·(U × V), the area signed
          const double area2 = o.name == "L" ? 24 : -22;
          for (int c = 0; c < 3; ++c) EXPECT_EQ(h->normal_exact[std::size_t(c)].p, area2 * e->normal()[c]);
        }
    }
  EXPECT_GT(boundary, 300);
  EXPECT_GT(hits, 1000);
}

TEST(PolygonExact, RayInThePlaneHitsAtTheFirstTOfTheOverlap) {
  const Polygon p = embed(l_shape(), tilted);
  auto ray = [](P2 from, P2 dir, double tmin = 0) {
    return Ray{tilted.at(from.first, from.second), dir.first * tilted.u + dir.second * tilted.v, tmin};
  };
  struct Case {
    Ray r;
    std::optional<double> t;
    bool boundary;
  };
  const Case cases[] = {
      {ray({5, 3}, {-1, 0}), 3, true},              // enters the upper arm at a = 2
      {ray({1, 1}, {1, 1}), 0, false},              // starts inside
      {ray({3, 3}, {-1, -1}), 1, true},             // through the reflex vertex
      {ray({3, 3}, {1, 1}), std::nullopt, false},   // away from it
      {ray({6, 2}, {-1, 0}), 2, true},              // along the edge b = 2 from a = 4
      {ray({-1, 4}, {1, 0}), 1, true},              // along the top edge b = 4
      {ray({1, -1}, {0, 1}, 0.5), 1, true},         // tmin before the entry
      {ray({1, -1}, {0, 1}, 2), 2, false},          // tmin inside
      {ray({1, -1}, {0, 1}, 5.5), std::nullopt, false},  // tmin past the exit at 5
      {ray({3, 3}, {0, 0.5}), std::nullopt, false}, // upwards from the notch
  };
  for (const Case& c : cases) {
    const auto h = exact::intersect_exact(p, c.r, t_point);
    ASSERT_EQ(h.has_value(), c.t.has_value()) << test::describe(c.r);
    if (!h) continue;
    EXPECT_EQ(test::rational(h->t), *c.t) << test::describe(c.r);
    EXPECT_TRUE(h->hit.degenerate);
    EXPECT_EQ(h->hit.boundary, c.boundary) << test::describe(c.r);
    // certified falls back and agrees
    certified::Stats st;
    expect_agree(p, c.r, t_point, &st);
    EXPECT_EQ(st.fallbacks, 1);
  }
  // bounded: the entry beyond tmax is a miss
  Ray r = ray({5, 3}, {-1, 0});
  r.tmax = 2.5;
  EXPECT_FALSE(exact::intersect_exact(p, r, t_point));
}

TEST(PolygonExact, RationalRayAndRoundedOutputs) {
  const Polygon p = embed(l_shape(), flat);  // z = 1
  exact::ExactRay r;
  r.origin = {mpq_class(4, 3), mpq_class(7, 3), mpq_class(2)};
  r.dir = {mpq_class(0), mpq_class(0), mpq_class(-3)};
  r.tmin = 0;
  const auto h = exact::intersect_exact(p, r, Query{Mode::first, out::t | out::point | out::normal});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, mpq_class(1, 3));
  EXPECT_EQ(h->hit.t, 1.0 / 3.0);  // division is correctly rounded
  EXPECT_EQ(h->hit.point.x, 4.0 / 3.0);
  EXPECT_EQ(h->hit.point.y, 7.0 / 3.0);
  EXPECT_EQ(h->hit.point.z, 1.0);
  EXPECT_EQ(h->hit.normal, (Vec3d{0, 0, 1}));
  EXPECT_FALSE(h->hit.boundary);
  r.origin[0] = mpq_class(-1, 3);  // outside by a third
  EXPECT_FALSE(exact::intersect_exact(p, r, Query{}));
}

// ---------------------------------------------------------------------------------
// certified == exact on hard rays
struct Targets {
  std::vector<P2> vertices, edges, inner;
};

Targets targets_of(const Outline& o, test::Rng& rng, int n) {
  Targets t;
  t.vertices = o.pts;
  const std::size_t m = o.pts.size();
  for (int i = 0; i < n; ++i) {
    const std::size_t k = std::size_t(rng.integer(0, int(m) - 1));
    const P2 a = o.pts[k], b = o.pts[(k + 1) % m];
    const double s = rng.integer(0, 16) / 16.0;
    t.edges.push_back({a.first + s * (b.first - a.first), a.second + s * (b.second - a.second)});
    t.inner.push_back({rng.integer(-40, 40) / 8.0, rng.integer(-40, 40) / 8.0});
  }
  return t;
}

TEST(PolygonCertified, EqualsExactThroughVerticesEdgesAndBesideThem) {
  test::Rng rng(502);
  certified::Stats st;
  long through_boundary = 0;
  for (const Outline& o : {l_shape(), comb(), star()})
    for (const Embedding* e : {&flat, &tilted, &steep}) {
      SCOPED_TRACE(o.name + " " + e->name);
      const Polygon p = embed(o, *e);
      const Targets tg = targets_of(o, rng, 300);
      std::vector<P2> all = tg.vertices;
      all.insert(all.end(), tg.edges.begin(), tg.edges.end());
      all.insert(all.end(), tg.inner.begin(), tg.inner.end());
      for (const P2& ab : all) {
        const Vec3d target = e->at(ab.first, ab.second);
        const Vec3d origin = target + Vec3d{rng.integer(-32, 32) / 8.0, rng.integer(-32, 32) / 8.0,
                                            rng.integer(-32, 32) / 8.0};
        const Ray r{origin, target - origin};
        if (r.dir == Vec3d{0, 0, 0}) continue;
        expect_agree(p, r, t_point, &st);
        const auto ex = exact::intersect_exact(p, r, t_point);
        if (ex && ex->hit.boundary && !ex->hit.degenerate) {
          ++through_boundary;
          EXPECT_EQ(test::rational(ex->t), 1);  // the ray meets the boundary at its target
        }
        // k ulp beside, in each direction component
        for (int k : {-3, -1, 1, 2}) {
          Ray s = r;
          const int c = rng.integer(0, 2);
          s.dir[c] = nudge(s.dir[c], k);
          expect_agree(p, s, t_point, &st);
        }
        // bounded rays ending or starting exactly at the target
        expect_agree(p, Ray{origin, r.dir, 0.5, 1.0}, t_point, &st);
        expect_agree(p, Ray{origin, r.dir, 1.0, 3.0}, t_point, &st);
        // the any mode, no outputs
        EXPECT_EQ(certified::intersect(p, r, Query{Mode::any, 0}).has_value(),
                  exact::intersect_exact(p, r, Query{Mode::any, 0}).has_value());
      }
    }
  EXPECT_GT(through_boundary, 1500) << "rays exactly through vertices and edges";
  EXPECT_GT(st.fallbacks, 1000) << "those cannot be decided by the filter";
}

TEST(PolygonCertified, EqualsExactNearlyParallelAndInThePlane) {
  test::Rng rng(503);
  for (const Outline& o : {l_shape(), comb(), star()})
    for (const Embedding* e : {&flat, &tilted, &steep}) {
      SCOPED_TRACE(o.name + " " + e->name);
      const Polygon p = embed(o, *e);
      for (int i = 0; i < 400; ++i) {
        const P2 from{rng.integer(-48, 48) / 8.0, rng.integer(-48, 48) / 8.0};
        const P2 dir{rng.integer(-16, 16) / 4.0, rng.integer(-16, 16) / 4.0};
        if (dir.first == 0 && dir.second == 0) continue;
        const Vec3d in_plane = dir.first * e->u + dir.second * e->v;
        // lying in the plane (exact falls back to the overlap rule)
        const Ray lying{e->at(from.first, from.second), in_plane, rng.integer(-4, 4) / 2.0};
        expect_agree(p, lying, t_point, nullptr);
        // nearly parallel: tilted out of the plane by 2^-k, origins just above it
        const int k = rng.integer(8, 60);
        const Vec3d tilt = std::ldexp(1.0, -k) * e->normal();
        const Vec3d above = e->at(from.first, from.second) + std::ldexp(1.0, -rng.integer(0, 40)) * e->normal();
        expect_agree(p, Ray{above, in_plane - tilt}, t_point, nullptr);
        expect_agree(p, Ray{e->at(from.first, from.second), in_plane + tilt, -1.0}, t_point, nullptr);
      }
    }
}

// Uniform rays: origins in a box, aimed at random points around the polygon.
std::vector<Ray> uniform_rays(const Embedding& e, test::Rng& rng, long n) {
  std::vector<Ray> rays;
  for (long i = 0; i < n; ++i) {
    const Vec3d o = e.at(rng.uniform(-6, 10), rng.uniform(-6, 10)) +
                    rng.uniform(-4, 4) * e.normal() + rng.in_box(-3, 3);
    const Vec3d target = e.at(rng.uniform(-5, 6), rng.uniform(-5, 6));
    rays.push_back({o, target - o});
  }
  return rays;
}

TEST(PolygonCertified, UniformRaysAgreeAndRarelyFallBack) {
  test::Rng rng(504);
  const Polygon p = embed(star(), steep);
  certified::Stats st;
  long hits = 0, n = 100000;
  const auto rays = uniform_rays(steep, rng, n);
  for (long i = 0; i < n; ++i) {
    if (i % 4 == 0) {
      expect_agree(p, rays[std::size_t(i)], t_point, &st);
    } else {
      hits += certified::intersect(p, rays[std::size_t(i)], t_point, &st).has_value();
    }
  }
  EXPECT_EQ(st.rays, n);
  EXPECT_GT(hits, n / 20) << "the set must contain hits";
  RecordProperty("fallbacks_per_1e5", std::to_string(st.fallbacks));
  EXPECT_LT(st.fallbacks, 100);
}

// ---------------------------------------------------------------------------------
// robust: the bound on t and on the point, checked in rationals
TEST(PolygonRobust, TAndPointWithinTheirBounds) {
  test::Rng rng(505);
  long both = 0, disagree = 0;
  for (const Outline& o : {l_shape(), comb(), star()})
    for (const Embedding* e : {&flat, &tilted, &steep}) {
      const Polygon p = embed(o, *e);
      for (const Ray& r : uniform_rays(*e, rng, 5000)) {
        const auto rb = robust::intersect(p, r, t_point);
        const auto ex = exact::intersect_exact(p, r, t_point);
        disagree += rb.has_value() != ex.has_value();
        if (!rb || !ex) continue;
        ++both;
        EXPECT_LE(abs(exact::to_rational(rb->t) - test::rational(ex->t)), exact::to_rational(rb->t_err)) << test::describe(r);
        for (int c = 0; c < 3; ++c) {
          const mpq_class pe = abs(exact::to_rational(rb->point[c]) -
                                   (exact::to_rational(r.origin[c]) + test::rational(ex->t) * exact::to_rational(r.dir[c])));
          EXPECT_LE(pe, exact::to_rational(rb->point_err)) << test::describe(r);
        }
      }
    }
  EXPECT_GT(both, 2000);
  EXPECT_EQ(disagree, 0) << "uniform rays are far from edges";
}

// ---------------------------------------------------------------------------------
// Two polygons sharing an edge: the L's edge (4,0)–(4,2) and a hexagon right of it, in
// one plane, and folded (the second polygon rotated about the shared edge).
struct Pair {
  Polygon a, b;
  Vec3d e0, e1;  // the shared edge
};

Pair shared_edge_pair(const Embedding& e, bool folded) {
  const Vec3d w{1, -1, 2};  // the fold adds (a − 4)·w: points with a = 4 stay
  auto at = [&](double a, double b) { return e.at(a, b) + (folded ? (a - 4) * w : Vec3d{0, 0, 0}); };
  std::vector<Vec3d> bv;
  for (auto [a, b] : std::vector<P2>{{4, 0}, {6, 0}, {7, 1}, {6, 3}, {5, 1.5}, {4, 2}}) bv.push_back(at(a, b));
  return {embed(l_shape(), e), make_polygon(bv), e.at(4, 0), e.at(4, 2)};
}

TEST(PolygonWatertight, RaysThroughASharedEdgeHitAtLeastOne) {
  test::Rng rng(506);
  for (bool folded : {false, true})
    for (const Embedding* e : {&flat, &tilted, &steep}) {
      SCOPED_TRACE(std::string(folded ? "folded " : "flat ") + e->name);
      const Pair pr = shared_edge_pair(*e, folded);
      long exact_hits = 0, n = 0, checked = 0;
      for (int i = 0; i < 4000; ++i, ++n) {
        const double s = rng.integer(1, 15) / 16.0;
        const Vec3d target = pr.e0 + s * (pr.e1 - pr.e0);  // exactly on the shared edge
        // half the rays exact (dyadic origin), half with a rounded direction
        const Vec3d origin = i % 2 ? target + Vec3d{rng.integer(-40, 40) / 8.0, rng.integer(-40, 40) / 8.0,
                                                    rng.integer(-40, 40) / 8.0}
                                   : target + rng.in_box(-5, 5);
        const Ray r{origin, target - origin};
        if (r.dir == Vec3d{0, 0, 0}) continue;
        const auto xa = exact::intersect_exact(pr.a, r, Query{}), xb = exact::intersect_exact(pr.b, r, Query{});
        const bool ex = xa || xb;
        // robust reports a ray lying in a polygon's plane as a miss
        const bool lying = (xa && xa->hit.degenerate) || (xb && xb->hit.degenerate);
        exact_hits += ex;
        const bool rb = robust::intersect(pr.a, r, Query{Mode::any, 0}).has_value() ||
                        robust::intersect(pr.b, r, Query{Mode::any, 0}).has_value();
        const bool ct = certified::intersect(pr.a, r, Query{}).has_value() ||
                        certified::intersect(pr.b, r, Query{}).has_value();
        EXPECT_EQ(ct, ex) << test::describe(r);
        // a ray through a fold crosses the surface when its origin lies on the same side of
        // both (consistently oriented) planes; else the edge is a silhouette, where a ray
        // grazes it and robust may round either way
        const double sa = dot(pr.a.normal, origin - target), sb = dot(pr.b.normal, origin - target);
        const bool crossing = sa * sb > 0 && std::abs(sa) > 1e-9 && std::abs(sb) > 1e-9;
        checked += crossing;
        if (ex && !lying && crossing) EXPECT_TRUE(rb) << "robust lost a ray through the shared edge: " << test::describe(r);
        if (i % 2 && !folded) EXPECT_TRUE(ex) << "an exact ray through the edge meets it";
      }
      EXPECT_GT(checked, n / 3);
      if (!folded) EXPECT_GT(exact_hits, n * 9 / 10);
      else EXPECT_GT(exact_hits, n / 2);
    }
}

// ---------------------------------------------------------------------------------
// bad input
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

template <class F>
void expect_error(F f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

TEST(PolygonBadInput, EachErrorNamesItsField) {
  using V = std::vector<Vec3d>;
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}}); }, {"polygon.vertices", "at least 3"});
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}, {1, nan, 0}, {0, 1, 0}}); },
               {"polygon.vertices[2]", "not finite"});
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, -inf}}, "scene.objects[3]"); },
               {"scene.objects[3].vertices[3]", "not finite"});
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}); },
               {"polygon.vertices", "collinear"});
  // collinear only in exact arithmetic (as for the triangle)
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {0x1p-30, 1 + 0x1p-52, 3}, {0x1p-29, 2 + 0x1p-51, 6}}); },
               {"collinear"});
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}); },
               {"polygon.vertices[2]", "zero-length"});
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}}); },
               {"polygon.vertices[0]", "zero-length"});  // the closing edge
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}, {1, 0, 0x1p-40}, {1, 1, 0}, {0, 1, 0}}); },
               {"polygon.vertices[2]", "zero-length", "projection"});
  // non-planar: lifting V2 by h tilts the Newell normal to (−h, −2h, 4), so V1 and V3
  // lie 2h/|n| from the plane through V0 and V2 lies on it; the first farthest is named
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {2, 0, 0}, {2, 1, 1e-3}, {0, 1, 0}}); },
               {"polygon.vertices[1]", "not planar"});
  EXPECT_NO_THROW((void)make_polygon(V{{0, 0, 0}, {2, 0, 0}, {2, 1, 1e-12}, {0, 1, 0}}));
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {2, 0, 0}, {2, 2, 1e-12}, {0, 2, 0}}, "polygon", 0.0); },
               {"not planar"});
  EXPECT_NO_THROW((void)make_polygon(V{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, "polygon", 0.0));
  EXPECT_NO_THROW((void)embed(star(), steep).vertices.size());
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "polygon", -1.0); },
               {"polygon.planarity_tolerance"});
  // self-intersecting: a bow tie, a vertex touching a non-adjacent edge, a fold back
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {4, 4, 0}, {4, 0, 0}, {0, 1, 0}}); },
               {"polygon.vertices", "edge 0 (vertices[0]–vertices[1])", "edge 2 (vertices[2]–vertices[3])",
                "self-intersecting"});
  // (vertex 4 lies on edge 0: both edges at vertex 4, edge 3 and edge 4, meet edge 0; the
  // sweep may name either)
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {3, 4, 0}, {2, 0, 0}, {0, 4, 0}}); },
               {"edge 0", "vertices[4]", "intersect in the projection", "self-intersecting"});
  expect_error([] { (void)make_polygon(V{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 0, 0}}); },
               {"overlap", "self-intersecting"});
  // touching only in exact arithmetic: vertex 4 on edge 0 of a tilted, exactly planar hexagon
  expect_error([] {
    const std::vector<P2> hex{{0, 0}, {4, 0}, {4, 4}, {3, 4}, {1.0 / 1024, 0}, {0, 4}};
    std::vector<Vec3d> v;
    for (auto [a, b] : hex) v.push_back(tilted.at(a, b));
    (void)make_polygon(v);
  }, {"edge 0", "vertices[4]", "intersect in the projection", "self-intersecting"});
}

// The sweep's verdict against the brute-force O(m²) test on small integer polygons, where
// a double orientation is exact: random vertex lists, most of them self-intersecting.
int orient_exact(P2 a, P2 b, P2 c) {
  const double d = (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
  return (d > 0) - (d < 0);
}
bool on_closed_segment(P2 a, P2 b, P2 p) {
  return orient_exact(a, b, p) == 0 && std::min(a.first, b.first) <= p.first && p.first <= std::max(a.first, b.first) &&
         std::min(a.second, b.second) <= p.second && p.second <= std::max(a.second, b.second);
}
bool closed_segments_meet(P2 a, P2 b, P2 c, P2 d) {
  const int o1 = orient_exact(a, b, c), o2 = orient_exact(a, b, d), o3 = orient_exact(c, d, a), o4 = orient_exact(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_closed_segment(a, b, c) || on_closed_segment(a, b, d) || on_closed_segment(c, d, a) ||
         on_closed_segment(c, d, b);
}
bool simple_by_brute_force(const std::vector<P2>& q) {
  const std::size_t m = q.size();
  for (std::size_t i = 0; i < m; ++i) {
    const P2 a = q[i], b = q[(i + 1) % m], c = q[(i + 2) % m];
    if (orient_exact(a, b, c) == 0 && (on_closed_segment(a, b, c) || on_closed_segment(b, c, a))) return false;
  }
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j)
      if (!(i == 0 && j == m - 1) && closed_segments_meet(q[i], q[(i + 1) % m], q[j], q[(j + 1) % m])) return false;
  return true;
}

TEST(PolygonBadInput, SweepAgreesWithBruteForceOnRandomIntegerPolygons) {
  test::Rng rng(20261217);
  int simple = 0, refused = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int m = rng.integer(3, 9);
    std::vector<P2> q;
    std::vector<Vec3d> v;
    for (int i = 0; i < m; ++i) {
      const double x = rng.integer(0, 6), y = rng.integer(0, 6);
      q.push_back({x, y});
      v.push_back({x, y, 0});
    }
    bool degenerate = false;  // repeated consecutive vertices or collinear: other errors
    for (int i = 0; i < m; ++i) degenerate = degenerate || q[std::size_t(i)] == q[std::size_t((i + 1) % m)];
    if (degenerate) continue;
    double area2 = 0;
    for (int i = 0; i < m; ++i)
      area2 += q[std::size_t(i)].first * q[std::size_t((i + 1) % m)].second -
               q[std::size_t((i + 1) % m)].first * q[std::size_t(i)].second;
    if (area2 == 0) continue;
    const bool want = simple_by_brute_force(q);
    bool got = true;
    try {
      (void)make_polygon(v);
    } catch (const InputError& e) {
      got = false;
      EXPECT_NE(std::string(e.what()).find("self-intersecting"), std::string::npos) << e.what();
    }
    EXPECT_EQ(got, want) << "trial " << trial;
    simple += want;
    refused += !want;
  }
  EXPECT_GT(simple, 100);  // both verdicts occur often enough to matter
  EXPECT_GT(refused, 1000);
}

// A 20,000-vertex outline loads (the O(m²) check took 74 s); the same outline with two
// vertices swapped is refused; a comb of 30,000 long edges stacked over one another is
// refused with a message saying why, not checked for minutes.
TEST(PolygonBadInput, LargePolygonsAreCheckedOrRefusedWithAReason) {
  const int m = 20000;
  std::vector<Vec3d> circle;
  for (int i = 0; i < m; ++i) {
    const double a = 2 * M_PI * i / m;
    circle.push_back({1000 * std::cos(a), 1000 * std::sin(a), 0});
  }
  EXPECT_EQ(make_polygon(circle).vertices.size(), std::size_t(m));
  std::swap(circle[100], circle[9000]);
  EXPECT_THROW((void)make_polygon(circle), InputError);
  std::vector<Vec3d> comb;
  for (int i = 0; i < 30000; ++i) comb.push_back({i % 2 == 0 ? 0.0 : 1000.0, double(i), 0});
  comb.push_back({-1, 30000, 0});
  comb.push_back({-1, -1, 0});
  expect_error([&] { (void)make_polygon(comb); }, {"polygon.vertices", "too many edges overlap", "split the polygon"});
}

}  // namespace
}  // namespace raycert

// Polygon: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
namespace raycert {
namespace {

template <class T>
class PolygonTiers : public ::testing::Test {};
TYPED_TEST_SUITE(PolygonTiers, test::FourTiers);

TYPED_TEST(PolygonTiers, KnownHitsAndMisses) {
  // the L-shape in z = 1 (non-convex: a ray's line meets its plane once)
  const Polygon s = make_polygon({{0, 0, 1}, {4, 0, 1}, {4, 1, 1}, {1, 1, 1}, {1, 3, 1}, {0, 3, 1}});
  std::vector<test::SurfacePoint> pts;
  for (const Vec3d p : {Vec3d{0.5, 2, 1}, Vec3d{3, 0.5, 1}, Vec3d{0.5, 0.5, 1}, Vec3d{0.75, 2.875, 1}})
    for (const double side : {1.0, -1.0}) pts.push_back({p, {0, 0, side}});
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{1, EventKind::cross}, 10017);
}

}  // namespace
}  // namespace raycert
