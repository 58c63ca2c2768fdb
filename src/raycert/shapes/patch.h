// What the triangle and the parallelogram share (SEED-NOTES §3–4): a planar patch
// origin + u·e1 + v·e2, and the data its robust tier precomputes: the normal rounded from
// a double-double cross product of the exact edge vectors (as a double-double) with a
// bound on its error. Each shape has its own file: shapes/triangle.h, parallelogram.h.
#pragma once

#include "raycert/core/vec3.h"

namespace raycert {

// The data shared by parallelogram and triangle: origin + u·e1 + v·e2.
struct PlanarPatch {
  Vec3d v0, e1, e2;            // e1, e2 rounded (exact in the exact and certified tiers)
  Vec3d v1, v2;                // as given (triangle) or v0 + e (parallelogram, unused)
  Vec3d n;                     // e1 × e2 from the exact edges, in double-double: n + n_lo
  Vec3d n_lo;
  Vec3d n_err;                 // |n_exact − (n + n_lo)| componentwise bound
  Vec3d unit_normal;
  double d = 0;                // −n·v0 (fast tier)
  int proj_x = 0, proj_y = 1;  // dominant projection of n
  bool solve_v_on_x = true;
};

// Only the double-double normal of trusted_triangle (PlanarPatch::n, n_lo, n_err): what
// robust needs for t.
struct PatchNormal {
  Vec3d n, n_lo, n_err;
};
[[nodiscard]] PatchNormal trusted_normal(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);

// The unit normal a patch stores for its normal n (PlanarPatch::unit_normal = of n).
[[nodiscard]] Vec3d unit_normal_of(const Vec3d& n);

}  // namespace raycert
