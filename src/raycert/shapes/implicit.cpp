// The implicit surface's validated constructor (shapes/implicit.h).
#include "raycert/shapes/implicit.h"

#include <cmath>

#include "raycert/core/error.h"

namespace raycert {

Implicit make_implicit(std::string expr, std::map<std::string, double> params, const Vec3d& lo, const Vec3d& hi,
                       double step, const std::string& field) {
  Implicit s;
  s.f = std::make_shared<const Expr>(parse_expr(expr, params, field + ".expr"));
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]))
      throw InputError(field + ".bounds", "min and max must be finite");
    if (!(lo[i] <= hi[i]))
      throw InputError(field + ".bounds", "min[" + std::to_string(i) + "] is greater than max[" + std::to_string(i) + "]");
  }
  if (!(step >= 0) || !std::isfinite(step)) throw InputError(field + ".step", "must be positive and finite");
  const double diag = std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) + (hi.z - lo.z) * (hi.z - lo.z));
  s.step = step > 0 ? step : (diag > 0 ? diag / 256 : 1);
  s.expr = std::move(expr);
  s.params = std::move(params);
  s.lo = lo;
  s.hi = hi;
  return s;
}

}  // namespace raycert
