#include "raycert/shapes/cone.h"

namespace raycert {

Cone make_cone(double zmin, double zmax, const std::string& field) {
  check_caps(zmin, zmax, field);
  Cone s;
  s.zmin = zmin;
  s.zmax = zmax;
  return s;
}

}  // namespace raycert
