// Triangle mesh: the union of closed triangles T_k = (V[i_k0], V[i_k1], V[i_k2]), a
// surface (DESIGN.md: a ray through a shared edge or vertex hits). Triangle k is prim k,
// in the order given (for OBJ files: the file order, a polygon's fan triangles in turn).
// Each triangle is built by make_triangle from the shared vertex doubles, so a shared
// edge is the same segment in both triangles, in every tier. The BVH is built once here.
// Wavefront OBJ reader: `v x y z [w]` (extra values checked and ignored), `f` with
// `i`, `i/j`, `i//k`, `i/j/k` and negative (relative) indices; a face of M > 3 vertices
// becomes the fan (0, m, m+1); `#` comments; every other statement (vn vt o g s usemtl
// mtllib l …) is ignored. A face may only refer to vertices defined before it.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "raycert/core/vec3.h"
#include "raycert/intersect/bvh.h"
#include "raycert/shapes/planar.h"

namespace raycert {

struct Mesh {
  std::vector<Vec3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> indices;
  std::vector<Triangle> triangles;  // triangles[k] from indices[k]
  Bvh bvh;                          // over the triangles' exact boxes
};

// Throws InputError naming the field: `mesh.vertices[3]: coordinate 1 is not finite`,
// `mesh.triangles[17]: vertex index 40 out of range (40 vertices)`, a degenerate
// (exactly collinear) triangle, no triangles at all.
[[nodiscard]] Mesh make_mesh(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
                             const std::string& field = "mesh");

// The exact bounds of a triangle (min/max of its vertex doubles).
[[nodiscard]] Aabb bounds(const Triangle& t);

// Throws InputError `name:LINE: message` (malformed number, face with fewer than 3
// vertices, index 0 or out of range, degenerate triangle) or `name: no triangles`.
[[nodiscard]] Mesh parse_obj(std::istream& in, const std::string& name);
[[nodiscard]] Mesh read_obj(const std::string& path);

}  // namespace raycert
