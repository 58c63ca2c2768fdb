// Seeded generators for tests: uniform and log-uniform magnitudes, points, directions.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "raycert/core/vec3.h"

namespace raycert::test {

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(g); }
  // ±10^e with e uniform in [lo, hi]
  double log_uniform(double lo, double hi) {
    const double m = std::pow(10.0, uniform(lo, hi));
    return (g() & 1) ? m : -m;
  }
  Vec3d in_box(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  Vec3d direction() {
    for (;;) {
      const Vec3d v = in_box(-1, 1);
      const double l = dot(v, v);
      if (l > 1e-4 && l <= 1) return v;
    }
  }
};

}  // namespace raycert::test
