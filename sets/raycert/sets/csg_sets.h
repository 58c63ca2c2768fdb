// Seeded ray sets for CSG objects (src/raycert/csg/csg.h).
//   drilled block  the box [−4, 4]³ minus 18 infinite cylinders of radius 3/8 (six along each
//                  axis, their axes at −2.5, −1.5, …, 2.5), unioned with the sphere of radius
//                  3/2 at (4, 4, 4): 20 primitives, the cylinders transformed
//   shared faces   (A ∪ B) − C with A = [0, 1]³, B = [1, 2]×[0, 1]², sharing the face x = 1,
//                  and C = [1/2, 3/2]×[1/4, 3/4]×[−1, 2] cutting through it
// Sets:
//   uniform        origins in [−9, 9]³ aimed at a point of the object's box
//   grazing        (drilled block) rays along a hole's wall (a line of the cylinder, exactly),
//                  rays across a hole tangent to its wall, and both moved 1 ulp aside
//   through-faces  (shared faces) rays through dyadic points of the shared face x = 1, of C's
//                  faces and of their common edges, in random directions
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/sets/polyhedral_sets.h"

namespace raycert::sets {

enum class CsgKind { drilled, shared };
inline constexpr CsgKind all_csg_kinds[] = {CsgKind::drilled, CsgKind::shared};
[[nodiscard]] const char* csg_kind_name(CsgKind k);
[[nodiscard]] Object csg_object(CsgKind k);

using NamedCsgSet = NamedKindSet<CsgKind>;
// uniform, grazing, through-faces (each where it applies).
[[nodiscard]] const std::vector<NamedCsgSet>& csg_sets();

}  // namespace raycert::sets
