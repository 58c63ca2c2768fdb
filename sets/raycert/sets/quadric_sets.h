// Seeded ray sets for the quadrics, as scene objects (every tier goes through
// raycert::intersect(Object, …), transforms included).
//   sphere                centre in [-1, 1]^3, radius in [0.5, 2]
//   ellipsoid             x² + 4y² + 9z² = 1 as a general quadric
//   hyperboloid           x² + y² − z² = 1 (one sheet) as a general quadric
//   cylinder              the unit cylinder capped at z = ±1
//   cone                  the unit cone, apex at the origin, capped at z = 1
//   transformed_cylinder  the capped cylinder under M = rotation·scale + shift (random entries)
// Sets:
//   uniform   origins in [-3, 3]^3 aimed at a point of the shape's bounding box enlarged by
//             20% (for the hyperboloid, the box [-2, 2]^3)
//   tangent   exactly tangent rays (built on exact points with exact tangent directions:
//             (3, 4, 0)·s on a sphere of radius 5s, the axis points of the ellipsoid and
//             hyperboloid, (±1, 0, z) on the cylinder, (3, 4, 5)·s on the cone), then the
//             origin moved 0–4 ulp along the normal, in or out
//   far-origin origins 10^[3, 8] away, aimed as in uniform
//   rim-apex  (cylinder and cone) rays exactly through a point of a cap's rim or the cone's
//             apex at t = 2 from dyadic origins, a third of them moved 2^-40 beside
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/sets/polyhedral_sets.h"

namespace raycert::sets {

enum class QuadricKind { sphere, ellipsoid, hyperboloid, cylinder, cone, transformed_cylinder };
inline constexpr QuadricKind all_quadric_kinds[] = {QuadricKind::sphere,   QuadricKind::ellipsoid,
                                                    QuadricKind::hyperboloid, QuadricKind::cylinder,
                                                    QuadricKind::cone,     QuadricKind::transformed_cylinder};
[[nodiscard]] const char* quadric_kind_name(QuadricKind k);

[[nodiscard]] ObjectSet quadric_uniform(QuadricKind k, std::uint64_t seed, long n);
[[nodiscard]] ObjectSet quadric_tangent(QuadricKind k, std::uint64_t seed, long n);
[[nodiscard]] ObjectSet quadric_far_origin(QuadricKind k, std::uint64_t seed, long n);
// Empty unless k is the cylinder or the cone.
[[nodiscard]] ObjectSet quadric_rim_apex(QuadricKind k, std::uint64_t seed, long n);

struct NamedQuadricSet {
  std::string name;
  ObjectSet (*make)(QuadricKind, std::uint64_t, long);
};
// uniform, tangent, far-origin, rim-apex.
[[nodiscard]] const std::vector<NamedQuadricSet>& quadric_sets();

}  // namespace raycert::sets
