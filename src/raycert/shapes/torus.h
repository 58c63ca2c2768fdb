// Torus (SEED-NOTES §9, §15): about the z axis, centred at the origin, the solid
//   T(x, y, z) = (x² + y² + z² − a² − b²)² − 4a²(b² − z²) ≤ 0,   a = major, b = minor
// (the circles ((r − a)² + z² − b²)((r + a)² + z² − b²) = 0 of the rz half-plane swept about
// z). Along the ray the origin is first moved to the ray's point nearest the centre,
// t = t0 + s with t0 = −(P0·p1)/(p1·p1) rounded to a double (any double: s is only a
// change of variable, so far-away origins lose nothing), o = P0 + t0·p1. With G = p1·p1,
// H = 2·o·p1, K = o·o − a² − b² the quartic in s is, from s⁴ down,
//   G²,  2GH,  H² + 2GK + 4a²z1²,  2HK + 8a²·oz·z1,  K² + 4a²(oz² − b²).
// normal ∇T/4 = (K'x, K'y, (K' + 2a²)·z), K' = x² + y² + z² − a² − b² (outward).
// [u,v] (the two angles): u = atan2(y, x)/2π, v = atan2(z, √(x² + y²) − a)/2π, each taken
// in [0, 1) (v = 0 on the outer equator, ¼ on the top circle).
// minor > major is allowed: a spindle torus, which passes through itself; the solid is still
// T ≤ 0 (the lens where the two tube circles overlap has T > 0 and is outside), and
// self_intersecting() says so.
// Its tiers: intersect/torus.h; its exact twin: exact/raycert/exact/polynomial_surface_exact.cpp.
#pragma once

#include <string>

namespace raycert {

struct Torus {
  double major = 1, minor = 0.25;
  [[nodiscard]] bool self_intersecting() const { return minor > major; }
};

// Throws InputError naming `field`: radii that are not positive and finite, or whose
// squares leave the double range.
[[nodiscard]] Torus make_torus(double major, double minor, const std::string& field = "torus");

}  // namespace raycert
