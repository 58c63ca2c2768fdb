#include "raycert/core/expansion.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <vector>

#include "../support/random.h"

namespace raycert {
namespace {

int mpq_sign_of_sum(const std::vector<double>& v) {
  mpq_class s = 0;
  for (double x : v) s += mpq_class(x);
  return sgn(s);
}

TEST(Expansion, SignOfSumMatchesRationalArithmetic) {
  test::Rng rng(7);
  for (int k = 0; k < 20000; ++k) {
    std::vector<double> v;
    const int n = rng.integer(1, 12);
    for (int i = 0; i < n; ++i) v.push_back(rng.log_uniform(-20, 20));
    // force cancellation: append the negated rounded sum, sometimes exactly cancelling terms
    double s = 0;
    for (double x : v) s += x;
    v.push_back(-s);
    if (k % 3 == 0) v.push_back(-v[0]), v.push_back(v[0]);
    ASSERT_EQ(exact_sign_of_sum(v.begin(), v.end()), mpq_sign_of_sum(v)) << "case " << k;
  }
}

TEST(Expansion, Det2IsExact) {
  // (1 + 2^-52)(1 − 2^-52) − 1 = −2^-104: double says 0
  const double a = 1 + 0x1p-52, b = 1 - 0x1p-52;
  EXPECT_EQ(a * b - 1.0, 0.0);
  EXPECT_EQ(exact_sign_det2(a, b, 1.0, 1.0), -1);
  EXPECT_EQ(exact_sign_det2(3.0, 5.0, 5.0, 3.0), 0);
}

}  // namespace
}  // namespace raycert
