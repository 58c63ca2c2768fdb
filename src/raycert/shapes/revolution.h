// Surface of revolution (SEED-NOTES §16): the profile K(s) = (r(s), z(s)) in the rz half-plane
// swept about the z axis, a surface. The profile is piecewise cubic Bézier: control points
// P_0 … P_3n ([r, z] each, r ≥ 0), piece k on P_3k … P_3k+3, s ∈ [0, 1] on each, in power form
//   K(s) = P0 + 3(P1 − P0)·s + 3(P0 − 2P1 + P2)·s² + (P3 − 3P2 + 3P1 − P0)·s³.
// Along the ray (x0 + x1t, y0 + y1t, z0 + z1t), r² = b·t² + 2e·t + f and z = z0 + z1·t, with
// e = x0x1 + y0y1, f = x0² + y0², b = x1² + y1²; eliminating t gives the ray's curve in the
// rz plane a·r² + b·z² + c·z + d = 0 with a = −z1², c = 2(z1·e − z0·b),
// d = z0(z0·b − 2z1·e) + f·z1²; substituting a piece gives K*(s) = a·r(s)² + b·z(s)² + c·z(s) + d,
// of degree 6. A root s gives t = (z(s) − z0)/z1; a horizontal ray (z1 = 0: K* = b(z(s) − z0)²)
// meets the circle of radius r(s) at the t's of b·t² + 2e·t + f − r(s)² = 0.
// normal (z'(s)·x/r, z'(s)·y/r, −r'(s)) (the profile's normal (z', −r') turned; on the axis
// (0, 0, −r')); [u,v]: u = atan2(y, x)/2π in [0, 1), v = (k + s)/n on piece k of n. Where pieces
// meet (s = 1 of one, 0 of the next) a ray meets the surface once.
// Its tiers: intersect/revolution.h; its exact twin: exact/raycert/exact/revolution_exact.cpp.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace raycert {

struct SurfaceOfRevolution {
  std::vector<std::array<double, 2>> profile;  // [r, z], 3n + 1 of them
  [[nodiscard]] int pieces() const { return int(profile.size() / 3); }
  // piece k's control point j (0..3)
  [[nodiscard]] const std::array<double, 2>& control(int k, int j) const { return profile[std::size_t(3 * k + j)]; }
};

// Throws InputError naming `field`: fewer than 4 points or a count that is not 3n + 1,
// a coordinate that is not finite or out of [−2^200, 2^200], r < 0, a piece whose four
// points coincide.
[[nodiscard]] SurfaceOfRevolution make_surface_of_revolution(std::vector<std::array<double, 2>> profile,
                                                             const std::string& field = "surface_of_revolution");

}  // namespace raycert
