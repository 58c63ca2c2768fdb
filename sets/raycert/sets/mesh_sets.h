// Seeded meshes and ray sets for the mesh tests and benchmarks. The closed meshes have
// exactly representable (integer or dyadic) vertices, so "every ray from inside hits"
// holds exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "raycert/sets/planar_sets.h"
#include "raycert/shapes/mesh.h"

namespace raycert::sets {

// The mesh of a triangle soup, vertices shared where their coordinates are equal.
[[nodiscard]] Mesh weld(const std::vector<Triangle>& tris);

// cube_surface(cells) as a mesh: 12·cells² triangles, convex.
[[nodiscard]] Mesh cube_mesh(int cells);

// A closed, non-convex, star-shaped surface: the cube [-m, m]^3, each face a grid of
// (2m)² unit squares cut along alternating diagonals (48·m² triangles), each integer
// vertex p moved radially to p·(K + h(p))/K with h(p) = (3x + 5y + 7z) mod 5 − 2 ∈ [−2, 2]
// and K the least power of two ≥ 2m: dyadic vertices, a bump or a dent of up to about
// one cell at every vertex. The solid contains [-(m − 1), m − 1]^3. Star-shaped about
// the origin (each triangle stays in the cone of its cube triangle), so it is embedded.
[[nodiscard]] Mesh bumpy_mesh(int m);

// Rays from dyadic points (multiples of 1/8) in [-inner, inner]^3 to a vertex, a point
// k/16 along an edge, or a dyadic point inside a triangle of `mesh` (a third each);
// p1 = target − origin, exact when the coordinates are dyadic with few bits.
[[nodiscard]] std::vector<Ray> rays_to_mesh(const Mesh& mesh, double inner, std::uint64_t seed, long n);

// A random mesh of `n` triangles over a pool of n/2 + 3 vertices in [-2, 2]^3 (shared
// vertices and edges, self-intersecting, open), and random rays through [-2.5, 2.5]^3.
[[nodiscard]] Mesh random_mesh(std::uint64_t seed, long n);
[[nodiscard]] std::vector<Ray> random_rays(std::uint64_t seed, long n);

}  // namespace raycert::sets

namespace raycert::sets {

// Rays at a real model (no dyadic structure to lean on): origins in the box around the
// mesh's bounds grown by half its diagonal, aimed exactly at a vertex (even i) or at an
// edge's midpoint (odd i) of a random non-degenerate triangle, with p1 = target − origin,
// so that P0 + 1·p1 is the target exactly; a draw whose arithmetic would round (the
// midpoint, or target − origin) is drawn again. A closed model's first hit is then at
// t ≤ 1 in exact arithmetic (`t = 1` on the target, which lies on the surface).
[[nodiscard]] std::vector<Ray> rays_at_vertices_and_edges(const Mesh& mesh, std::uint64_t seed, long n);
// Uniform rays: origins as above, aimed at uniform points of the mesh's bounds.
[[nodiscard]] std::vector<Ray> rays_through_bounds(const Mesh& mesh, std::uint64_t seed, long n);

// The public model set (Debian's libcgal-demo, CGAL's data set): the folder the build
// extracted the models to (RAYCERT_MODELS in the environment overrides it), and the
// models the tests and the fuzz family `model` use, as "name.ext".
[[nodiscard]] std::string model_dir();
[[nodiscard]] const std::vector<std::string>& model_names();

}  // namespace raycert::sets
