// The ray P(t) = P0 + t·p1 on the closed interval [tmin, tmax].
// p1 need not be unit length and is never normalised, so t keeps its meaning.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "raycert/core/error.h"
#include "raycert/core/vec3.h"

namespace raycert {

template <class T>
struct RayT {
  Vec3<T> origin;  // P0
  Vec3<T> dir;     // p1
  T tmin = T(0);
  T tmax = T(std::numeric_limits<double>::infinity());
};

using Ray = RayT<double>;

// Throws InputError naming the field: NaN/Inf coordinates, a zero direction,
// NaN bounds, tmin = +inf or tmax = -inf, tmin > tmax.
inline void validate(const Ray& r, const std::string& where = "ray") {
  auto finite3 = [&](const Vec3d& v, const char* name) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v[i]))
        throw InputError(where + "." + name, "coordinate " + std::to_string(i) + " is not finite");
  };
  finite3(r.origin, "origin");
  finite3(r.dir, "dir");
  if (r.dir.x == 0 && r.dir.y == 0 && r.dir.z == 0) throw InputError(where + ".dir", "zero direction");
  if (std::isnan(r.tmin) || std::isinf(r.tmin)) throw InputError(where + ".tmin", "must be finite");
  if (std::isnan(r.tmax) || r.tmax == -std::numeric_limits<double>::infinity())
    throw InputError(where + ".tmax", "must be a number or +inf");
  if (r.tmin > r.tmax) throw InputError(where + ".tmin", "greater than tmax");
}

// Closed-interval test t ∈ [lo, hi]. Kept as one function so that a counting
// scalar can tally range comparisons apart from the shape's own comparisons.
template <class T>
[[nodiscard]] constexpr bool in_range(const T& t, const T& lo, const T& hi) {
  return !(t < lo) && !(hi < t);
}

// The usual ray, [0, ∞): a quotient's range test is then a sign test (below).
template <class T>
[[nodiscard]] constexpr bool usual_range(const T& lo, const T& hi) {
  return lo == T(0) && hi == std::numeric_limits<T>::infinity();
}
// num/den ≥ 0 for den ≠ 0, decided without dividing (exactly: the signs decide it, and a
// non-negative quotient rounds to a non-negative double).
template <class T>
[[nodiscard]] constexpr bool nonnegative_quotient(const T& num, const T& den) {
  return den > T(0) ? !(num < T(0)) : !(num > T(0));
}

}  // namespace raycert
