// Seeded meshes and ray sets for the mesh tests and benchmarks. The closed meshes have
// exactly representable (integer or dyadic) vertices, so "every ray from inside hits"
// holds exactly.
#pragma once

#include <cstdint>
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
