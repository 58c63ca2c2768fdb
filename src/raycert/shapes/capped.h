// The capped solids of SEED-NOTES §14 (the unit cylinder, the unit cone): a quadric side
// in base position about the z axis, cut to zmin ≤ z ≤ zmax by two caps (±∞: uncapped).
// What the two share: the caps and their validation. Each has its own file
// (shapes/cylinder.h, shapes/cone.h); the interval logic that combines side and caps
// is intersect/capped_sets.h.
#pragma once

#include <limits>
#include <string>

namespace raycert {

// The caps of a capped solid.
struct Caps {
  double zmin = -std::numeric_limits<double>::infinity(), zmax = std::numeric_limits<double>::infinity();
};

// zmin < zmax, neither NaN; zmin may be −∞ and zmax +∞ (no cap on that side), not the
// reverse. Throws InputError naming field.zmin or field.zmax.
void check_caps(double zmin, double zmax, const std::string& field);

}  // namespace raycert
