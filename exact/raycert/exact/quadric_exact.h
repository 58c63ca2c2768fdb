// The exact tier of the quadrics: the roots of a2·t² + a1·t + a0 as quadratic-field
// numbers (qfield.h), compared exactly; a double root (exact tangency) detected; t, the
// point and [u,v] correctly rounded; the normal from 256-bit MPFR at the exact point.
#pragma once

#include <optional>
#include <vector>

#include "raycert/exact/exact.h"
#include "raycert/exact/qfield.h"
#include "raycert/shapes/quadric.h"

namespace raycert::exact {

// The real roots of A·t² + 2·B·t + C = 0 in increasing order. `whole_line`: A = B = C = 0.
struct Roots {
  std::vector<QuadNum> t;
  bool double_root = false;  // one root of multiplicity 2 (tangency)
  bool whole_line = false;
};
[[nodiscard]] Roots solve_quadratic(const mpq_class& A, const mpq_class& B, const mpq_class& C);

struct QuadricHit {
  ExactHit e;   // e.hit rounded; e.t unused (0) unless the root is rational
  QuadNum t;    // the exact root
  std::array<QuadNum, 3> gradient;  // the exact (not unit) normal, when the normal was asked for
};

// n/|n| through 256-bit MPFR for quadratic-field components, each rounded.
[[nodiscard]] Vec3d unit_of(const std::array<QuadNum, 3>& n);

[[nodiscard]] std::optional<QuadricHit> intersect_quadric(const Quadric& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<QuadricHit> intersect_quadric(const Sphere& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Quadric& s, const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Sphere& s, const Ray& r, Query q);
// Mode all: every root in [tmin, tmax] (a double root is a touch); for the sphere, a solid,
// enter and leave and whether P(tmin) is inside. `ts` receives the exact roots.
[[nodiscard]] Crossings crossings(const Quadric& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts = nullptr);
[[nodiscard]] Crossings crossings(const Sphere& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts = nullptr);

// The cylinder and the cone (solids, capped or not): the side's roots as quadratic-field
// numbers, the caps' t as rationals, compared exactly (a tie is the rim: the cap is
// reported, boundary = true); a ray through the cone's apex is a touch (tangent,
// boundary). `gradient` is the side's (x, y, 0) or (x, y, −z), a cap's (0, 0, ±1), at the
// apex (0, 0, −1) if zmax > 0 else (0, 0, 1). [u,v]: u = atan2(y, x)/2π in [0, 1) (0 on
// the axis); v = (z − zmin)/(zmax − zmin) on the side of a capped solid, z on an uncapped
// one, the distance from the axis over the cap's radius on a cap. Each output rounded
// from the exact value (u and a cap's v through 256-bit MPFR).
[[nodiscard]] std::optional<QuadricHit> intersect_quadric(const Cylinder& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<QuadricHit> intersect_quadric(const Cone& s, const ExactRay& r, Query q);
[[nodiscard]] Crossings crossings(const Cylinder& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts = nullptr);
[[nodiscard]] Crossings crossings(const Cone& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts = nullptr);

}  // namespace raycert::exact
