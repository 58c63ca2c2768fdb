// Parallel planes, convex polyhedra and boxes: certified against exact, bit for bit, on
// rays built to pass exactly through vertices and edges, rays nearly parallel to faces,
// origins inside, on the boundary and outside; robust within its bound; bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "../support/compare.h"
#include "../support/exact_value.h"
#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"
#include "raycert/exact/exact.h"

namespace raycert {
namespace {

using test::same_bits;
using test::same_hit;

const Query all_outputs{Mode::first, out::t | out::point};

// ---------------------------------------------------------------------------------
// An exactly representable convex polyhedron: the cube [−2,2]³ cut by the octahedron
// |x|+|y|+|z| ≤ 5 (14 faces, vertices like (2, 2, 1)), mapped by X' = A·X + b with a
// random integer A (det ≠ 0) and integer b. The half-spaces map exactly:
// n' = sgn(det)·adj(A)ᵀ n, d' = sgn(det)·det·d − n'·b, all small integers.
struct Solid {
  ConvexPolyhedron poly;
  std::array<std::array<double, 3>, 3> a;
  Vec3d b;
  // points of the half-integer grid in the base solid, mapped; with the number of faces
  // they lie on and the rank of those faces' normals (3: vertex, 2: edge, 1: face)
  struct Point {
    Vec3d x;
    int rank;
  };
  std::vector<Point> boundary;
  Vec3d map(const Vec3d& p) const {
    Vec3d r;
    for (int i = 0; i < 3; ++i) r[i] = a[i][0] * p.x + a[i][1] * p.y + a[i][2] * p.z + b[i];
    return r;
  }
};

int rank_of(const std::vector<Vec3d>& ns) {
  if (ns.empty()) return 0;
  bool two = false;
  for (std::size_t i = 0; i < ns.size(); ++i)
    for (std::size_t j = i + 1; j < ns.size(); ++j) {
      const Vec3d c = cross(ns[i], ns[j]);
      if (c.x == 0 && c.y == 0 && c.z == 0) continue;
      two = true;
      for (std::size_t k = 0; k < ns.size(); ++k)
        if (dot(c, ns[k]) != 0) return 3;
    }
  return two ? 2 : 1;
}

Solid make_solid(test::Rng& rng) {
  std::vector<HalfSpace> base;
  for (int i = 0; i < 3; ++i)
    for (int s : {1, -1}) {
      Vec3d n{0, 0, 0};
      n[i] = s;
      base.push_back({n, -2});
    }
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1}) base.push_back({{double(sx), double(sy), double(sz)}, -5});
  Solid s;
  double det = 0;
  do {
    for (auto& row : s.a)
      for (double& v : row) v = rng.integer(-2, 2);
    const auto& m = s.a;
    det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  } while (det == 0);
  s.b = {double(rng.integer(-5, 5)), double(rng.integer(-5, 5)), double(rng.integer(-5, 5))};
  const auto& m = s.a;
  // adj(A)ᵀ = cofactor matrix C: C[i][j] = cofactor of m[i][j]
  double c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[i][j] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];
    }
  const double sg = det > 0 ? 1 : -1;
  std::vector<HalfSpace> planes;
  for (const HalfSpace& h : base) {
    // n' = sg·adj(A)ᵀ n = sg·C n
    Vec3d n;
    for (int i = 0; i < 3; ++i) n[i] = sg * (c[i][0] * h.n.x + c[i][1] * h.n.y + c[i][2] * h.n.z);
    planes.push_back({n, sg * det * h.d - dot(n, s.b)});
  }
  s.poly = make_convex_polyhedron(planes);
  for (int ix = -4; ix <= 4; ++ix)
    for (int iy = -4; iy <= 4; ++iy)
      for (int iz = -4; iz <= 4; ++iz) {
        const Vec3d p{ix * 0.5, iy * 0.5, iz * 0.5};
        std::vector<Vec3d> tight;
        bool inside = true;
        for (const HalfSpace& h : base) {
          const double v = dot(h.n, p) + h.d;
          if (v > 0) inside = false;
          if (v == 0) tight.push_back(h.n);
        }
        if (inside && !tight.empty()) s.boundary.push_back({s.map(p), rank_of(tight)});
      }
  return s;
}

