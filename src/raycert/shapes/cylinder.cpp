#include "raycert/shapes/cylinder.h"

namespace raycert {

Cylinder make_cylinder(double zmin, double zmax, const std::string& field) {
  check_caps(zmin, zmax, field);
  Cylinder s;
  s.zmin = zmin;
  s.zmax = zmax;
  return s;
}

}  // namespace raycert
