// Bit-for-bit comparison of hits, with a readable failure message.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <optional>
#include <sstream>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"

namespace raycert::test {

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline std::string describe(const Ray& r) {
  std::ostringstream os;
  os << std::hexfloat << "origin (" << r.origin.x << ", " << r.origin.y << ", " << r.origin.z << ") dir ("
     << r.dir.x << ", " << r.dir.y << ", " << r.dir.z << ") [" << r.tmin << ", " << r.tmax << "]";
  return os.str();
}

// Same classification and, where both hit, the same t, flags and asked-for outputs.
inline ::testing::AssertionResult same_hit(const std::optional<Hit>& a, const std::optional<Hit>& b, unsigned outputs) {
  if (a.has_value() != b.has_value())
    return ::testing::AssertionFailure() << (a ? "first hits, second misses" : "first misses, second hits");
  if (!a) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os << std::hexfloat;
  if (!same_bits(a->t, b->t)) os << " t " << a->t << " vs " << b->t;
  if (a->degenerate != b->degenerate) os << " degenerate flag differs";
  if (outputs & out::point)
    for (int i = 0; i < 3; ++i)
      if (!same_bits(a->point[i], b->point[i])) os << " point[" << i << "] " << a->point[i] << " vs " << b->point[i];
  if (outputs & out::uv) {
    if (!same_bits(a->u, b->u)) os << " u " << a->u << " vs " << b->u;
    if (!same_bits(a->v, b->v)) os << " v " << a->v << " vs " << b->v;
  }
  if (os.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace raycert::test
