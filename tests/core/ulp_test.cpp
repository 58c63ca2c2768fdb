#include "raycert/core/ulp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace raycert {
namespace {

TEST(Ulp, AdjacentNumbersAreOneApartAlsoAcrossZero) {
  const double x = 1.0;
  EXPECT_EQ(ulp_distance(x, std::nextafter(x, 2.0)), 1u);
  EXPECT_EQ(ulp_distance(0.0, -0.0), 0u);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(ulp_distance(tiny, -tiny), 2u);
  EXPECT_EQ(ulp_distance(-tiny, 0.0), 1u);
  EXPECT_EQ(ulp_distance(1.0f, std::nextafter(1.0f, 0.0f)), 1u);
  EXPECT_EQ(ulp_distance(std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity()), 1u);
}

TEST(Ulp, DistanceCountsTheDoublesBetween) {
  // between 1 and 2 there are 2^52 doubles
  EXPECT_EQ(ulp_distance(1.0, 2.0), std::uint64_t(1) << 52);
  EXPECT_EQ(ulp_distance(-1.0, 1.0), 2 * std::uint64_t(0x3ff0000000000000ULL));
}

TEST(Ulp, BitsOfError) {
  EXPECT_EQ(bits_of_error(1.0, 1.0), 0.0);
  EXPECT_EQ(bits_of_error(0.0, -0.0), 0.0);
  EXPECT_DOUBLE_EQ(bits_of_error(1.0, std::nextafter(1.0, 2.0)), 1.0);
  EXPECT_DOUBLE_EQ(bits_of_error(1.0, 2.0), std::log2(1.0 + std::ldexp(1.0, 52)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bits_of_error(nan, 1.0), 64.0);
  EXPECT_EQ(bits_of_error(1.0, nan), 64.0);
  EXPECT_EQ(bits_of_error(nan, nan), 0.0);
  EXPECT_EQ(bits_of_error(std::numeric_limits<float>::quiet_NaN(), 1.0f), 64.0);
  EXPECT_DOUBLE_EQ(bits_of_error(1.0f, std::nextafter(1.0f, 2.0f)), 1.0);
}

}  // namespace
}  // namespace raycert
