// The planar primitives of SEED-NOTES §1–4, as the user gives them, validated.
//   plane          n·X + d = 0 (two-sided), optional frame X = origin + u·U + v·V for [u,v]
//   parallelogram  R(u,v) = origin + u·U + v·V, 0 ≤ u, v ≤ 1
//   triangle       R(u,v) = V0 + u·(V1 − V0) + v·(V2 − V0), 0 ≤ u, v, u + v ≤ 1
// All are surfaces (closed sets without inside). Each shape also keeps the data its
// robust tier precomputes: the normal rounded from a double-double cross product of the
// exact edge vectors (as a double-double) with a bound on its error.
#pragma once

#include <optional>
#include <string>

#include "raycert/core/vec3.h"

namespace raycert {

struct PlaneFrame {
  Vec3d origin, u, v;
};

struct Plane {
  Vec3d normal;
  double d = 0;
  std::optional<PlaneFrame> frame;
  // precomputed
  Vec3d unit_normal;
  int proj_x = 0, proj_y = 1;  // dominant projection of the frame's U × V
  bool solve_v_on_x = true;    // seed §2: v from the projected coordinate where V is larger
};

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

struct Triangle : PlanarPatch {};
struct Parallelogram : PlanarPatch {};

// Construction from user data; throws InputError naming `field` on NaN/Inf, a zero
// normal, collinear triangle vertices, parallel parallelogram edges, a degenerate frame.
[[nodiscard]] Plane make_plane(const Vec3d& normal, double d, std::optional<PlaneFrame> frame = {},
                               const std::string& field = "plane");
[[nodiscard]] Triangle make_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                     const std::string& field = "triangle");
[[nodiscard]] Parallelogram make_parallelogram(const Vec3d& origin, const Vec3d& u, const Vec3d& v,
                                               const std::string& field = "parallelogram");

// The triangle make_triangle builds from corners it has accepted before (a mesh keeps
// its triangles as corners): the same data bit for bit, without the checks, and with the
// normal's exact signs computed only where the double-double bound leaves them open.
[[nodiscard]] Triangle trusted_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);

// Only the double-double normal of trusted_triangle (PlanarPatch::n, n_lo, n_err): what
// robust needs for t.
struct PatchNormal {
  Vec3d n, n_lo, n_err;
};
[[nodiscard]] PatchNormal trusted_normal(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);

// The unit normal a patch stores for its normal n (PlanarPatch::unit_normal = of n).
[[nodiscard]] Vec3d unit_normal_of(const Vec3d& n);

}  // namespace raycert
