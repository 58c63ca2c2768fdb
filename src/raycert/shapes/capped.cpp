#include "raycert/shapes/capped.h"

#include <cmath>

#include "raycert/core/error.h"

namespace raycert {

void check_caps(double zmin, double zmax, const std::string& field) {
  if (std::isnan(zmin) || zmin == std::numeric_limits<double>::infinity())
    throw InputError(field + ".zmin", "must be a number or -inf");
  if (std::isnan(zmax) || zmax == -std::numeric_limits<double>::infinity())
    throw InputError(field + ".zmax", "must be a number or +inf");
  if (!(zmin < zmax)) throw InputError(field + ".zmax", "must be greater than zmin");
}

}  // namespace raycert
