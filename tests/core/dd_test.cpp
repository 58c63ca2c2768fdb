#include "raycert/core/dd.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>

#include "../support/random.h"

namespace raycert {
namespace {

mpq_class q(double x) { return mpq_class(x); }
mpq_class q(DD x) { return q(x.hi) + q(x.lo); }
mpq_class qabs(const mpq_class& x) { return abs(x); }

TEST(ErrorFreeTransforms, TwoSumAndTwoProdAreExact) {
  test::Rng rng(11);
  for (int k = 0; k < 20000; ++k) {
    const double a = rng.log_uniform(-30, 30), b = rng.log_uniform(-30, 30);
    ASSERT_EQ(q(two_sum(a, b)), q(a) + q(b));
    ASSERT_EQ(q(two_prod(a, b)), q(a) * q(b));
    ASSERT_EQ(q(two_prod_dekker(a, b)), q(a) * q(b)) << a << " " << b;
    if (std::abs(a) >= std::abs(b)) ASSERT_EQ(q(fast_two_sum(a, b)), q(a) + q(b));
  }
}

// The double-word operations stay within their published relative bounds.
TEST(DoubleDouble, OperationsWithinPublishedBounds) {
  test::Rng rng(12);
  const mpq_class u2 = mpq_class(1) / (mpq_class(mpz_class(1) << 106));
  auto dd_of = [&](double scale) {
    const double hi = rng.uniform(-1, 1) * scale;
    return fast_two_sum(hi, hi * rng.uniform(-1, 1) * 0x1p-54);
  };
  for (int k = 0; k < 20000; ++k) {
    const DD x = dd_of(std::pow(10.0, rng.uniform(-10, 10))), y = dd_of(std::pow(10.0, rng.uniform(-10, 10)));
    if (x.hi == 0 || y.hi == 0) continue;
    const mpq_class sx = q(x) + q(y), px = q(x) * q(y), qx = q(x) / q(y);
    ASSERT_LE(qabs(q(dd_add(x, y)) - sx), 3 * u2 * qabs(sx) * mpq_class(1001, 1000)) << k;
    ASSERT_LE(qabs(q(dd_mul(x, y)) - px), 4 * u2 * qabs(px)) << k;
    ASSERT_LE(qabs(q(dd_mul(x, y.hi)) - q(x) * q(y.hi)), 2 * u2 * qabs(q(x) * q(y.hi))) << k;
    ASSERT_LE(qabs(q(dd_div(x, y)) - qx), 16 * u2 * qabs(qx)) << k;
  }
}

// Bounded's error bound holds through a chain of operations with heavy cancellation.
TEST(Bounded, BoundHoldsThroughCancellation) {
  test::Rng rng(13);
  for (int k = 0; k < 5000; ++k) {
    const double a = rng.log_uniform(-5, 5), b = rng.log_uniform(-5, 5), c = rng.log_uniform(-5, 5);
    const double d = a * b / c;  // so that a·b − c·d nearly cancels
    const Bounded r = (Bounded::exact(a) * Bounded::exact(b) - Bounded::exact(c) * Bounded::exact(d)) *
                          Bounded::exact(two_sum(a, c)) / Bounded::exact(b + 1.5);
    const mpq_class exact = (q(a) * q(b) - q(c) * q(d)) * (q(a) + q(c)) / q(b + 1.5);
    ASSERT_LE(qabs(q(r.v) - exact), mpq_class(r.err)) << k;
    if (r.sign() != 0) ASSERT_EQ(r.sign(), sgn(exact)) << k;
  }
}

}  // namespace
}  // namespace raycert