// A dyadic point strictly inside the base solid, mapped.
Vec3d interior_point(const Solid& s, test::Rng& rng) {
  const Vec3d p{rng.integer(-90, 90) / 64.0, rng.integer(-90, 90) / 64.0, rng.integer(-90, 90) / 64.0};
  return s.map(p);
}

const Solid::Point& boundary_point(const Solid& s, test::Rng& rng, int want_rank) {
  for (;;) {
    const auto& p = s.boundary[std::size_t(rng.integer(0, int(s.boundary.size()) - 1))];
    if (want_rank == 0 || p.rank == want_rank) return p;
  }
}

void expect_same(const ConvexPolyhedron& poly, const Ray& r, Query q, certified::Stats* st) {
  long pc = -2, pe = -3;
  const auto c = certified::intersect(poly, r, q, st, &pc);
  const auto e = exact::intersect_exact(poly, r, q, &pe);
  ASSERT_TRUE(same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, q.outputs)) << test::describe(r);
  if (e) EXPECT_EQ(pc, pe) << "face " << test::describe(r);
  // mode all: the same events, in the same order, and the same inside flag
  const Crossings xc = certified::crossings(poly, r, q, st), xe = exact::crossings(poly, r, q);
  EXPECT_EQ(xc.inside_at_tmin, xe.inside_at_tmin) << test::describe(r);
  ASSERT_EQ(xc.events.size(), xe.events.size()) << test::describe(r);
  for (std::size_t i = 0; i < xc.events.size(); ++i) {
    EXPECT_TRUE(same_hit(xc.events[i].hit, xe.events[i].hit, q.outputs)) << test::describe(r);
    EXPECT_EQ(xc.events[i].kind, xe.events[i].kind) << test::describe(r);
    EXPECT_EQ(xc.events[i].prim, xe.events[i].prim) << test::describe(r);
  }
}

TEST(ConvexPolyhedron, FromInsideEveryRayLeavesExactlyThroughItsTarget) {
  test::Rng rng(31);
  certified::Stats st;
  long on_edges = 0, n = 0;
  for (int solid = 0; solid < 20; ++solid) {
    const Solid s = make_solid(rng);
    for (int i = 0; i < 1500; ++i, ++n) {
      const Vec3d o = interior_point(s, rng);
      const auto& target = boundary_point(s, rng, 1 + i % 3);  // a third each: face, edge, vertex
      on_edges += target.rank >= 2;
      const Ray r{o, target.x - o};  // exact: small dyadics
      long prim = -1;
      const auto h = certified::intersect(s.poly, r, all_outputs, &st, &prim);
      ASSERT_TRUE(h) << test::describe(r);
      EXPECT_EQ(h->t, 1.0) << test::describe(r);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(h->point[k], target.x[k]);
      // the face it reports contains the target, exactly
      const HalfSpace& f = s.poly.planes[std::size_t(prim)];
      EXPECT_EQ(dot(f.n, target.x) + f.d, 0.0);
      if (i % 10 == 0) expect_same(s.poly, r, all_outputs, &st);
    }
  }
  EXPECT_GE(on_edges * 10, n) << "at least 10% of the rays go exactly through an edge or a vertex";
  RecordProperty("rays", std::to_string(st.rays));
  RecordProperty("fallbacks", std::to_string(st.fallbacks));
}

