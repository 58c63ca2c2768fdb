// Seeded ray sets for the planar primitives: the ordinary ones and the hard ones the
// tests, benchmarks and the demo share. Every hard set builds its geometry from exactly
// representable coordinates so that the property it is named after holds exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/scene/shape.h"

namespace raycert::sets {

enum class Kind { plane, parallelogram, triangle };
inline constexpr Kind all_kinds[] = {Kind::plane, Kind::parallelogram, Kind::triangle};
[[nodiscard]] const char* kind_name(Kind k);

struct Case {
  Shape shape;
  Ray ray;
};

// Random shape near the unit cube, rays from [-3,3]^3 aimed at the shape's bounds
// enlarged by 20% (about half hit).
[[nodiscard]] std::vector<Case> uniform(Kind k, std::uint64_t seed, long n);
// Direction at an angle 10^[-12, -3] rad to the plane, origins 10^[-6, 0] above it.
[[nodiscard]] std::vector<Case> near_parallel(Kind k, std::uint64_t seed, long n);
// Origins 10^[6, 8] away from a unit-size shape, aimed at it.
[[nodiscard]] std::vector<Case> far_origin(Kind k, std::uint64_t seed, long n);
// The whole configuration scaled by 10^[-8, 8] and offset by 10^[-8, 8].
[[nodiscard]] std::vector<Case> log_scales(Kind k, std::uint64_t seed, long n);
// The exact t is the midpoint of two adjacent doubles (a rounding tie).
[[nodiscard]] std::vector<Case> midpoint(Kind k, std::uint64_t seed, long n);

// A closed, convex triangulated surface: the cube [-4,4]^3, each face a grid of
// `cells`² squares cut along alternating diagonals; integer vertices.
[[nodiscard]] std::vector<Triangle> cube_surface(int cells);
// Rays from dyadic points inside the cube to a surface vertex, a point on a triangle
// edge, or a face point (a third each), with p1 = target − origin exact: every ray leaves
// through its target at exactly t = 1.
[[nodiscard]] std::vector<Ray> rays_from_inside(int cells, std::uint64_t seed, long n);

// The named sets, for reports: name and generator.
struct NamedSet {
  std::string name;
  std::vector<Case> (*make)(Kind, std::uint64_t, long);
};
[[nodiscard]] const std::vector<NamedSet>& hard_sets();

}  // namespace raycert::sets
