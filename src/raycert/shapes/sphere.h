// Sphere (SEED-NOTES §12–13): |X − center| = radius, a solid; pole and equator
// (orthogonal, any length) orient its [u,v] mapping: v = arccos(−N·P)/π,
// θ = arccos((E·N)/sin(πv))/(2π), u = θ if (P × E)·N > 0 else 1 − θ (P, E the unit pole
// and equator, N the unit normal at the hit).
// Its tiers: intersect/sphere.h; its exact twin: exact/raycert/exact/quadric_exact.cpp.
#pragma once

#include <string>

#include "raycert/core/vec3.h"

namespace raycert {

// How the fast tier solves it (scene field `method`): the algebraic quadratic (SEED-NOTES
// §11, the default) or the geometric chord construction (§12, on the direction made unit).
// The other tiers solve the same sphere their own way (robust's discriminant is already the
// geometric perpendicular-distance form); `method` changes nothing there.
enum class SphereMethod { algebraic, geometric };

struct Sphere {
  Vec3d center;
  double radius = 1;
  Vec3d pole{0, 0, 1}, equator{1, 0, 0};
  SphereMethod method = SphereMethod::algebraic;
};

// Throws InputError naming `field`: a radius that is not positive and finite, NaN/Inf, a
// zero pole or equator, a pole not orthogonal to the equator (decided exactly).
[[nodiscard]] Sphere make_sphere(const Vec3d& center, double radius, const Vec3d& pole = {0, 0, 1},
                                 const Vec3d& equator = {1, 0, 0}, const std::string& field = "sphere");

}  // namespace raycert