TEST(ConvexPolyhedron, CertifiedEqualsExactOutsideOnTheBoundaryAndNearlyParallel) {
  test::Rng rng(32);
  certified::Stats st;
  for (int solid = 0; solid < 10; ++solid) {
    const Solid s = make_solid(rng);
    for (int i = 0; i < 300; ++i) {
      const auto& t = boundary_point(s, rng, 0);
      // from outside, aimed exactly at a boundary point (it may enter elsewhere first)
      const Vec3d away{rng.integer(-64, 64) / 4.0, rng.integer(-64, 64) / 4.0, rng.integer(-64, 64) / 4.0};
      expect_same(s.poly, Ray{t.x + away, -away}, all_outputs, &st);
      // from a boundary point, any direction (tmin = 0 is on the boundary)
      expect_same(s.poly, Ray{t.x, away}, all_outputs, &st);
      // along the line through two boundary points: often inside a face or along an edge
      const auto& u = boundary_point(s, rng, 0);
      if (!(u.x == t.x)) expect_same(s.poly, Ray{t.x - (u.x - t.x), u.x - t.x}, all_outputs, &st);
      // nearly parallel to that line: tilted by 2^-k
      const int k = rng.integer(10, 50);
      const Vec3d tilt{std::ldexp(1.0, -k) * rng.integer(-1, 1), std::ldexp(1.0, -k) * rng.integer(-1, 1),
                       std::ldexp(1.0, -k)};
      if (!(u.x == t.x)) expect_same(s.poly, Ray{t.x - (u.x - t.x), u.x - t.x + tilt}, all_outputs, &st);
      // bounded rays ending or starting exactly on the boundary
      Ray seg{t.x + away, -away, 0.5, 1.0};
      expect_same(s.poly, seg, all_outputs, &st);
      seg.tmin = 1.0;
      seg.tmax = 2.0;
      expect_same(s.poly, seg, all_outputs, &st);
    }
  }
  // the any mode agrees too (no outputs: the filter decides from the classification alone)
  test::Rng rng2(33);
  const Solid s = make_solid(rng2);
  for (int i = 0; i < 2000; ++i) {
    const Vec3d o{rng2.uniform(-20, 20), rng2.uniform(-20, 20), rng2.uniform(-20, 20)};
    const Ray r{o, boundary_point(s, rng2, 0).x - o};
    EXPECT_EQ(certified::intersect(s.poly, r, Query{Mode::any, 0}).has_value(),
              exact::intersect_exact(s.poly, r, Query{Mode::any, 0}).has_value());
  }
}

TEST(ConvexPolyhedron, CertifiedRarelyFallsBackOnOrdinaryRays) {
  test::Rng rng(34);
  certified::Stats st;
  const Solid s = make_solid(rng);
  long n = 0;
  for (int i = 0; i < 20000; ++i, ++n) {
    const Vec3d o{rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30)};
    const Vec3d target = interior_point(s, rng) + Vec3d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const Ray r{o, target - o};
    (void)certified::intersect(s.poly, r, all_outputs, &st);
    if (i % 20 == 0) expect_same(s.poly, r, all_outputs, nullptr);
  }
  EXPECT_EQ(st.rays, n);
  EXPECT_LT(st.fallbacks, n / 1000) << "fallbacks on ordinary rays";
  RecordProperty("fallbacks", std::to_string(st.fallbacks));
}

TEST(ConvexPolyhedron, RobustTWithinItsBound) {
  test::Rng rng(35);
  const Solid s = make_solid(rng);
  long both = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3d o{rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30)};
    const Ray r{o, interior_point(s, rng) - o + Vec3d{rng.uniform(-3, 3), 0, 0}};
    const auto rb = robust::intersect(s.poly, r, Query{});
    const auto ex = exact::intersect_exact(s.poly, r, Query{});
    if (!rb || !ex) continue;
    ++both;
    const mpq_class err = abs(mpq_class(rb->t) - test::rational(ex->t));
    EXPECT_LE(err, mpq_class(rb->t_err)) << test::describe(r);
  }
  EXPECT_GT(both, 1000);
}

