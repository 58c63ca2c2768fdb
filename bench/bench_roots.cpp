// ns per equation for the root solvers on one pre-generated set (seeded): quartics with
// roots uniform in [−1, 1] — 4 real, 2 real and a complex pair, or 2 complex pairs (re,
// im uniform in [−1, 1]), in turn — the test set of Orellana and De Michele (ACM TOMS
// Algorithm 1010, 2020), whose bar is about 170 ns per quartic. Compared: our Algorithm 1010
// (raw: all four roots, unverified), Ferrari's textbook method, Eigen's companion-matrix
// eigenvalues (Eigen::PolynomialSolver: balancing + real Schur), and the certified solvers
// (polished real roots with bounds, never missing one). Also rays at a torus (the torus
// quartic in t, t ≥ 0: 0, 2 or 4 roots), the cubic and degree 8.
//
// Run: build/roots/bench/bench_roots (one equation per iteration; "Time" is ns per equation).
// The sets are the same for every solver (seeded); timings on a shared machine vary ±30%.
#include <benchmark/benchmark.h>

#ifdef RAYCERT_BENCH_EIGEN
#include <Eigen/Core>
#include <unsupported/Eigen/Polynomials>
#endif
#include <array>
#include <cmath>
#include <vector>

#include "raycert/roots/cubic.h"
#include "raycert/roots/polynomial.h"
#include "raycert/roots/quartic.h"
#include "raycert/core/vec3.h"
#include "raycert/sets/rng.h"

namespace {

using namespace raycert;

constexpr int set_size = 4096;

// ascending coefficients of Π(t − r)·Π(t² − 2·re·t + re² + im²)
std::vector<double> from_roots(const std::vector<double>& re, const std::vector<std::array<double, 2>>& cp) {
  std::vector<double> p{1};
  auto mul = [&](const std::vector<double>& f) {
    std::vector<double> q(p.size() + f.size() - 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < f.size(); ++j) q[i + j] += p[i] * f[j];
    p = q;
  };
  for (double r : re) mul({-r, 1});
  for (auto [a, b] : cp) mul({a * a + b * b, -2 * a, 1});
  return p;
}

std::vector<double> random_poly(sets::Rng& rng, int degree, int kind) {
  std::vector<double> re;
  std::vector<std::array<double, 2>> cp;
  const int ncomplex = kind % (degree / 2 + 1);  // pairs
  for (int k = 0; k < degree - 2 * ncomplex; ++k) re.push_back(rng.uniform(-1, 1));
  for (int k = 0; k < ncomplex; ++k) cp.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1)});
  return from_roots(re, cp);
}

const std::vector<std::vector<double>>& set(int degree) {
  static std::vector<std::vector<double>> sets[17];
  auto& s = sets[degree];
  if (s.empty()) {
    sets::Rng rng(1010 + std::uint64_t(degree));
    for (int i = 0; i < set_size; ++i) s.push_back(random_poly(rng, degree, i));
  }
  return s;
}

void BM_quartic_1010(benchmark::State& st) {
  const auto& s = set(4);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::quartic_1010(p[4], p[3], p[2], p[1], p[0]));
  }
}
BENCHMARK(BM_quartic_1010);

void BM_quartic_ferrari(benchmark::State& st) {
  const auto& s = set(4);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::ferrari_quartic(p[4], p[3], p[2], p[1], p[0]));
  }
}
BENCHMARK(BM_quartic_ferrari);

#ifdef RAYCERT_BENCH_EIGEN
void BM_quartic_eigen_companion(benchmark::State& st) {
  const auto& s = set(4);
  std::vector<Eigen::Matrix<double, 5, 1>> c(set_size);
  for (int i = 0; i < set_size; ++i)
    for (int k = 0; k < 5; ++k) c[std::size_t(i)](k) = s[std::size_t(i)][std::size_t(k)];
  Eigen::PolynomialSolver<double, 4> solver;
  std::size_t i = 0;
  for (auto _ : st) {
    solver.compute(c[i++ % set_size]);
    benchmark::DoNotOptimize(solver.roots());
  }
}
BENCHMARK(BM_quartic_eigen_companion);
#endif

