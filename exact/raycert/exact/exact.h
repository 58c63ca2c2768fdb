// The exact tier: every input double is taken as the exact rational it denotes, every
// quantity is computed in rationals (CGAL's Gmpq inside exact/'s .cpp files), and each
// output is rounded correctly (nearest, ties to even) through MPFR. Normals are unit
// vectors from the exact normal through 256-bit MPFR, then rounded.
// Conventions (DESIGN.md): closed shapes, a ray through an edge or vertex hits
// (boundary = true), a ray lying in the surface hits at the first t of the overlap
// (degenerate = true).
#pragma once

#include <gmpxx.h>

#include <array>
#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/shapes/mesh.h"
#include "raycert/shapes/planar.h"
#include "raycert/shapes/polygon.h"
#include "raycert/shapes/polyhedral.h"
#include "raycert/shapes/quadric.h"
#include "raycert/scene/transform.h"

namespace raycert::exact {

struct ExactHit {
  Hit hit;      // rounded outputs
  mpq_class t;  // the exact parameter
  // the shape's exact (not unit) normal in the space of the ray it was given, filled
  // when the normal is asked for; a transform maps it back to world space by (M⁻¹)ᵀ
  std::array<mpq_class, 3> normal_exact;
};

// A ray with rational data: a world ray mapped into an object's space by the exact
// inverse of its transform. tmax empty means +∞. Every exact intersector takes one; the
// overloads on Ray convert (every double is the rational it denotes).
struct ExactRay {
  std::array<mpq_class, 3> origin, dir;
  mpq_class tmin;
  std::optional<mpq_class> tmax;
  // The world's axes e_1, e_2, e_3 in this ray's space (A⁻¹e_i for a ray mapped by M⁻¹),
  // so that a symbolic perturbation of the origin along the world axes (a mesh's shared
  // edges in mode all) is the same on a transformed object and on its world-space twin.
  // Empty: this space's own axes (a world ray).
  std::optional<std::array<std::array<mpq_class, 3>, 3>> world_axes;
};
[[nodiscard]] ExactRay exact_ray(const Ray& r);

[[nodiscard]] std::optional<ExactHit> intersect_exact(const Plane& s, const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Triangle& s, const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Parallelogram& s, const Ray& r, Query q);

// General planar polygon (raycert/shapes/polygon.h): the plane through V0 with the exact
// Newell normal, the closed point-in-polygon test on the stored projection; boundary when
// the hit lies on an edge or vertex. normal_exact is the Newell normal.
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Polygon& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Polygon& s, const Ray& r, Query q);

// `prim` receives the plane of a family or the face of a polyhedron that is hit.
[[nodiscard]] std::optional<ExactHit> intersect_exact(const ParallelPlanes& s, const Ray& r, Query q,
                                                      long* prim = nullptr);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const ConvexPolyhedron& s, const Ray& r, Query q,
                                                      long* prim = nullptr);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Box& s, const Ray& r, Query q, long* prim = nullptr);

// Mode all.
[[nodiscard]] Crossings crossings(const ParallelPlanes& s, const Ray& r, Query q);
[[nodiscard]] Crossings crossings(const ConvexPolyhedron& s, const Ray& r, Query q);
[[nodiscard]] Crossings crossings(const Box& s, const Ray& r, Query q);

// The same on a rational ray (a world ray mapped into a transformed object's space).
// Points are on the given ray; crossings' points too.
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Plane& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Triangle& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Parallelogram& s, const ExactRay& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const ParallelPlanes& s, const ExactRay& r, Query q,
                                                      long* prim = nullptr);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const ConvexPolyhedron& s, const ExactRay& r, Query q,
                                                      long* prim = nullptr);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Box& s, const ExactRay& r, Query q,
                                                      long* prim = nullptr);
// `ts`, when given, receives the exact t of each event.
[[nodiscard]] Crossings crossings(const ParallelPlanes& s, const ExactRay& r, Query q,
                                  std::vector<mpq_class>* ts = nullptr);