TEST(Box, AllTiersOnRaysThroughCornersAndEdges) {
  const Box b = make_box({-1, -0.5, 2}, {3, 0.25, 6});
  test::Rng rng(36);
  certified::Stats st;
  const auto fb = fast::prepare<double>(b);
  long fast_agree = 0, n = 0;
  for (int i = 0; i < 20000; ++i, ++n) {
    // a target on the box's boundary, on a corner, an edge or a face
    Vec3d t;
    const int fixed = 1 + i % 3;
    for (int k = 0; k < 3; ++k) {
      const double lo = b.min[k], hi = b.max[k];
      t[k] = k < fixed ? (rng.integer(0, 1) ? hi : lo) : lo + (hi - lo) * rng.integer(1, 7) / 8.0;
    }
    const Vec3d away{rng.integer(-40, 40) / 8.0, rng.integer(-40, 40) / 8.0, rng.integer(-40, 40) / 8.0};
    const Ray r{t + away, -away};
    long pc = -2, pe = -3;
    const auto c = certified::intersect(b, r, all_outputs, &st, &pc);
    const auto e = exact::intersect_exact(b, r, all_outputs, &pe);
    ASSERT_TRUE(same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, all_outputs.outputs)) << test::describe(r);
    if (e) EXPECT_EQ(pc, pe);
    // the exact answer always hits: the ray reaches its boundary target at t = 1
    ASSERT_TRUE(e);
    EXPECT_LE(test::rational(e->t), 1);
    const auto f = fast::intersect(fb, r, Query{});
    fast_agree += f && same_bits(f->t, e->hit.t);
  }
  RecordProperty("fast_agree", std::to_string(fast_agree));
  EXPECT_GT(fast_agree, n / 2) << "the slab test is exact on most of these dyadic rays";
}

// A ray lying in a face's plane: the first point of the overlap, flagged degenerate, in
// every tier (dyadic data and power-of-two directions keep fast and robust exact here).
TEST(Box, RaysLyingInAFaceHitAtTheFirstPointOfTheOverlap) {
  const Box b = make_box({-1, 0, -0.75}, {1, 0.5, 1});
  const auto fb = fast::prepare<double>(b);
  test::Rng rng(38);
  for (int i = 0; i < 2000; ++i) {
    // in the plane y = 0.5 (or y = 0), from inside the face or from outside it
    const double y = i % 2 ? 0.5 : 0.0;
    const Vec3d o{rng.integer(-12, 12) / 8.0, y, rng.integer(-12, 12) / 8.0};
    // powers of two (or 0), so that fast's reciprocals are exact too
    const double pw[] = {-1, -0.5, -0.25, 0, 0.25, 0.5, 1};
    const Vec3d d{pw[rng.integer(0, 6)], 0.0, pw[rng.integer(0, 6)]};
    if (d.x == 0 && d.z == 0) continue;
    const Ray r{o, d};
    long pe = -1;
    const auto e = exact::intersect_exact(b, r, Query{}, &pe);
    const auto f = fast::intersect(fb, r, Query{});
    const auto rb = robust::intersect(b, r, Query{});
    const auto c = certified::intersect(b, r, Query{});
    ASSERT_EQ(f.has_value(), e.has_value()) << test::describe(r);
    ASSERT_EQ(rb.has_value(), e.has_value()) << test::describe(r);
    ASSERT_TRUE(same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, out::t)) << test::describe(r);
    if (!e) continue;
    EXPECT_TRUE(e->hit.degenerate);
    EXPECT_EQ(f->t, e->hit.t) << test::describe(r);
    EXPECT_TRUE(f->degenerate);
    EXPECT_EQ(rb->t, e->hit.t) << test::describe(r);
    EXPECT_TRUE(rb->degenerate);
  }
}

