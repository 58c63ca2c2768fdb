// An object's affine transform (SEED-NOTES §18, §20): M maps object space to world space,
// given as a 4×4 row-major matrix whose last row is 0 0 0 1. The ray is mapped into object
// space by M⁻¹ without renormalising the direction, so t means the same in both spaces;
// points are taken on the world ray from t; normals go back by (M⁻¹)ᵀ.
// The fast and robust tiers use M⁻¹ rounded to doubles (from the adjugate over the
// determinant); the certified tier M⁻¹ in double-double with a bound; the exact tier
// inverts M exactly in rationals.
#pragma once

#include <array>
#include <string>

#include "raycert/core/dd.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"

namespace raycert {

struct Transform {
  std::array<double, 16> m{};   // as given, row-major, object → world
  std::array<double, 12> inv{};  // rows 0–2 of M⁻¹, rounded (world → object)
  std::array<Bounded, 12> inv_b{};  // the same in double-double with rigorous bounds (certified)
  [[nodiscard]] double a(int i, int j) const { return m[std::size_t(4 * i + j)]; }
  [[nodiscard]] double ai(int i, int j) const { return inv[std::size_t(4 * i + j)]; }
};

// Throws InputError naming `field` (and the entry, e.g. "transform[14]") on a non-finite
// entry, a last row other than 0 0 0 1, or a singular 3×3 part (decided exactly).
[[nodiscard]] Transform make_transform(const std::array<double, 16>& m, const std::string& field = "transform");

// outer·inner (inner applied first), each entry a compensated dot product (dd.h: as if
// computed in twice the precision, then rounded):
// a CSG node's transform carried into its children. Throws InputError as make_transform
// when the product is singular or not finite.
[[nodiscard]] Transform compose(const Transform& outer, const Transform& inner);

// The world ray in object space, in doubles: origin M⁻¹·P0, direction M⁻¹₃·p1, same [tmin, tmax].
[[nodiscard]] Ray to_object(const Transform& t, const Ray& r);

// The same for any scalar, from rows 0–2 of M⁻¹ (SEED-NOTES §18: 15± 18*).
template <class T>
[[nodiscard]] RayT<T> map_ray(const std::array<T, 12>& inv, const RayT<T>& r) {
  RayT<T> o = r;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = std::size_t(4 * i);
    o.origin[i] = inv[k] * r.origin.x + inv[k + 1] * r.origin.y + inv[k + 2] * r.origin.z + inv[k + 3];
    o.dir[i] = inv[k] * r.dir.x + inv[k + 1] * r.dir.y + inv[k + 2] * r.dir.z;
  }
  return o;
}

// The world ray in object space as bounded double-double values (the certified tier):
// the exact mapped ray lies within the bounds.
[[nodiscard]] certified::BRay to_object_bounded(const Transform& t, const Ray& r);

// A normal back to world space: (M⁻¹)ᵀ·n, normalised; or, by `map`, M·nu × M·nv for two
// unit vectors nu, nv with nu × nv along n (nu across n's smallest component), times
// sign det M, normalised (SEED-NOTES §20).
[[nodiscard]] Vec3d normal_to_world(const Transform& t, const Vec3d& n);
[[nodiscard]] Vec3d normal_to_world(const Transform& t, const Vec3d& n, NormalMap map);

}  // namespace raycert
