// Seeded ray sets for the families of planes, the solids, the polygon and transformed
// objects, as scene objects (so every tier goes through raycert::intersect(Object, …),
// transforms included). A set holds a few objects and many rays, each ray naming its
// object; a new random shape is drawn every `rays_per_shape` rays.
//   parallel_planes      3–5 offsets along a random normal, through [-1, 1]^3
//   convex_polyhedron    the convex hull of 6–9 integer points near a sphere, scaled by
//                        1/16: dyadic vertices, exact planes (8–14 faces)
//   box                  dyadic corners (multiples of 1/16)
//   polygon              an 8-vertex non-convex star, vertices V0 + a·E1 + b·E2 with
//                        integer E1, E2 and dyadic a, b: exactly coplanar, in a tilted plane
//   transformed_triangle a triangle near the unit cube under M = shear · scale + shift
//   transformed_box      a box under the same kind of M (random non-integer entries)
// Every set except through-features keeps the shapes' data in doubles as drawn; in
// through-features the exact features (hull vertices, dyadic points on edges) and dyadic
// origins make every ray pass exactly through its target at t = 1.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/scene/shape.h"

namespace raycert::sets {

enum class Solid { parallel_planes, convex_polyhedron, box, polygon, transformed_triangle, transformed_box };
inline constexpr Solid all_solids[] = {Solid::parallel_planes,      Solid::convex_polyhedron, Solid::box,
                                       Solid::polygon,              Solid::transformed_triangle,
                                       Solid::transformed_box};
[[nodiscard]] const char* solid_name(Solid k);
// Whether the shape has exact vertices and edges (through-features applies).
[[nodiscard]] bool has_features(Solid k);

struct ObjectSet {
  struct Item {
    std::size_t object = 0;
    Ray ray;
  };
  std::vector<Object> objects;
  std::vector<Item> items;
};

// A named ray set over a kind of shape (the polynomial, implicit and CSG catalogues):
// make(kind, seed, n) builds it, applies(kind) says for which kinds it exists.
template <class Kind>
struct NamedKindSet {
  std::string name;
  ObjectSet (*make)(Kind, std::uint64_t, long);
  bool (*applies)(Kind);
};

inline constexpr long rays_per_shape = 16;

// Origins in [-3, 3]^3, aimed at a point of the shape's bounding box enlarged by 20%;
// for the family of planes, in random directions (about half hit either way).
[[nodiscard]] ObjectSet uniform(Solid k, std::uint64_t seed, long n);
// At 10^[-12, -3] rad to a face (a plane of the family, the polygon's plane, a face of a
// solid), crossing its plane at a point of the face enlarged by 20%; origins 10^[-6, 0]
// above the plane.
[[nodiscard]] ObjectSet near_parallel(Solid k, std::uint64_t seed, long n);
// Origins 10^[6, 8] away, aimed as in uniform.
[[nodiscard]] ObjectSet far_origin(Solid k, std::uint64_t seed, long n);
// The shape and its rays (as in uniform) scaled by 10^[-8, 8] and shifted by up to 100
// times that scale.
[[nodiscard]] ObjectSet log_scales(Solid k, std::uint64_t seed, long n);
// Rays exactly through a vertex or a dyadic point of an edge (half each), from a dyadic
// point inside the solid (half; then the exit is exactly at t = 1) or from a dyadic point
// outside (the target at t = 1, possibly after an earlier entry). Empty unless
// has_features(k).
[[nodiscard]] ObjectSet through_features(Solid k, std::uint64_t seed, long n);

struct NamedObjectSet {
  std::string name;
  ObjectSet (*make)(Solid, std::uint64_t, long);
};
// near-parallel, far-origin, log-scales, through-features.
[[nodiscard]] const std::vector<NamedObjectSet>& hard_object_sets();

}  // namespace raycert::sets
