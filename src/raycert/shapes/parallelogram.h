// Parallelogram (SEED-NOTES §3): R(u,v) = origin + u·U + v·V, 0 ≤ u, v ≤ 1, a surface;
// the triangle's test with the bounds u ≤ 1, v ≤ 1 in place of u + v ≤ 1. The shared
// patch data: shapes/patch.h.
// Its tiers: intersect/parallelogram.h; its exact twin: exact/raycert/exact/planar_exact.cpp.
#pragma once

#include <string>

#include "raycert/shapes/patch.h"

namespace raycert {

struct Parallelogram : PlanarPatch {};

// Throws InputError naming `field` on NaN/Inf or parallel edges.
[[nodiscard]] Parallelogram make_parallelogram(const Vec3d& origin, const Vec3d& u, const Vec3d& v,
                                               const std::string& field = "parallelogram");

}  // namespace raycert
