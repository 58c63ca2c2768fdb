// The exact tier (internal to exact/, not installed: it speaks GMP): every input double
// is taken as the exact rational it denotes, every quantity is computed in rationals
// (GMP's mpq_class, the one rational type of exact/) or in a quadratic field over them
// (qfield.h), and each output is rounded correctly (nearest, ties to even) through MPFR.
// Normals are unit vectors from the exact normal through 256-bit MPFR, then rounded.
// The public face of the exact tier is the scene-level raycert::intersect of trace.h and
// certified.h, which speak in doubles.
#pragma once

#include <gmpxx.h>

#include <array>
#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/exact/intersect.h"
#include "raycert/exact/qfield.h"
#include "raycert/scene/transform.h"
#include "raycert/registry.h"

namespace raycert::exact {

// One exact answer, whatever the shape.
struct ExactHit {
  Hit hit;    // rounded outputs
  QuadNum t;  // the exact parameter (a rational for every shape but the quadrics)
  // the shape's exact (not unit) normal in the space of the ray it was given, filled
  // when the normal is asked for; a transform maps it back to world space by (M⁻¹)ᵀ
  std::array<QuadNum, 3> normal_exact;
};

// A ray with rational data: a world ray as the rationals its doubles denote
// (exact_ray), or mapped into an object's space by the exact inverse of its transform
// (to_object). tmax empty means +∞. The exact tier takes this one ray type.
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

// The exact tier of every shape S, the same two entry points (the shape's own file,
// exact/raycert/exact/P_exact.cpp, defines them):
//   intersect_exact: the first hit in [tmin, tmax] (mode first) or any hit (mode any);
//     `prim` receives, on a hit, the plane of a family, the face of a polyhedron or the
//     triangle of a mesh (for a shape without primitives, or on a miss, its value is
//     unspecified: the scene-level raycert::intersect sets −1).
//   crossings: mode all, the events in order of exact t; `ts`, when given, receives each
//     event's exact t and `normals` each event's exact normal (when the normal is asked for).
// Conventions (DESIGN.md): closed shapes, a ray through an edge or vertex hits
// (boundary = true), a ray lying in the surface hits at the first t of the overlap
// (degenerate = true).
#define RAYCERT_EXACT_TIER(S)                                                                                     \
  [[nodiscard]] std::optional<ExactHit> intersect_exact(const S& s, const ExactRay& r, Query q,                   \
                                                        long* prim = nullptr);                                     \
  [[nodiscard]] Crossings crossings(const S& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts = nullptr, \
                                    std::vector<std::array<QuadNum, 3>>* normals = nullptr);
RAYCERT_FOR_EACH_SHAPE(RAYCERT_EXACT_TIER)
#undef RAYCERT_EXACT_TIER

// The same on a world ray: the doubles as the rationals they denote (intersect.h's
// intersect and crossings in doubles are these, rounded).
template <class S>
[[nodiscard]] std::optional<ExactHit> intersect_exact(const S& s, const Ray& r, Query q, long* prim = nullptr) {
  return intersect_exact(s, exact_ray(r), q, prim);
}

// The mesh's own path for a world ray (preferred to the template above): the BVH walked
// and culled in double, a triangle's rationals made only when its box is met, so a miss
// costs what it costs the other tiers. The same answer as on exact_ray(r).
[[nodiscard]] std::optional<ExactHit> intersect_exact(const Mesh& s, const Ray& r, Query q, long* prim = nullptr);
// The exact triangle tests the mesh queries of this thread have run (a work counter for
// the benchmarks: the BVH and each triangle's own box leave few per ray).
[[nodiscard]] long mesh_triangle_tests();

// A surface met at one point at most: its first hit as the one event (`touch` where the
// ray lies in it), for the surfaces' crossings.
[[nodiscard]] Crossings single_event(std::optional<ExactHit> e, std::vector<QuadNum>* ts,
                                     std::vector<std::array<QuadNum, 3>>* normals);

// General planar polygon (raycert/shapes/polygon.h): the plane through V0 with the exact
// Newell normal, the closed point-in-polygon test on the stored projection; boundary when
// the hit lies on an edge or vertex. normal_exact is the Newell normal.
//
// Triangle mesh: intersect_exact(Triangle) per triangle through the BVH (culled by the
// interval slab test of bvh.h on the ray enclosed in doubles); the least exact t, ties to
// the lower prim; normal_exact is the winner's (V1 − V0) × (V2 − V0). Mode all: one event
// per distinct exact t at which the ray meets the mesh, sorted by t, carrying the lowest
// prim's hit: `cross` when a symbolically perturbed copy of the ray crosses an odd number
// of the triangles there, else `touch` (a ray through an edge or vertex shared by
// triangles crosses once or grazes; derivation in exact/raycert/exact/mesh_exact.cpp
// and docs/guarantees.md). (No CGAL.)

// A transform inverted exactly in rationals: rows 0–2 of M⁻¹ and the normal matrix
// (M⁻¹)ᵀ of the 3×3 part.
struct ExactInverse {
  std::array<mpq_class, 12> inv;
  std::array<mpq_class, 9> normal;
};
[[nodiscard]] ExactInverse exact_inverse(const Transform& t);
// The world ray in object space, exactly: the same t on both.
[[nodiscard]] ExactRay to_object(const ExactInverse& t, const Ray& world);
// (M⁻¹)ᵀ·n, exact (the components of n share one radicand, as a normal's do).
[[nodiscard]] std::array<mpq_class, 3> normal_to_world(const ExactInverse& t, const std::array<mpq_class, 3>& n);
[[nodiscard]] std::array<QuadNum, 3> normal_to_world(const ExactInverse& t, const std::array<QuadNum, 3>& n);
// n/|n| through 256-bit MPFR, each component rounded to nearest.
[[nodiscard]] Vec3d unit_vector(const std::array<mpq_class, 3>& n);
[[nodiscard]] Vec3d unit_of(const std::array<QuadNum, 3>& n);
// P0 + t·p1 rounded per coordinate.
[[nodiscard]] Vec3d point_on(const Ray& r, const mpq_class& t);
[[nodiscard]] Vec3d point_on(const Ray& r, const QuadNum& t);

// A triangle's exact (not unit) normal (V1 − V0) × (V2 − V0), the one normal_exact holds.
[[nodiscard]] std::array<mpq_class, 3> exact_normal(const Triangle& t);
[[nodiscard]] std::array<mpq_class, 3> exact_normal(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);
// intersect_exact(Triangle) on a triangle given by its corners (it reads nothing else):
// a mesh keeps its triangles so.
[[nodiscard]] std::optional<ExactHit> intersect_exact_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                                               const ExactRay& r, Query q);

// Throws InputError naming `field` when the half-spaces have no common point (an exact
// linear program, CGAL's QP solver on rationals).
void check_nonempty(const ConvexPolyhedron& s, const std::string& field = "convex_polyhedron");

// CGAL's own predicate, independent of our formulas: does the ray P0 + t·p1, t ≥ 0,
// meet the closed triangle? (CGAL::do_intersect(Ray_3, Triangle_3), exact rationals.)
[[nodiscard]] bool cgal_ray_meets_triangle(const Triangle& s, const Ray& r);

}  // namespace raycert::exact
