// The exact tier of the quadrics: the roots of a2·t² + a1·t + a0 as quadratic-field
// numbers (qfield.h), compared exactly; a double root (exact tangency) detected; t, the
// point and [u,v] correctly rounded; the normal from 256-bit MPFR at the exact point.
#pragma once

#include <mpfr.h>

#include <cstddef>
#include <optional>
#include <vector>

#include "raycert/exact/exact.h"
#include "raycert/exact/qfield.h"
#include "raycert/shapes/quadric.h"
#include "raycert/shapes/sphere.h"

namespace raycert::exact {

// The real roots of A·t² + 2·B·t + C = 0 in increasing order. `whole_line`: A = B = C = 0.
struct Roots {
  std::vector<QuadNum> t;
  bool double_root = false;  // one root of multiplicity 2 (tangency)
  bool whole_line = false;
};
[[nodiscard]] Roots solve_quadratic(const mpq_class& A, const mpq_class& B, const mpq_class& C);

// The point P0 + t·p1, coordinate i, exactly.
[[nodiscard]] QuadNum coord(const ExactRay& r, std::size_t i, const QuadNum& t);
// x at the precision of `out` (each step rounded to nearest); tmp is scratch.
void set_mpfr(mpfr_t out, mpfr_t tmp, const QuadNum& x);

// The quadric's and the sphere's exact entry points are exact.h's (intersect_exact,
// crossings): t is a quadratic-field number, normal_exact the gradient at the exact point.
// (The capped cylinder and cone: capped_exact.cpp.)

}  // namespace raycert::exact
