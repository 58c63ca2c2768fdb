// Distances between floating-point numbers in units in the last place.
// The ordinal of x counts the representable numbers between 0 and x, signed, so that
// +0 and −0 share ordinal 0 and adjacent numbers differ by one (also across zero).
// bits of error = log2(1 + |ordinal distance|); NaN against a number is 64 bits,
// NaN against NaN is 0.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace raycert {

template <class F>
[[nodiscard]] constexpr std::int64_t ordinal(F x) {
  static_assert(std::is_same_v<F, float> || std::is_same_v<F, double>);
  if constexpr (std::is_same_v<F, double>) {
    const auto b = std::bit_cast<std::uint64_t>(x);
    const auto mag = static_cast<std::int64_t>(b & 0x7fffffffffffffffULL);
    return (b >> 63) ? -mag : mag;
  } else {
    const auto b = std::bit_cast<std::uint32_t>(x);
    const auto mag = static_cast<std::int64_t>(b & 0x7fffffffU);
    return (b >> 31) ? -mag : mag;
  }
}

// |ordinal(a) − ordinal(b)|; both must be non-NaN.
template <class F>
[[nodiscard]] constexpr std::uint64_t ulp_distance(F a, F b) {
  const std::int64_t oa = ordinal(a), ob = ordinal(b);
  return oa > ob ? std::uint64_t(oa) - std::uint64_t(ob) : std::uint64_t(ob) - std::uint64_t(oa);
}

// x rounded to the nearest float; beyond the largest float and its half ulp, ±inf, said
// explicitly (a cast of a finite double out of float's range is undefined in C++).
[[nodiscard]] inline float to_float(double x) {
  constexpr double limit = 0x1.ffffffp+127;  // FLT_MAX + half an ulp: rounds to ∞ from here
  if (std::isfinite(x) && std::abs(x) >= limit) return x > 0 ? INFINITY : -INFINITY;
  return static_cast<float>(x);
}

template <class F>
[[nodiscard]] inline double bits_of_error(F computed, F exact) {
  const bool na = std::isnan(computed), nb = std::isnan(exact);
  if (na || nb) return (na && nb) ? 0.0 : 64.0;
  return std::log2(1.0 + double(ulp_distance(computed, exact)));
}

}  // namespace raycert
