// certified against exact, bit for bit, on ordinary and hard rays; its fallback rate.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

#include "../support/compare.h"
#include "../support/exact_value.h"
#include "raycert/core/ulp.h"
#include "tier_cases.h"

namespace raycert {
namespace {

const Query t_only{Mode::first, out::t};
const Query with_outputs{Mode::first, out::t | out::point | out::uv};

// Compares certified with exact on every case; returns the certified stats.
certified::Stats agree(const std::vector<sets::Case>& cases, Query q) {
  certified::Stats st;
  for (const auto& c : cases) {
    const auto cert = test::run_certified(c, q, &st);
    const auto ex = test::run_exact(c, q);
    EXPECT_TRUE(test::same_hit(cert, ex ? std::optional<Hit>(ex->hit) : std::nullopt, q.outputs))
        << test::describe(c.ray);
  }
  return st;
}

class Certified : public ::testing::TestWithParam<sets::Kind> {};

TEST_P(Certified, AgreesWithExactOnUniformRaysAndRarelyFallsBack) {
  const long n = GetParam() == sets::Kind::triangle ? 100000 : 30000;
  const auto cases = sets::uniform(GetParam(), 201, n);
  const certified::Stats st = agree(cases, t_only);
  EXPECT_EQ(st.rays, n);
  // the fixed seeded set of 10^5 rays falls back fewer than 100 times
  certified::Stats big;
  for (const auto& c : n == 100000 ? cases : sets::uniform(GetParam(), 201, 100000))
    (void)test::run_certified(c, t_only, &big);
  RecordProperty("fallbacks_per_1e5", std::to_string(big.fallbacks));
  EXPECT_LT(big.fallbacks, 100);
}

TEST_P(Certified, AgreesWithExactOnHardRays) {
  for (const auto& set : sets::hard_sets()) {
    SCOPED_TRACE(set.name);
    (void)agree(set.make(GetParam(), 202, 10000), with_outputs);
  }
}

TEST_P(Certified, CorrectsRobustWhereRobustIsNotNearest) {
  long corrected = 0;
  for (const auto& c : sets::uniform(GetParam(), 203, 20000)) {
    const auto rob = test::run_robust(c, t_only);
    const auto ex = test::run_exact(c, t_only);
    if (!rob || !ex || test::same_bits(rob->t, ex->hit.t)) continue;
    ++corrected;
    const auto cert = test::run_certified(c, t_only, nullptr);
    ASSERT_TRUE(cert) << test::describe(c.ray);
    EXPECT_TRUE(test::same_bits(cert->t, ex->hit.t)) << test::describe(c.ray);
  }
  EXPECT_GT(corrected, 100) << "the set must contain rays where robust's t is not the nearest double";
}

TEST_P(Certified, MidpointTiesGoToEven) {
  long odd = 0;
  for (const auto& c : sets::midpoint(GetParam(), 204, 2000)) {
    const auto cert = test::run_certified(c, t_only, nullptr);
    const auto ex = test::run_exact(c, t_only);
    ASSERT_TRUE(cert && ex);
    EXPECT_TRUE(test::same_bits(cert->t, ex->hit.t));
    // the exact t is a midpoint (by construction); the answer has an even significand
    const double lo = std::nextafter(cert->t, -INFINITY), hi = std::nextafter(cert->t, INFINITY);
    const mpq_class t = test::rational(ex->t), r = exact::to_rational(cert->t);
    EXPECT_TRUE(t == (r + exact::to_rational(lo)) / 2 || t == (r + exact::to_rational(hi)) / 2);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(cert->t) & 1, 0u);
    // half the time the lower neighbour is odd: ties really go up as well as down
    odd += (std::bit_cast<std::uint64_t>(lo) & 1) && exact::to_rational(lo) < t;
  }
  EXPECT_GT(odd, 200);
}

INSTANTIATE_TEST_SUITE_P(Planar, Certified,
                         ::testing::Values(sets::Kind::plane, sets::Kind::parallelogram, sets::Kind::triangle),
                         [](const auto& info) { return std::string(sets::kind_name(info.param)); });

// Rays from inside a closed convex surface through its vertices and edges, exactly:
// every ray hits, every hit is at the exact exit t = 1, and each agrees with exact.
TEST(CertifiedSurface, RaysThroughEdgesAndVerticesOfClosedSurface) {
  const int cells = 4;
  const auto tris = sets::cube_surface(cells);
  const auto rays = sets::rays_from_inside(cells, 205, 100000);
  certified::Stats st;
  long on_boundary = 0, miss_checked = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    int hits = 0;
    bool boundary = false;
    for (const Triangle& t : tris) {
      const auto cert = certified::intersect(t, r, t_only, &st);
      // misses are checked against exact on a subsample (every ray is checked on its hits)
      if (!cert && i % 100 != 0) continue;
      const auto ex = exact::intersect_exact(t, r, t_only);
      if (!cert) {
        ++miss_checked;
        ASSERT_FALSE(ex) << test::describe(r);
        continue;
      }
      ASSERT_TRUE(ex) << test::describe(r);
      ASSERT_TRUE(test::same_bits(cert->t, ex->hit.t)) << test::describe(r);
      ASSERT_EQ(test::rational(ex->t), 1) << test::describe(r);
      boundary = boundary || ex->hit.boundary;
      ++hits;
    }
    ASSERT_GE(hits, 1) << "ray escaped: " << test::describe(r);
    on_boundary += boundary;
  }
  RecordProperty("exactly_on_edge_or_vertex", std::to_string(on_boundary));
  EXPECT_GE(on_boundary, long(rays.size()) / 10) << "at least 10% pass exactly through an edge or vertex";
  EXPECT_GT(miss_checked, 100000);
  // integer vertices and dyadic rays keep every double-double quantity exact, so the
  // filter decides even the rays exactly through edges (exact zeros stay exact)
  RecordProperty("fallbacks", std::to_string(st.fallbacks));
}

