// Parallel planes (SEED-NOTES §6): n·X + d_i = 0 for each offset d_i, surfaces (every
// crossing in mode all); t_i = −(n·P0 + d_i)/(n·p1): the first plane costs 5± 6* 1/, each
// further one 1± 1/ (n·P0 and n·p1 are shared).
// Its tiers: intersect/parallel_planes.h; its exact twin: exact/raycert/exact/polyhedral_exact.cpp.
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

// Throws InputError naming `field`: NaN/Inf, a zero normal, no offsets.
[[nodiscard]] ParallelPlanes make_parallel_planes(const Vec3d& normal, std::vector<double> d,
                                                  const std::string& field = "parallel_planes");

}  // namespace raycert
