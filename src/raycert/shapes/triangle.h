// Triangle (SEED-NOTES §4): R(u,v) = V0 + u·(V1 − V0) + v·(V2 − V0), 0 ≤ u, v,
// u + v ≤ 1, a surface; Möller–Trumbore: with s = P0 − V0, q = s × e1, p = p1 × e2,
// det = e1·p, u = s·p/det, v = p1·q/det, t = e2·q/det (the seed's operation count).
// The shared patch data: shapes/patch.h.
// Its tiers: intersect/triangle.h; its exact twin: exact/raycert/exact/planar_exact.cpp.
#pragma once

#include <string>

#include "raycert/shapes/patch.h"

namespace raycert {

struct Triangle : PlanarPatch {};

// Throws InputError naming `field` on NaN/Inf or collinear vertices.
[[nodiscard]] Triangle make_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                     const std::string& field = "triangle");

// Whether the corners are exactly collinear (a repeated vertex included): the zero area
// make_triangle refuses. False where make_triangle refuses for another reason (a
// non-finite corner or edge, products out of range), so that it still does.
[[nodiscard]] bool exactly_collinear(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);

// The triangle make_triangle builds from corners it has accepted before (a mesh keeps
// its triangles as corners): the same data bit for bit, without the checks, and with the
// normal's exact signs computed only where the double-double bound leaves them open.
[[nodiscard]] Triangle trusted_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);

}  // namespace raycert
