// Quadrics (SEED-NOTES §10–13).
//   quadric  x·Q·xᵀ = 0 with x = [x y z 1] and the symmetric
//            Q = [[a b c d] [b e f g] [c f h i] [d g i j]], given as q = {a, …, j};
//            a surface (in CSG the side x·Q·xᵀ ≤ 0 is the inside)
// (The sphere, the capped cylinder and the cone have files of their own: shapes/sphere.h,
// cylinder.h, cone.h.)
// Other sizes and poses come from the object's transform.
#pragma once

#include <array>
#include <limits>
#include <string>

#include "raycert/core/vec3.h"

namespace raycert {

struct Quadric {
  std::array<double, 10> q{};  // a b c d e f g h i j
  // the full matrix, Q[i][j] for i, j in 0..3
  [[nodiscard]] double at(int i, int j) const;
};

// Throws InputError naming `field`: non-finite entries, Q = 0.
[[nodiscard]] Quadric make_quadric(const std::array<double, 10>& q, const std::string& field = "quadric");
// The quadric of revolution in base position x² + y² + a·z² + b·z + c = 0 (SEED-NOTES §11)
// as a general quadric (b/2 is exact).
[[nodiscard]] Quadric make_revolution_quadric(double a, double b, double c, const std::string& field = "revolution_quadric");

}  // namespace raycert
