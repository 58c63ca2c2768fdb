// Convex polyhedron (SEED-NOTES §7): ∩_k { X : n_k·X + d_k ≤ 0 }, a closed solid
// (possibly unbounded). Each half-space clips the ray's interval [tmin, tmax]: entering
// (n_k·p1 < 0) raises tin, leaving lowers tout; stop as soon as tin > tout. The first hit
// is the entry, or — from inside — the exit.
// Its tiers: intersect/convex_polyhedron.h; its exact twin: exact/raycert/exact/polyhedral_exact.cpp.
#pragma once

#include <string>
#include <vector>

#include "raycert/core/vec3.h"

namespace raycert {

struct HalfSpace {
  Vec3d n;
  double d = 0;  // n·X + d ≤ 0
};

struct ConvexPolyhedron {
  std::vector<HalfSpace> planes;
  std::vector<Vec3d> unit_normals;  // outward
};

// Throws InputError naming `field`: NaN/Inf, a zero normal, no planes. (Whether the
// half-spaces have a common point is decided exactly by exact::check_nonempty, which the
// scene reader calls.)
[[nodiscard]] ConvexPolyhedron make_convex_polyhedron(std::vector<HalfSpace> planes,
                                                      const std::string& field = "convex_polyhedron");

}  // namespace raycert
