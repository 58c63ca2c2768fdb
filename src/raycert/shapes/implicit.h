// Implicit surface (SEED-NOTES §8): F(x, y, z) = 0 for a formula F (shapes/expr.h), inside a
// required box [min, max] (closed) that clips the ray first; a surface (in CSG, F ≤ 0 is
// the inside). Along the ray F*(t) = F(P0 + t·p1); every root of F* in the clipped
// [tmin, tmax] is a hit, the first is the first hit. The seed's example, with parameters
// a and c: (c − cos(a·x))·cos z + (y + a·sin(a·x))·sin z + cos(a·(x + z)) = 0.
// The normal is ∇F at the point (forward-mode differentiation on the same tree; not
// flipped, not defined where ∇F = 0). No [u, v].
// A root of F* the tiers cannot resolve (a tangency of a transcendental F, roots closer
// than the search can separate, the work limit) is reported as such: the hit is
// `undecided`, t its enclosure's centre and t_err its half width (docs/guarantees.md).
// Its tiers: intersect/implicit.h; its exact twin: exact/raycert/exact/implicit_exact.cpp.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "raycert/core/vec3.h"
#include "raycert/shapes/expr.h"

namespace raycert {

struct Implicit {
  std::string expr;                     // the formula as written
  std::map<std::string, double> params;  // its named constants
  Vec3d lo, hi;                         // the box (bounds.min, bounds.max)
  double step = 0;                      // fast's sampling step along the ray, in object units
  std::shared_ptr<const Expr> f;        // the parsed formula
};

// Throws InputError naming `field` (and the column of the formula): a formula that does not
// parse, a box that is empty or not finite, a step that is not positive and finite. step = 0
// asks for the default: the box's diagonal / 256.
[[nodiscard]] Implicit make_implicit(std::string expr, std::map<std::string, double> params, const Vec3d& lo,
                                     const Vec3d& hi, double step = 0, const std::string& field = "implicit");

}  // namespace raycert
