// Seeded ray sets for the torus and the algebraic surfaces, as scene objects.
//   torus            a = 15/4, b = 5/4 (so the outer and inner equators, radii 5 and 5/2,
//                    and the top circle, radius 15/4, carry the dyadic points (3, 4, 0)·k)
//   torus small      the same scaled by 2^-13 (≈ 10^-4), rays scaled with it
//   torus large      scaled by 2^13 (≈ 10^4)
//   torus far        the torus moved by (2^20, −2^20, 2^19) (a transform), rays moved with it
//   spindle torus    a = 5/4, b = 15/4 (minor > major: self-intersecting)
//   algebraic torus  the torus's quartic written out as algebraic terms
//   cubic            the monkey saddle x³ − 3xy² − z = 0 (it contains the line x = z = 0)
//   degree 8         x⁸ + y⁸ + z⁸ = 2 (an eighth-order contact along z at (1, 1, 0))
//   capsule          the surface of revolution of (0, −1), (3/2, −1), (3/2, 1), (0, 1): convex, two
//                    poles, a vertical tangent at its widest circle
//   vase             (0, 0), (1/2, 0), (1, 0), (1, 0) (a flat bottom with a stationary end), then
//                    (1/2, 1), (1/2, 2), (1, 3): a cusp at the joint (1, 0), a waist, an open rim
// Sets:
//   uniform     origins in a box of twice the shape's size, aimed at a point of its box
//   tangent     exactly tangent rays at exact points with exact tangent directions (surfaces
//               of revolution: the profile at s = 1/4, 1/2, 3/4, the silhouette; torus:
//               the outer and inner equators in any tangent direction, the top and bottom
//               circles horizontally, a third of those along the circle: a fourth-order
//               contact; cubic: dyadic points of the saddle; degree 8: (±1, ±1, 0) and its
//               permutations), then the origin moved 0–4 ulp along the normal, in or out
//               (near-double roots)
//   axis        (tori, surfaces of revolution) rays along and near the z axis (through a
//               torus's hole, a capsule's poles)
//   hole        (tori) vertical rays through the hole passing 2^-k·(a − b) inside the inner
//               equator (k up to 60, or exactly on it: a touch), grazing the tube
//   in-surface  (cubic) rays along lines that lie in the surface, and 1 ulp beside them
//   cusp        (vase) rays exactly through the cusp circle (r = 1, z = 0) from dyadic origins,
//               a third of them moved 2^-40 beside it
//   far-origin  origins 10^[3, 8] away, aimed as in uniform
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/sets/polyhedral_sets.h"

namespace raycert::sets {

enum class PolyKind {
  torus, torus_small, torus_large, torus_far, spindle_torus, algebraic_torus, cubic, degree8, capsule, vase
};
inline constexpr PolyKind all_poly_kinds[] = {
    PolyKind::torus,           PolyKind::torus_small, PolyKind::torus_large, PolyKind::torus_far, PolyKind::spindle_torus,
    PolyKind::algebraic_torus, PolyKind::cubic,       PolyKind::degree8,     PolyKind::capsule,   PolyKind::vase};
[[nodiscard]] const char* poly_kind_name(PolyKind k);

using NamedPolySet = NamedKindSet<PolyKind>;
// uniform, tangent, axis, hole, in-surface, cusp, far-origin (each where it applies).
[[nodiscard]] const std::vector<NamedPolySet>& poly_sets();

}  // namespace raycert::sets
