// Triangle mesh: the union of closed triangles T_k = (V[i_k0], V[i_k1], V[i_k2]), a
// surface (DESIGN.md: a ray through a shared edge or vertex hits). Triangle k is prim k,
// in the order given (for OBJ files: the file order, a polygon's fan triangles in turn).
// Each triangle is built by make_triangle from the shared vertex doubles, so a shared
// edge is the same segment in both triangles, in every tier. The BVH is built once here.
// Wavefront OBJ reader: `v x y z [w]` (extra values checked and ignored), `f` with
// `i`, `i/j`, `i//k`, `i/j/k` and negative (relative) indices; a face of M > 3 vertices
// becomes the fan (0, m, m+1); `#` comments. A face may only refer to vertices defined
// before it. The other statements of the Wavefront OBJ specification (version 3.0,
// Appendix B1) that carry no polygonal surface are ignored:
//   vertex data    vt vn vp cstype deg bmat step
//   elements       p l curv curv2 (points and curves: no area to hit)
//   free-form body parm trim hole scrv sp end
//   connectivity   con
//   grouping       g s mg o
//   render         bevel c_interp d_interp lod maplib usemap usemtl mtllib shadow_obj
//                  trace_obj ctech stech
// A free-form surface (`surf`, and the superseded patches `bsp bzp cdc cdp`) is an error
// (its surface would be lost), and so is any other keyword: a typo such as `F 1 2 3`
// must not drop a triangle silently (`name:LINE: unknown statement 'F'`). Keywords are
// case-sensitive, as in the specification.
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
// vertices, index 0 or out of range, degenerate triangle, unknown or unsupported
// statement) or `name: no triangles`.
[[nodiscard]] Mesh parse_obj(std::istream& in, const std::string& name);
[[nodiscard]] Mesh read_obj(const std::string& path);

}  // namespace raycert
