// The one seeded generator of the project: the ray sets, the tests and the benchmarks draw
// from it (mt19937_64 with a mixed seed, so that seeds 0, 1, 2 … start far apart).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "raycert/core/vec3.h"

namespace raycert::sets {

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed * 0x9e3779b97f4a7c15ULL + 1) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  template <class I>
  I integer(I lo, I hi) {
    return std::uniform_int_distribution<I>(lo, hi)(g);
  }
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

}  // namespace raycert::sets
