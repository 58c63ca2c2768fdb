// The robust tier's bound on t (derivation in src/raycert/intersect/planar.cpp and
// docs/guarantees.md) is never exceeded, and it is not loose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../support/compare.h"
#include "../support/exact_value.h"
#include "raycert/core/ulp.h"
#include "tier_cases.h"

namespace raycert {
namespace {

double ulp_of(double t) { return std::nextafter(std::abs(t), INFINITY) - std::abs(t); }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

struct BoundCheck {
  long both_hit = 0;
  std::vector<double> observed_ulps, bound_ulps;
};

// For every ray both robust and exact hit: |t_robust − t_exact| ≤ t_err, checked in rationals.
BoundCheck check_bound(const std::vector<sets::Case>& cases) {
  BoundCheck bc;
  const Query q{Mode::first, out::t | out::point};
  for (const auto& c : cases) {
    const auto r = test::run_robust(c, q);
    const auto e = test::run_exact(c, q);
    if (!r || !e) continue;
    ++bc.both_hit;
    const mpq_class err = abs(exact::to_rational(r->t) - test::rational(e->t));
    EXPECT_LE(err, exact::to_rational(r->t_err)) << test::describe(c.ray);
    for (int i = 0; i < 3; ++i) {
      const mpq_class pe = abs(exact::to_rational(r->point[i]) -
                               (exact::to_rational(c.ray.origin[i]) + test::rational(e->t) * exact::to_rational(c.ray.dir[i])));
      EXPECT_LE(pe, exact::to_rational(r->point_err)) << "point[" << i << "] " << test::describe(c.ray);
    }
    bc.observed_ulps.push_back(double(ulp_distance(r->t, e->hit.t)));
    bc.bound_ulps.push_back(r->t_err / ulp_of(e->hit.t));
  }
  return bc;
}

class RobustBound : public ::testing::TestWithParam<sets::Kind> {};

TEST_P(RobustBound, NeverExceededAndNotLooseOnUniformRays) {
  const BoundCheck bc = check_bound(sets::uniform(GetParam(), 101, 20000));
  ASSERT_GT(bc.both_hit, 5000);
  const double p99_obs = percentile(bc.observed_ulps, 0.99), p99_bound = percentile(bc.bound_ulps, 0.99);
  RecordProperty("p99_observed_ulps", std::to_string(p99_obs));
  RecordProperty("p99_bound_ulps", std::to_string(p99_bound));
  EXPECT_LE(p99_bound, std::max(8.0, 16 * p99_obs)) << "observed p99 " << p99_obs << " ulp";
}

TEST_P(RobustBound, NeverExceededOnHardRays) {
  for (const auto& set : sets::hard_sets()) {
    SCOPED_TRACE(set.name);
    const BoundCheck bc = check_bound(set.make(GetParam(), 102, 5000));
    EXPECT_GT(bc.both_hit, 100);
  }
}

INSTANTIATE_TEST_SUITE_P(Planar, RobustBound,
                         ::testing::Values(sets::Kind::plane, sets::Kind::parallelogram, sets::Kind::triangle),
                         [](const auto& info) { return std::string(sets::kind_name(info.param)); });

// Watertight: a ray through a shared edge of a closed surface is never lost.
TEST(Robust, WatertightOnClosedSurface) {
  const auto tris = sets::cube_surface(4);
  long lost = 0;
  for (const Ray& r : sets::rays_from_inside(4, 103, 20000)) {
    bool hit = false;
    for (const Triangle& t : tris) hit = hit || robust::intersect(t, r, Query{Mode::any, 0}).has_value();
    lost += !hit;
  }
  EXPECT_EQ(lost, 0);
}

}  // namespace
}  // namespace raycert
