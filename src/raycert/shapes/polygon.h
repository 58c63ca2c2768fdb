// General planar polygon (SEED-NOTES §5), convex or not, as the user gives it, validated.
//   vertices V0 … V(M−1), M ≥ 3, in order (the last edge closes V(M−1) → V0);
//   Newell normal  n = Σ_i Vi × V(i+1)   (exact: a sum of products of input doubles);
//   plane          n·(X − V0) = 0        (through V0, with the exact Newell normal);
//   projection     drop coordinate k = axis, the exact largest |n_k| (ties to the lower
//                  axis); keep (proj_x, proj_y) = (k + 1, k + 2) mod 3, in which the
//                  projected polygon's signed doubled area is exactly n_k;
//   the polygon    the closed set of points X of the plane whose projection lies in the
//                  closed projected polygon (edges and vertices included; even-odd rule,
//                  the projected polygon being simple).
// A surface (no inside). Every tier uses the stored axis.
#pragma once

#include <string>
#include <cstdint>
#include <vector>

#include "raycert/core/vec3.h"

namespace raycert {

// The default of make_polygon's planarity tolerance: a vertex may lie at most
// planarity_tolerance × size from the plane through V0 with the Newell normal, where size
// is the largest extent of the vertices' bounding box (max over axes of max − min).
inline constexpr double default_planarity_tolerance = 1e-9;

// The self-intersection check sorts the edges by x and compares only edges whose x ranges
// overlap (then y ranges, then the exact test). A polygon needing more comparisons than
// these (a comb of long edges stacked over one another, not an ordinary outline of any
// size) is refused with a message saying so, instead of taking minutes: about 1 s and 7 s.
inline constexpr std::uint64_t polygon_max_sweep_candidates = 200'000'000;
inline constexpr std::uint64_t polygon_max_exact_tests = 20'000'000;

struct Polygon {
  std::vector<Vec3d> vertices;
  // The exact Newell normal as a double-double normal + normal_lo, with a bound
  // normal_err on |n_exact − (normal + normal_lo)| per component (about 2^-104·|n|).
  // `normal` alone is the double nearest-ish approximation the fast tier uses.
  Vec3d normal, normal_lo, normal_err;
  Vec3d unit_normal;
  int axis = 2, proj_x = 0, proj_y = 1;  // exact dominant axis of n and the kept coordinates
  double d = 0;                          // −normal·V0 (fast tier)
  double size = 0;                       // largest extent of the bounding box
  int orientation = 1;                   // exact sign of n[axis]: +1 counter-clockwise in (proj_x, proj_y)
  bool filter_range = true;              // every coordinate in the certified filter's range (polygon.h)
};

// Construction from user data. Throws InputError naming the field (`field`.vertices[i],
// `field`.vertices, `field`.planarity_tolerance) on: fewer than 3 vertices, a NaN/Inf
// coordinate, a repeated consecutive vertex (zero-length edge, also in the projection),
// a zero Newell normal (collinear vertices), a vertex farther than
// planarity_tolerance × size from the plane (non-planar; with tolerance 0 the test is
// exact), and a self-intersecting projected polygon (two non-adjacent edges that meet,
// or adjacent edges that overlap), decided exactly by orientation signs; O(M²).
[[nodiscard]] Polygon make_polygon(std::vector<Vec3d> vertices, const std::string& field = "polygon",
                                   double planarity_tolerance = default_planarity_tolerance);

}  // namespace raycert
