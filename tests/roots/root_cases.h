// Test polynomials for the root solvers: products of linear and quadratic factors with the
// coefficients rounded to double (the exact roots are those of the rounded polynomial,
// found by exact_poly.h), and the torus quartic along a ray (seed §9).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "exact_poly.h"
#include "raycert/core/vec3.h"

namespace raycert::test {

// lead·Π(t − r_k)·Π(t² − 2·re·t + re² + im²), ascending coefficients, in double.
inline std::vector<double> poly_from_roots(const std::vector<double>& real, const std::vector<std::pair<double, double>>& cplx,
                                           double lead = 1) {
  std::vector<double> p{lead};
  auto mul = [&](const std::vector<double>& f) {
    std::vector<double> q(p.size() + f.size() - 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < f.size(); ++j) q[i + j] += p[i] * f[j];
    p = q;
  };
  for (double r : real) mul({-r, 1});
  for (auto [re, im] : cplx) mul({re * re + im * im, -2 * re, 1});
  return p;
}

// The torus (x² + y² + z² − R² − r²)² − 4R²(r² − z²) along o + t·d, ascending in t.
inline std::vector<double> torus_quartic(Vec3d o, Vec3d d, double R, double r) {
  const double dd = dot(d, d), od = dot(o, d), K = dot(o, o) - R * R - r * r;
  const double R2 = R * R;
  return {K * K + 4 * R2 * o.z * o.z - 4 * R2 * r * r, 4 * od * K + 8 * R2 * o.z * d.z,
          4 * od * od + 2 * dd * K + 4 * R2 * d.z * d.z, 4 * dd * od, dd * dd};
}

// Accuracy tally: ulps between computed roots and the correctly rounded exact roots.
struct Accuracy {
  long roots = 0, within2 = 0, missing = 0;
  std::uint64_t worst = 0;
  void add(double computed, double exact_nearest) {
    ++roots;
    const std::uint64_t d = ulp_distance(computed, exact_nearest);
    within2 += d <= 2;
    worst = std::max(worst, d);
  }
  void miss() {
    ++roots;
    ++missing;
  }
  [[nodiscard]] double fraction() const { return roots ? double(within2) / double(roots) : 0; }
  void print(const char* name) const {
    std::printf("[accuracy] %-28s %ld roots, %.4f%% within 2 ulp, %ld missing, worst %llu ulp\n", name, roots,
                100 * fraction(), missing, (unsigned long long)worst);
  }
};

// The correctly rounded exact roots of a polynomial whose roots a verified solver has
// isolated: one per simple interval (nullopt entries skipped).
template <int N>
std::vector<double> exact_simple_roots(const ExactPoly& ex, const roots::PolyRoots<N>& r) {
  std::vector<double> out;
  for (int k = 0; k < r.n; ++k) {
    if (r.cluster[k] || r.mult[k] != 1) continue;
    const auto t = ex.nearest_root(r.lo[k], r.hi[k], r.t[k]);
    if (t) out.push_back(*t);
  }
  return out;
}

// Matches each exact root to the nearest of the candidates (unverified solvers).
inline void tally_against(Accuracy& acc, const std::vector<double>& exact, const std::vector<double>& cand) {
  for (double e : exact) {
    double best = NAN;
    std::uint64_t bd = ~0ULL;
    for (double c : cand) {
      if (!std::isfinite(c)) continue;
      const std::uint64_t d = ulp_distance(c, e);
      if (d < bd) {
        bd = d;
        best = c;
      }
    }
    if (std::isnan(best)) acc.miss();
    else acc.add(best, e);
  }
}

inline std::string hex(const std::vector<double>& p) {
  std::string s;
  char buf[40];
  for (double c : p) {
    std::snprintf(buf, sizeof buf, "%a ", c);
    s += buf;
  }
  return s;
}

}  // namespace raycert::test
