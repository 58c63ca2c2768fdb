// Exact values in tests of shapes whose exact answers are rationals (planar, polyhedral,
// polygon, mesh): the rational itself, the test failing if the value has an irrational
// part (so a check written for rationals cannot silently drop a √d).
#pragma once

#include <gtest/gtest.h>

#include "raycert/exact/exact.h"

namespace raycert::test {

inline mpq_class rational(const exact::QuadNum& x) {
  EXPECT_TRUE(x.is_rational()) << "an irrational exact value where a rational is expected";
  return x.p;
}

}  // namespace raycert::test
