// The fuzzer's catalogue: every shape family that exists, each with its named ray
// generators. A generator builds a block of rays (and the objects they aim at) from a seed
// alone, so a campaign can seed block b of any family and generator by a counter
// (campaign.h) and shards and threads draw disjoint, reproducible shares.
//   planar        plane, parallelogram, triangle: uniform, near-parallel, far-origin,
//                 log-scales, midpoint-t (planar_sets.h)
//   solids        parallel planes, convex polyhedron, box, polygon, transformed triangle,
//                 transformed box: uniform, near-parallel, far-origin, log-scales,
//                 through-features (polyhedral_sets.h)
//   quadrics      sphere, ellipsoid, hyperboloid, cylinder, cone, transformed cylinder:
//                 uniform, tangent, far-origin, rim-apex (quadric_sets.h)
//   tori and algebraic surfaces  torus (also scaled by 2^∓13, moved far away, spindle),
//                 algebraic torus, cubic, degree 8: uniform, tangent, axis, hole,
//                 in-surface, far-origin (polynomial_sets.h)
//   implicit surfaces  the seed's example, a gyroid, twin sheets 2^-33 apart, the sphere as a
//                 formula: uniform, grazing, close-roots (implicit_sets.h)
//   CSG           a drilled block (20 primitives), boxes sharing a face: uniform, grazing,
//                 through-faces (csg_sets.h)
//   mesh          a closed 192-triangle cube mesh: from-inside (rays exactly through its
//                 vertices, edges and faces); a bumpy non-convex 192-triangle mesh:
//                 to-mesh (mesh_sets.h)
//   model         the closed models of CGAL's public data set (elephant, armadillo,
//                 bunny, fandisk, a sphere in PLY and in STL; Debian's libcgal-demo, mesh_sets.h: model_names),
//                 one per block: vertex-edge (rays exactly at vertices and edge
//                 midpoints), uniform; left out, with a note on stderr, where the
//                 models are not installed
// and, for every family, raw-bits: its uniform rays with components replaced by special
// patterns (±0, subnormals, the largest doubles, NaN, ±∞) — the rays that are not valid
// (NaN, ∞ in the origin or direction) are rejected before any tier runs.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "raycert/sets/polyhedral_sets.h"

namespace raycert::sets {

struct Generator {
  std::string name;
  std::function<ObjectSet(std::uint64_t seed, long n)> make;
};

struct Family {
  std::string name;
  std::vector<Generator> generators;
};

[[nodiscard]] const std::vector<Family>& families();

}  // namespace raycert::sets
