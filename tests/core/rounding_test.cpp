#include "raycert/exact/rounding.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "../support/random.h"

namespace raycert::exact {
namespace {

mpq_class q(double x) { return to_rational(x); }

// r is the nearest double to x, ties to even — checked against both neighbours exactly.
template <class F>
::testing::AssertionResult is_nearest(const mpq_class& x, F r) {
  if (std::isinf(r)) {
    const F mx = std::numeric_limits<F>::max();
    // beyond max + half an ulp of max
    const mpq_class lim = q(double(mx)) + (q(double(mx)) - q(double(std::nextafter(mx, F(0))))) / 2;
    return abs(x) >= lim ? ::testing::AssertionSuccess() : ::testing::AssertionFailure() << "overflowed";
  }
  const F up = std::nextafter(r, std::numeric_limits<F>::infinity());
  const F dn = std::nextafter(r, -std::numeric_limits<F>::infinity());
  const mpq_class e = abs(x - q(double(r)));
  for (F n : {up, dn}) {
    if (std::isinf(n)) continue;
    const mpq_class en = abs(x - q(double(n)));
    if (en < e) return ::testing::AssertionFailure() << "neighbour " << n << " is nearer than " << r;
    if (en == e) {
      const bool r_even = sizeof(F) == 8 ? (std::bit_cast<std::uint64_t>(double(r)) & 1) == 0
                                         : (std::bit_cast<std::uint32_t>(float(r)) & 1) == 0;
      if (!r_even) return ::testing::AssertionFailure() << "tie not to even";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Rounding, RandomRationalsRoundToNearest) {
  test::Rng rng(21);
  for (int k = 0; k < 20000; ++k) {
    const double a = rng.log_uniform(-20, 20), b = rng.log_uniform(-20, 20);
    const mpq_class x = q(a) / q(b) + q(rng.log_uniform(-40, 0));
    ASSERT_TRUE(is_nearest(x, nearest_double(x))) << k;
    ASSERT_TRUE(is_nearest(x, nearest_float(x))) << k;
  }
}

TEST(Rounding, OneThirdIsNotTruncated) {
  const mpq_class third(1, 3);
  EXPECT_EQ(nearest_double(third), 0x1.5555555555555p-2);
  EXPECT_EQ(nearest_double(mpq_class(2, 3)), 0x1.5555555555555p-1);  // truncation gives ...4p-1
  EXPECT_TRUE(is_nearest(mpq_class(2, 3), nearest_double(mpq_class(2, 3))));
}

TEST(Rounding, ExactDoublesAndMidpoints) {
  test::Rng rng(22);
  for (int k = 0; k < 5000; ++k) {
    const double x = rng.log_uniform(-300, 300);
    EXPECT_EQ(nearest_double(q(x)), x);
    const double nx = std::nextafter(x, INFINITY);
    const mpq_class mid = (q(x) + q(nx)) / 2;
    const double r = nearest_double(mid);
    EXPECT_TRUE(r == x || r == nx);
    EXPECT_TRUE(is_nearest(mid, r));
  }
  EXPECT_EQ(nearest_double(q(1.0) + (q(0x1p-52) / 2)), 1.0);             // tie, 1 is even
  EXPECT_EQ(nearest_double(q(1 + 0x1p-52) + q(0x1p-53)), 1 + 0x1p-51);  // tie, up to even
}

TEST(Rounding, SubnormalsOverflowAndZero) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(nearest_double(q(tiny)), tiny);
  EXPECT_EQ(nearest_double(q(tiny) / 2), 0.0);                            // tie to even (0)
  EXPECT_EQ(nearest_double(q(tiny) * 3 / 2), 2 * tiny);                    // tie to even (2·tiny)
  EXPECT_EQ(nearest_double(q(tiny) / 2 + mpq_class(1, 1) * q(tiny) / 1024), tiny);
  EXPECT_TRUE(std::signbit(nearest_double(-q(tiny) / 4)));
  for (double x : {0x1.8p-1030, 0x1.123456789abcp-1070, 0x1p-1022, 0x1.fffffffffffffp-1023}) {
    EXPECT_EQ(nearest_double(q(x)), x);
    EXPECT_TRUE(is_nearest(q(x) / 3, nearest_double(q(x) / 3)));
  }
  const double mx = std::numeric_limits<double>::max();
  EXPECT_EQ(nearest_double(q(mx) * 2), INFINITY);
  EXPECT_EQ(nearest_double(-q(mx) * 2), -INFINITY);
  EXPECT_EQ(nearest_double(q(mx) + q(0x1p970) / 2 - 1), mx);
  EXPECT_EQ(nearest_double(mpq_class(0)), 0.0);
  EXPECT_FALSE(std::signbit(nearest_double(mpq_class(0))));
  EXPECT_EQ(nearest_float(q(double(std::numeric_limits<float>::denorm_min())) / 2), 0.0f);
  EXPECT_EQ(nearest_float(mpq_class(1, 3)), 1.0f / 3.0f);
}

// An algebraic value known only by enclosures: √k by bisection on rationals.
struct SqrtOf {
  mpq_class k;
  void enclose(long bits, mpq_class& lo, mpq_class& hi) const {
    lo = 0;
    hi = k + 1;
    const mpq_class eps = mpq_class(1) / mpq_class(mpz_class(1) << bits);
    while (hi - lo > eps * hi) {
      mpq_class m = (lo + hi) / 2;
      (m * m <= k ? lo : hi) = m;
    }
  }
  int compare(const mpq_class& m) const { return m < 0 ? 1 : -sgn(m * m - k); }
};

TEST(Rounding, EnclosedValues) {
  for (int k : {2, 3, 5, 10, 1000003}) {
    SqrtOf s{k};
    const double r = nearest_double([&](long b, mpq_class& lo, mpq_class& hi) { s.enclose(b, lo, hi); },
                                    [&](const mpq_class& m) { return s.compare(m); });
    EXPECT_EQ(r, std::sqrt(double(k)));  // IEEE sqrt is correctly rounded
    const float f = nearest_float([&](long b, mpq_class& lo, mpq_class& hi) { s.enclose(b, lo, hi); },
                                  [&](const mpq_class& m) { return s.compare(m); });
    EXPECT_EQ(f, std::sqrt(float(k)));
  }
}

// Enclosures that always straddle a value (never collapse onto it) must still terminate:
// on an exact double, on an exact midpoint (ties to even), and on zero.
TEST(Rounding, EnclosuresOfExactDoublesAndMidpointsTerminate) {
  const std::vector<mpq_class> values{q(1.0), (q(1.0) + q(1 + 0x1p-52)) / 2, (q(1 + 0x1p-52) + q(1 + 0x1p-51)) / 2,
                                      mpq_class(0), -(q(3.0) + q(std::nextafter(3.0, 4.0))) / 2};
  for (const mpq_class& x : values) {
    auto enc = [&](long bits, mpq_class& lo, mpq_class& hi) {
      const mpq_class w = mpq_class(1) / mpq_class(mpz_class(1) << bits);
      lo = x - w;
      hi = x + w / 3;
    };
    auto cmpf = [&](const mpq_class& m) { return sgn(x - m); };
    const double r = nearest_double(enc, cmpf);
    EXPECT_EQ(r, nearest_double(x));
    EXPECT_TRUE(is_nearest(x, r));
  }
}

}  // namespace
}  // namespace raycert::exact