TEST(ParallelPlanes, CertifiedEqualsExactIncludingTiesAndNearlyParallelRays) {
  test::Rng rng(37);
  certified::Stats st;
  for (int i = 0; i < 5000; ++i) {
    const Vec3d n{double(rng.integer(-3, 3)), double(rng.integer(-3, 3)), double(rng.integer(1, 3))};
    std::vector<double> d;
    for (int k = 0; k < 5; ++k) d.push_back(rng.integer(-8, 8) / 2.0);  // repeats: ties between planes
    const ParallelPlanes pp = make_parallel_planes(n, d);
    const Vec3d o{rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    Vec3d dir = rng.direction();
    if (i % 3 == 0) dir = cross(n, dir) + std::ldexp(1.0, -rng.integer(5, 60)) * n;  // nearly parallel
    const Ray r{o, dir};
    long pc = -2, pe = -3;
    const auto c = certified::intersect(pp, r, all_outputs, &st, &pc);
    const auto e = exact::intersect_exact(pp, r, all_outputs, &pe);
    ASSERT_TRUE(same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, all_outputs.outputs)) << test::describe(r);
    if (e) EXPECT_EQ(pc, pe) << "the lowest of the tied planes";
    const Crossings xc = certified::crossings(pp, r, all_outputs, &st), xe = exact::crossings(pp, r, all_outputs);
    ASSERT_EQ(xc.events.size(), xe.events.size());
    for (std::size_t k = 0; k < xc.events.size(); ++k) {
      EXPECT_TRUE(same_hit(xc.events[k].hit, xe.events[k].hit, all_outputs.outputs));
      EXPECT_EQ(xc.events[k].prim, xe.events[k].prim);
    }
  }
}

TEST(ParallelPlanes, ARayInOnePlaneHitsItDegenerately) {
  const ParallelPlanes pp = make_parallel_planes({0, 0, 1}, {-1, 2});
  const Ray in_plane{{0, 0, 1}, {1, 2, 0}};
  long p = -1;
  const auto e = exact::intersect_exact(pp, in_plane, Query{}, &p);
  ASSERT_TRUE(e);
  EXPECT_TRUE(e->hit.degenerate);
  EXPECT_EQ(p, 0);
  const auto c = certified::intersect(pp, in_plane, Query{});
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->degenerate);
  EXPECT_FALSE(certified::intersect(pp, Ray{{0, 0, 0.5}, {1, 2, 0}}, Query{}));
}

TEST(PolyhedralBadInput, ClearErrors) {
  const double nan = std::nan("");
  EXPECT_THROW((void)make_parallel_planes({0, 0, 0}, {1}), InputError);
  EXPECT_THROW((void)make_parallel_planes({0, 0, 1}, {}), InputError);
  EXPECT_THROW((void)make_parallel_planes({0, 0, 1}, {nan}), InputError);
  EXPECT_THROW((void)make_convex_polyhedron({}), InputError);
  EXPECT_THROW((void)make_convex_polyhedron({{{0, 0, 0}, -1}}), InputError);
  EXPECT_THROW((void)make_convex_polyhedron({{{1, 0, INFINITY}, -1}}), InputError);
  EXPECT_THROW((void)make_box({0, 0, 0}, {1, -1, 1}), InputError);
  EXPECT_THROW((void)make_box({0, nan, 0}, {1, 1, 1}), InputError);
  // x ≤ 0 and x ≥ 1: no common point, decided exactly
  const ConvexPolyhedron empty = make_convex_polyhedron({{{1, 0, 0}, 0}, {{-1, 0, 0}, 1}});
  try {
    exact::check_nonempty(empty, "objects[3]");
    ADD_FAILURE() << "an empty polyhedron was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objects[3]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  // x ≤ 0 and x ≥ 0 meet in a plane: not empty (a closed, flat solid)
  EXPECT_NO_THROW(exact::check_nonempty(make_convex_polyhedron({{{1, 0, 0}, 0}, {{-1, 0, 0}, 0}})));
  // 1e-300 apart is still non-empty; a gap of one ulp is empty
  EXPECT_NO_THROW(exact::check_nonempty(make_convex_polyhedron({{{1, 0, 0}, -1e-300}, {{-1, 0, 0}, 0}})));
  EXPECT_THROW(exact::check_nonempty(make_convex_polyhedron({{{1, 0, 0}, -1}, {{-1, 0, 0}, std::nextafter(1.0, 2.0)}})),
               InputError);
}

}  // namespace
}  // namespace raycert
