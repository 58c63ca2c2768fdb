// The robust quadratic solver: every reported root lies within its bound of the exact
// root (checked exactly with quadratic-field numbers), the bound is not loose, and the
// count of roots is right wherever the bound decides it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../support/random.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/roots/quadratic.h"

namespace raycert {
namespace {

using exact::QuadNum;

// Is the exact root within [t − err, t + err]?
bool covers(const QuadNum& exact_root, double t, double err) {
  if (!std::isfinite(err)) return true;
  const mpq_class lo = mpq_class(t) - mpq_class(err), hi = mpq_class(t) + mpq_class(err);
  return exact::compare(exact_root, lo) >= 0 && exact::compare(exact_root, hi) <= 0;
}

struct Stats {
  long roots = 0;
  std::vector<double> bound_ulps, error_ulps;
};

// Solves with the given (double) coefficients and bounds; the truth is the equation with
// the exact coefficients tA, tB, tC.
void check(double A, double B, double C, double eA, double eB, double eC, const mpq_class& tA, const mpq_class& tB,
           const mpq_class& tC, Stats& st) {
  const auto r = roots::solve(A, B, C, eA, eB, eC);
  const auto ex = exact::solve_quadratic(tA, tB, tC);
  if (r.n == 0) {
    // a miss is only allowed when the exact equation may have no root near — we require
    // it to be decided correctly unless the bound said tangency was undecidable
    if (!r.near_tangent) EXPECT_TRUE(ex.t.empty() || !(std::abs(A) > eA)) << A << " " << B << " " << C;
    return;
  }
  if (r.near_tangent) {
    // one reported root: every exact root (0, 1 or 2 of them, all near) lies in the bound
    for (const auto& t : ex.t) EXPECT_TRUE(covers(t, r.t[0], r.err[0])) << A << " " << B << " " << C;
    return;
  }
  ASSERT_EQ(std::size_t(r.n), ex.t.size()) << A << " " << B << " " << C;
  for (int k = 0; k < r.n; ++k) {
    ASSERT_TRUE(covers(ex.t[std::size_t(k)], r.t[k], r.err[k]))
        << "root " << k << " " << std::hexfloat << A << " " << B << " " << C << " t " << r.t[k] << " err " << r.err[k];
    const double ulp = std::abs(std::nextafter(r.t[k], INFINITY) - r.t[k]);
    st.bound_ulps.push_back(r.err[k] / ulp);
    st.error_ulps.push_back(double(ulp_distance(r.t[k], exact::nearest_double(ex.t[std::size_t(k)]))));
    ++st.roots;
  }
}

double p99(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, std::size_t(0.99 * double(v.size())))];
}

TEST(RobustQuadratic, ExactCoefficientsBoundNeverExceededAndNotLoose) {
  test::Rng rng(71);
  Stats st;
  for (int i = 0; i < 50000; ++i) {
    const double A = rng.log_uniform(-3, 3), B = rng.log_uniform(-3, 3), C = rng.log_uniform(-3, 3);
    check(A, B, C, 0, 0, 0, A, B, C, st);
  }
  ASSERT_GT(st.roots, 10000);
  const double obs = p99(st.error_ulps), bnd = p99(st.bound_ulps);
  RecordProperty("p99_error_ulp", std::to_string(obs));
  RecordProperty("p99_bound_ulp", std::to_string(bnd));
  EXPECT_LE(bnd, std::max(8.0, 16 * obs)) << "the bound is loose";
}

TEST(RobustQuadratic, NearDoubleRootsAndTangency) {
  test::Rng rng(72);
  Stats st;
  long tangent = 0;
  for (int i = 0; i < 20000; ++i) {
    // B² ≈ A·C: A = a², C = c², B = a·c, then B moved by k ulp (k = 0: exactly tangent when exact)
    const double a = rng.integer(1, 1 << 20), c = rng.integer(1, 1 << 20) * (rng.integer(0, 1) ? 1 : -1);
    double A = a * a, C = c * c, B = -a * c;  // exact in doubles (< 2^53)
    const int k = rng.integer(-3, 3);
    for (int j = 0; j < std::abs(k); ++j) B = std::nextafter(B, k > 0 ? INFINITY : -INFINITY);
    const auto r = roots::solve(A, B, C);
    tangent += r.near_tangent;
    check(A, B, C, 0, 0, 0, A, B, C, st);
    if (k == 0) {
      ASSERT_EQ(r.n, 1);
      EXPECT_EQ(r.t[0], c / a == std::round(c / a) ? c / a : r.t[0]);
    }
  }
  EXPECT_GT(tangent, 1000) << "the set reaches tangency";
}

TEST(RobustQuadratic, CoefficientErrorsAreCarried) {
  test::Rng rng(73);
  Stats st;
  for (int i = 0; i < 20000; ++i) {
    // the true equation has coefficients tA, tB, tC; the solver sees them rounded after
    // a relative perturbation of up to 2^-40 and is told so
    const double A = rng.log_uniform(-2, 2), B = rng.log_uniform(-2, 2), C = rng.log_uniform(-2, 2);
    const double eps = 0x1p-40;
    const double pA = A * (1 + eps * rng.uniform(-1, 1)), pB = B * (1 + eps * rng.uniform(-1, 1)),
                 pC = C * (1 + eps * rng.uniform(-1, 1));
    check(pA, pB, pC, 2 * eps * std::abs(A), 2 * eps * std::abs(B), 2 * eps * std::abs(C), A, B, C, st);
  }
  EXPECT_GT(st.roots, 5000);
}

TEST(RobustQuadratic, ScalingKeepsTheBoundFromOverflowToUnderflow) {
  test::Rng rng(74);
  Stats st;
  for (int i = 0; i < 5000; ++i) {
    const double s = std::pow(10.0, rng.uniform(-300, 300));  // a common scale
    const double A = s * rng.log_uniform(-3, 3), B = s * rng.log_uniform(-3, 3), C = s * rng.log_uniform(-3, 3);
    if (!std::isfinite(A) || !std::isfinite(B) || !std::isfinite(C)) continue;
    check(A, B, C, 0, 0, 0, A, B, C, st);
  }
  EXPECT_GT(st.roots, 2000);
}

TEST(RobustQuadratic, LinearAndDegenerate) {
  const auto lin = roots::solve(0, 2, -8);  // 4t − 8 = 0
  ASSERT_EQ(lin.n, 1);
  EXPECT_TRUE(lin.linear);
  EXPECT_EQ(lin.t[0], 2);
  EXPECT_EQ(roots::solve(0, 0, 1).n, 0);
  EXPECT_EQ(roots::solve(1, 0, 1).n, 0) << "t² + 1 = 0";
  const auto two = roots::solve(1, 0, -4);
  ASSERT_EQ(two.n, 2);
  EXPECT_EQ(two.t[0], -2);
  EXPECT_EQ(two.t[1], 2);
  // huge and tiny coefficients: no overflow in B² thanks to the scaling of the inputs here
  const auto big = roots::solve(1e-300, 1e-300, -1e-300);
  ASSERT_EQ(big.n, 2);
  EXPECT_NEAR(big.t[1], std::sqrt(2.0) - 1, 1e-15);
}

}  // namespace
}  // namespace raycert
