// Cylinder (shapes/cylinder.h) in the fast, robust and certified tiers. A miss of the unit cylinder's
// side costs the coefficients and the discriminant's sign.
// The machinery both capped solids share is intersect/capped.h (fast) and
// intersect/capped.cpp (robust, the certified filter); the exact twin is
// exact/raycert/exact/capped_exact.cpp.
#pragma once

#include <optional>

#include "raycert/intersect/capped.h"
#include "raycert/shapes/cylinder.h"

namespace raycert {

namespace fast {
template <class T>
struct CylinderT {
  T zmin, zmax;
};
template <class T>
[[nodiscard]] CylinderT<T> prepare(const Cylinder& s) {
  return {T(s.zmin), T(s.zmax)};
}
// The first hit: the side's intervals clipped by the slab (capped_first).
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const CylinderT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  return capped_first<T, false>(s.zmin, s.zmax, r, q);
}
// Mode all: enter and leave.
[[nodiscard]] inline Crossings crossings(const CylinderT<double>& s, const Ray& r, Query q) {
  return capped_crossings<false>(s.zmin, s.zmax, r, q);
}
}  // namespace fast

// robust: compensated coefficients, the shared solver, the caps' t with a bound; where
// the side and a cap are within their bounds of each other the reported t carries the
// larger bound (the exact answer is either).
namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Cylinder& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Cylinder& s, const Ray& r, Query q);
}  // namespace robust

// certified: the side's and caps' decisions as bounded signs (capped_sets.h over
// Bounded); undecided also when the side and a cap cannot be ordered (the rim). The
// BRay form serves a transformed object (the point is then left to the caller; `t` is kept).
namespace certified {
[[nodiscard]] Filtered filter(const Cylinder& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Cylinder& s, const BRay& r, Query q, long* prim = nullptr);
// Mode all: every event decided, or undecided (the caller asks exact).
[[nodiscard]] FilteredCrossings filter_crossings(const Cylinder& s, const Ray& r, Query q);
// Mode all on a transformed object's ray: `ts` receives each event's bounded t (the point
// on the world ray is the caller's; q must not ask for it).
[[nodiscard]] FilteredCrossings filter_crossings(const Cylinder& s, const BRay& r, Query q, std::vector<Bounded>* ts);
}  // namespace certified

}  // namespace raycert
