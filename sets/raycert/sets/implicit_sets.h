// Seeded ray sets for the implicit surfaces, as scene objects.
//   seed implicit    SEED-NOTES §8's example (c − cos(a·x))·cos z + (y + a·sin(a·x))·sin z +
//                    cos(a·(x + z)) = 0 with a = 1/2, c = 3/10, in the box [−4, 4]³
//   gyroid           sin x·cos y + sin y·cos z + sin z·cos x = 0 in [−4, 4]³ (through the
//                    origin, where every tangent line has a root of odd order ≥ 3)
//   twin sheets      sin(x − u)·sin(x − w) = 0, u = 1/3, w = u + 2^-33 (≈ 1.2·10^-10): pairs
//                    of planes x = u + kπ, w + kπ in [−4, 4]³
//   implicit sphere  x^2 + y^2 + z^2 − 1 = 0 in [−2, 2]³: a polynomial formula (exact hands it
//                    to the algebraic machinery)
// Sets:
//   uniform      origins in a box twice the surface's, aimed at a point of its box
//   grazing      a point p found on the surface (fast's first hit of a uniform ray), a direction
//                tangent there (∇F removed), the origin 2–6 back along it; then a third kept,
//                a third moved by 10^[−12, −4] along ±∇F (near-tangent hits and misses) and a
//                third by 1–4 ulp of p (implicit sphere: exact tangent rays at dyadic points)
//   close-roots  (twin sheets) rays crossing the sheets with |dx| ≥ 1/2: two roots closer than
//                2.4·10^-10 in t per pair
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/sets/polyhedral_sets.h"

namespace raycert::sets {

enum class ImplicitKind { seed, gyroid, twin_sheets, sphere };
inline constexpr ImplicitKind all_implicit_kinds[] = {ImplicitKind::seed, ImplicitKind::gyroid,
                                                      ImplicitKind::twin_sheets, ImplicitKind::sphere};
[[nodiscard]] const char* implicit_kind_name(ImplicitKind k);
[[nodiscard]] Object implicit_object(ImplicitKind k);

using NamedImplicitSet = NamedKindSet<ImplicitKind>;
// uniform, grazing, close-roots (each where it applies).
[[nodiscard]] const std::vector<NamedImplicitSet>& implicit_sets();

}  // namespace raycert::sets
