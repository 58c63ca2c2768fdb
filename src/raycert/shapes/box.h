// Box (SEED-NOTES §7): [min, max], a closed solid; three slab pairs sharing 1/p1_i. The
// robust, certified and exact tiers take it as its six half-spaces (box_planes).
// Its tiers: intersect/box.h; its exact twin: exact/raycert/exact/polyhedral_exact.cpp.
#pragma once

#include <string>

#include "raycert/core/vec3.h"
#include "raycert/shapes/convex_polyhedron.h"

namespace raycert {

struct Box {
  Vec3d min, max;
  ConvexPolyhedron planes;  // the same solid as six half-spaces (robust, certified, exact)
};

// Throws InputError naming `field`: NaN/Inf, min > max on some axis.
[[nodiscard]] Box make_box(const Vec3d& min, const Vec3d& max, const std::string& field = "box");

// The box as six half-spaces in the order +x, −x, +y, −y, +z, −z: x_i − max_i ≤ 0 and
// −x_i + min_i ≤ 0 (exact: each gives the same t as the slab).
[[nodiscard]] ConvexPolyhedron box_planes(const Vec3d& min, const Vec3d& max);

}  // namespace raycert