[[nodiscard]] Crossings crossings(const ConvexPolyhedron& s, const ExactRay& r, Query q,
                                  std::vector<mpq_class>* ts = nullptr);
[[nodiscard]] Crossings crossings(const Box& s, const ExactRay& r, Query q, std::vector<mpq_class>* ts = nullptr);

// A transform inverted exactly in rationals: rows 0–2 of M⁻¹ and the normal matrix
// (M⁻¹)ᵀ of the 3×3 part.
struct ExactInverse {
  std::array<mpq_class, 12> inv;
  std::array<mpq_class, 9> normal;
};
[[nodiscard]] ExactInverse exact_inverse(const Transform& t);
// The world ray in object space, exactly: the same t on both.
[[nodiscard]] ExactRay to_object(const ExactInverse& t, const Ray& world);
// (M⁻¹)ᵀ·n, exact.
[[nodiscard]] std::array<mpq_class, 3> normal_to_world(const ExactInverse& t, const std::array<mpq_class, 3>& n);
// n/|n| through 256-bit MPFR, each component rounded to nearest.
[[nodiscard]] Vec3d unit_vector(const std::array<mpq_class, 3>& n);
// P0 + t·p1 rounded per coordinate.
[[nodiscard]] Vec3d point_on(const Ray& r, const mpq_class& t);

// Triangle mesh: intersect_exact(Triangle) per triangle through the BVH with the
// conservative slab test; the least exact t, ties to the lower prim; `prim` receives the
// triangle. Mode all: one event per distinct exact t at which the ray meets the mesh,
// sorted by t, carrying the lowest prim's hit: `cross` when a symbolically perturbed
// copy of the ray crosses an odd number of the triangles there, else `touch` (a ray
// through an edge or vertex shared by triangles crosses once or grazes; derivation in
// exact/raycert/exact/mesh_certified.cpp and docs/guarantees.md). (No CGAL.)
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Mesh& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Mesh& s, const Ray& r, Query q);
// The same on a rational ray (a transformed mesh): the BVH culled by the interval slab
// test (bvh.h) on the ray enclosed in doubles, intersect_exact(Triangle, ExactRay) per
// triangle; normal_exact is the winner's (V1 − V0) × (V2 − V0). `ts`, when given,
// receives the exact t of each event.
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Mesh& s, const ExactRay& r, Query q,
                                                      long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Mesh& s, const ExactRay& r, Query q, std::vector<mpq_class>* ts = nullptr);
// A triangle's exact (not unit) normal (V1 − V0) × (V2 − V0), the one normal_exact holds.
[[nodiscard]] std::array<mpq_class, 3> exact_normal(const Triangle& t);
[[nodiscard]] std::array<mpq_class, 3> exact_normal(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);
// intersect_exact(Triangle) on a triangle given by its corners (it reads nothing else):
// a mesh keeps its triangles so.
[[nodiscard]] std::optional<ExactHit> intersect_exact_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                                               const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                                               const ExactRay& r, Query q);

// Throws InputError naming `field` when the half-spaces have no common point (an exact
// linear program, CGAL's QP solver on rationals).
void check_nonempty(const ConvexPolyhedron& s, const std::string& field = "convex_polyhedron");

// Quadrics (exact/raycert/exact/quadric_exact.h has the rest: roots, rational rays).
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Quadric& s, const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Sphere& s, const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Cylinder& s, const Ray& r, Query q);
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Cone& s, const Ray& r, Query q);

template <class S>
[[nodiscard]] std::optional<Hit> intersect(const S& s, const Ray& r, Query q) {
  auto e = intersect_exact(s, r, q);
  if (!e) return std::nullopt;
  return e->hit;
}

// CGAL's own predicate, independent of our formulas: does the ray P0 + t·p1, t ≥ 0,
// meet the closed triangle? (CGAL::do_intersect(Ray_3, Triangle_3), exact rationals.)
[[nodiscard]] bool cgal_ray_meets_triangle(const Triangle& s, const Ray& r);

}  // namespace raycert::exact
