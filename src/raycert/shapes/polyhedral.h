// Families of planes and convex solids (SEED-NOTES §6–7).
//   parallel planes     n·X + d_i = 0 for each offset d_i (surfaces; every crossing in mode all)
//   convex polyhedron   ∩_k { X : n_k·X + d_k ≤ 0 }, a closed solid (possibly unbounded)
//   box                 [min, max], the three slab pairs of the axes, a closed solid
// A solid's first hit from inside is its exit.
#pragma once

#include <string>
#include <vector>

#include "raycert/core/vec3.h"

namespace raycert {

struct ParallelPlanes {
  Vec3d normal;
  std::vector<double> d;
  Vec3d unit_normal;
};

struct HalfSpace {
  Vec3d n;
  double d = 0;  // n·X + d ≤ 0
};

struct ConvexPolyhedron {
  std::vector<HalfSpace> planes;
  std::vector<Vec3d> unit_normals;  // outward
};

struct Box {
  Vec3d min, max;
  ConvexPolyhedron planes;  // the same solid as six half-spaces (robust, certified, exact)
};

// Throw InputError naming `field`: NaN/Inf, a zero normal, no offsets / no planes,
// min > max on some axis. (Whether a polyhedron's half-spaces have a common point is
// decided exactly by exact::check_nonempty, which the scene reader calls.)
[[nodiscard]] ParallelPlanes make_parallel_planes(const Vec3d& normal, std::vector<double> d,
                                                  const std::string& field = "parallel_planes");
[[nodiscard]] ConvexPolyhedron make_convex_polyhedron(std::vector<HalfSpace> planes,
                                                      const std::string& field = "convex_polyhedron");
[[nodiscard]] Box make_box(const Vec3d& min, const Vec3d& max, const std::string& field = "box");

// The box as six half-spaces in the order +x, −x, +y, −y, +z, −z: x_i − max_i ≤ 0 and
// −x_i + min_i ≤ 0 (exact: each gives the same t as the slab).
[[nodiscard]] ConvexPolyhedron box_planes(const Vec3d& min, const Vec3d& max);

}  // namespace raycert
