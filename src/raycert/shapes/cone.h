// Cone (SEED-NOTES §14): the unit double cone x² + y² ≤ z², apex at the origin, axis z,
// a solid, cut to zmin ≤ z ≤ zmax by two caps (shapes/capped.h; ±∞: uncapped; zmin = 0:
// one nappe with its apex at the bottom). Other apertures and poses come from the
// object's transform.
//   side  A·t² + 2B·t + C = 0 with A = x1² + y1² − z1², B = x0x1 + y0y1 − z0z1,
//         C = x0² + y0² − z0²; a cap  t = (zc − z0)/z1; a ray through the apex touches.
//   normal (x, y, −z) on the side, (0, 0, ±1) on a cap, at the apex (0, 0, −1) if
//   zmax > 0 else (0, 0, 1); [u,v] as the cylinder's, the cap's radius |zc|.
// Its tiers: intersect/cone.h; its exact twin: exact/raycert/exact/capped_exact.cpp.
#pragma once

#include <string>

#include "raycert/shapes/capped.h"

namespace raycert {

struct Cone : Caps {};

// Throws InputError naming `field` (check_caps).
[[nodiscard]] Cone make_cone(double zmin, double zmax, const std::string& field = "cone");

}  // namespace raycert