void BM_quartic_certified(benchmark::State& st) {
  const auto& s = set(4);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::solve_quartic(p[4], p[3], p[2], p[1], p[0]));
  }
}
BENCHMARK(BM_quartic_certified);

// The torus use: only roots in [0, ∞)
void BM_quartic_certified_positive(benchmark::State& st) {
  const auto& s = set(4);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::solve_quartic(p[4], p[3], p[2], p[1], p[0], 0.0));
  }
}
BENCHMARK(BM_quartic_certified_positive);

// Rays at the torus (R = 1, r = 0.4 about z) from a sphere of radius 4 towards points of its
// bounding box: about half miss (0 roots), the rest give 2 or 4; the torus's use, t ≥ 0.
const std::vector<std::array<double, 5>>& torus_set() {
  static std::vector<std::array<double, 5>> s;
  if (s.empty()) {
    sets::Rng rng(99);
    const double R = 1, r = 0.4;
    for (int i = 0; i < set_size; ++i) {
      const Vec3d v = rng.direction();
      const Vec3d o = (4 / std::sqrt(dot(v, v))) * v;
      const Vec3d a{rng.uniform(-1.4, 1.4), rng.uniform(-1.4, 1.4), rng.uniform(-0.4, 0.4)};
      const Vec3d d = a + (-1.0) * o;
      const double dd = dot(d, d), od = dot(o, d), K = dot(o, o) - R * R - r * r;
      s.push_back({K * K + 4 * R * R * o.z * o.z - 4 * R * R * r * r, 4 * od * K + 8 * R * R * o.z * d.z,
                   4 * od * od + 2 * dd * K + 4 * R * R * d.z * d.z, 4 * dd * od, dd * dd});
    }
  }
  return s;
}

void BM_torus_rays_1010(benchmark::State& st) {
  const auto& s = torus_set();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::quartic_1010(p[4], p[3], p[2], p[1], p[0]));
  }
}
BENCHMARK(BM_torus_rays_1010);

void BM_torus_rays_certified(benchmark::State& st) {
  const auto& s = torus_set();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::solve_quartic(p[4], p[3], p[2], p[1], p[0], 0.0));
  }
}
BENCHMARK(BM_torus_rays_certified);

void BM_cubic_closed_form(benchmark::State& st) {
  const auto& s = set(3);
  std::size_t i = 0;
  double t[3];
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::cubic_closed_form(p[3], p[2], p[1], p[0], t));
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_cubic_closed_form);

void BM_cubic_certified(benchmark::State& st) {
  const auto& s = set(3);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::solve_cubic(p[3], p[2], p[1], p[0]));
  }
}
BENCHMARK(BM_cubic_certified);

void BM_degree8_certified(benchmark::State& st) {
  const auto& s = set(8);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = s[i++ % set_size];
    benchmark::DoNotOptimize(roots::real_roots(p.data(), 8));
  }
}
BENCHMARK(BM_degree8_certified);

#ifdef RAYCERT_BENCH_EIGEN
void BM_degree8_eigen_companion(benchmark::State& st) {
  const auto& s = set(8);
  std::vector<Eigen::Matrix<double, 9, 1>> c(set_size);
  for (int i = 0; i < set_size; ++i)
    for (int k = 0; k < 9; ++k) c[std::size_t(i)](k) = s[std::size_t(i)][std::size_t(k)];
  Eigen::PolynomialSolver<double, 8> solver;
  std::size_t i = 0;
  for (auto _ : st) {
    solver.compute(c[i++ % set_size]);
    benchmark::DoNotOptimize(solver.roots());
  }
}
BENCHMARK(BM_degree8_eigen_companion);
#endif

}  // namespace

BENCHMARK_MAIN();
