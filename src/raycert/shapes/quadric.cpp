#include "raycert/shapes/quadric.h"
#include "raycert/shapes/sphere.h"

#include <cmath>

#include "raycert/core/dd.h"
#include "raycert/core/error.h"
#include "raycert/core/expansion.h"
#include "raycert/shapes/validate_impl.h"

namespace raycert {


double Quadric::at(int i, int j) const {
  // index of (i, j), i ≤ j, in a b c d / e f g / h i / j
  if (i > j) std::swap(i, j);
  static constexpr int row_start[4] = {0, 4, 7, 9};
  return q[std::size_t(row_start[i] + (j - i))];
}

Quadric make_quadric(const std::array<double, 10>& q, const std::string& field) {
  bool any = false;
  for (std::size_t k = 0; k < 10; ++k) {
    if (!std::isfinite(q[k])) throw InputError(field + ".q[" + std::to_string(k) + "]", "not finite");
    any = any || q[k] != 0;
  }
  if (!any) throw InputError(field + ".q", "all coefficients are zero");
  return Quadric{q};
}

Quadric make_revolution_quadric(double a, double b, double c, const std::string& field) {
  for (const auto& [v, name] : {std::pair{a, ".a"}, std::pair{b, ".b"}, std::pair{c, ".c"}})
    if (!std::isfinite(v)) throw InputError(field + name, "not finite");
  return make_quadric({1, 0, 0, 0, 1, 0, 0, a, b / 2, c}, field);
}

Sphere make_sphere(const Vec3d& center, double radius, const Vec3d& pole, const Vec3d& equator,
                   const std::string& field) {
  detail::require_finite(center, field + ".center");
  detail::require_finite(pole, field + ".pole");
  detail::require_finite(equator, field + ".equator");
  if (!(radius > 0) || !std::isfinite(radius)) throw InputError(field + ".radius", "must be positive and finite");
  if (pole == Vec3d{0, 0, 0}) throw InputError(field + ".pole", "zero vector");
  if (equator == Vec3d{0, 0, 0}) throw InputError(field + ".equator", "zero vector");
  const DD a = two_prod(pole.x, equator.x), b = two_prod(pole.y, equator.y), c = two_prod(pole.z, equator.z);
  if (exact_sign_of_sum({a.lo, b.lo, c.lo, a.hi, b.hi, c.hi}) != 0)
    throw InputError(field + ".equator", "not orthogonal to the pole");
  return Sphere{center, radius, pole, equator};
}

}  // namespace raycert
