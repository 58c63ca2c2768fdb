// Constructors of the torus, the algebraic surface and the surface of revolution.
#include <cmath>
#include <set>
#include <tuple>

#include "raycert/core/error.h"
#include "raycert/shapes/algebraic.h"
#include "raycert/shapes/revolution.h"
#include "raycert/shapes/torus.h"

namespace raycert {

Torus make_torus(double major, double minor, const std::string& field) {
  // 4a²·b² and (a + b)⁴-sized coefficients must stay finite: radii up to 2^240
  auto check = [&](double x, const char* name) {
    if (!std::isfinite(x) || !(x > 0)) throw InputError(field + "." + name, "must be a positive finite number");
    if (x > 0x1p240 || x < 0x1p-240) throw InputError(field + "." + name, "must lie in [2^-240, 2^240]");
  };
  check(major, "major");
  check(minor, "minor");
  return {major, minor};
}

Algebraic make_algebraic(std::vector<AlgebraicTerm> terms, const std::string& field) {
  Algebraic s;
  std::set<std::tuple<int, int, int>> seen;
  bool nonconstant = false;
  for (std::size_t n = 0; n < terms.size(); ++n) {
    const AlgebraicTerm& t = terms[n];
    const std::string f = field + ".terms[" + std::to_string(n) + "]";
    if (t.i < 0 || t.j < 0 || t.k < 0) throw InputError(f, "exponents must be non-negative integers");
    if (t.i > max_algebraic_degree || t.j > max_algebraic_degree || t.k > max_algebraic_degree)
      throw InputError(f, "degree above 16");
    if (!std::isfinite(t.a)) throw InputError(f, "the coefficient must be finite");
    if (!seen.insert({t.i, t.j, t.k}).second) throw InputError(f, "repeats the exponents of an earlier term");
    if (t.a == 0) continue;
    const int d = t.i + t.j + t.k;
    if (d > max_algebraic_degree) throw InputError(f, "degree above 16");
    if (d > s.degree) s.degree = d;
    if (d > 0) nonconstant = true;
  }
  if (!nonconstant) throw InputError(field + ".terms", "needs a non-zero term of degree at least 1");
  s.terms = std::move(terms);
  return s;
}

SurfaceOfRevolution make_surface_of_revolution(std::vector<std::array<double, 2>> profile, const std::string& field) {
  const std::string f = field + ".profile";
  if (profile.size() < 4 || (profile.size() - 1) % 3 != 0)
    throw InputError(f, "needs 3n + 1 control points [r, z] (n ≥ 1 cubic Bézier pieces), got " +
                            std::to_string(profile.size()));
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const std::string fi = f + "[" + std::to_string(i) + "]";
    for (const double x : profile[i])
      if (!std::isfinite(x) || std::abs(x) > 0x1p200) throw InputError(fi, "coordinates must be finite, within ±2^200");
    if (profile[i][0] < 0) throw InputError(fi, "r must not be negative (the profile lies in the half-plane r ≥ 0)");
  }
  for (std::size_t k = 0; k + 3 < profile.size(); k += 3)
    if (profile[k] == profile[k + 1] && profile[k] == profile[k + 2] && profile[k] == profile[k + 3])
      throw InputError(f + "[" + std::to_string(k) + "]", "a piece whose four control points coincide");
  SurfaceOfRevolution s;
  s.profile = std::move(profile);
  return s;
}

}  // namespace raycert
