// Cylinder (SEED-NOTES §14): the unit cylinder x² + y² ≤ 1 about the z axis, a solid,
// cut to zmin ≤ z ≤ zmax by two caps (shapes/capped.h; ±∞: uncapped). Other radii and
// poses come from the object's transform.
//   side  A·t² + 2B·t + C = 0 along P0 + t·p1 with A = x1² + y1², B = x0x1 + y0y1,
//         C = x0² + y0² − 1; a cap  t = (zc − z0)/z1.
//   normal (x, y, 0) on the side, (0, 0, ±1) on a cap; [u,v]: u = atan2(y, x)/2π in
//   [0, 1), v = (z − zmin)/(zmax − zmin) on the side of a capped cylinder (z if uncapped),
//   the distance from the axis on a cap.
// Its tiers: intersect/cylinder.h; its exact twin: exact/raycert/exact/capped_exact.cpp.
#pragma once

#include <string>

#include "raycert/shapes/capped.h"

namespace raycert {

struct Cylinder : Caps {};

// Throws InputError naming `field` (check_caps).
[[nodiscard]] Cylinder make_cylinder(double zmin, double zmax, const std::string& field = "cylinder");

}  // namespace raycert
