// Internal to the shape constructors (not installed): the checks and the unit normal
// they share.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "raycert/core/error.h"
#include "raycert/core/vec3.h"

namespace raycert::detail {

// InputError naming `field` and the coordinate when a component is NaN or infinite.
inline void require_finite(const Vec3d& v, const std::string& field) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v[i])) throw InputError(field, "coordinate " + std::to_string(i) + " is not finite");
}

// n/|n| for a non-zero finite n, scaled first so that |n|² neither overflows nor underflows.
inline Vec3d unit(const Vec3d& n) {
  const double s = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
  const Vec3d m{n.x / s, n.y / s, n.z / s};
  const double l = std::sqrt(dot(m, m));
  return {m.x / l, m.y / l, m.z / l};
}

}  // namespace raycert::detail