// decide_rounding finds r's neighbours by its bits: checked against std::nextafter at
// zeros, subnormals, powers of two (whose gap below is half the gap above), negatives and
// the largest double, with the exact value just inside and just outside each half gap.
TEST(DecideRounding, NeighboursByTheBitsAreNextafters) {
  const double big = std::numeric_limits<double>::max();
  for (double r : {0.0, -0.0, 0x1p-1074, -0x1p-1074, 0x1p-1022, 1.0, -1.0, 0x1.8p3, -0x1p-1000, 0x1.fffffffffffffp1, big, -big}) {
    const double up = std::nextafter(r, INFINITY) - r, down = r - std::nextafter(r, -INFINITY);
    double out = 7;
    EXPECT_TRUE(certified::decide_rounding(Bounded{{r, 0}, 0}, out) || !std::isfinite(up) || !std::isfinite(down)) << r;
    for (double f : {0.49, 0.51}) {
      const bool finite = std::isfinite(up) && std::isfinite(down);
      // above r by f of the gap up; below by f of the gap down (both exact in double-double)
      if (std::isfinite(up) && up / 2 > 0x1p-1074) {
        const bool decided = certified::decide_rounding(Bounded{{r, up * f}, 0}, out);
        EXPECT_EQ(decided, finite && f < 0.5) << std::hexfloat << r << " + " << f << " ulp";
        if (decided) EXPECT_EQ(std::bit_cast<std::uint64_t>(out), std::bit_cast<std::uint64_t>(r));
      }
      if (std::isfinite(down) && down / 2 > 0x1p-1074) {
        const bool decided = certified::decide_rounding(Bounded{{r, -down * f}, 0}, out);
        EXPECT_EQ(decided, finite && f < 0.5) << std::hexfloat << r << " - " << f << " ulp";
      }
    }
  }
}

}  // namespace
}  // namespace raycert
