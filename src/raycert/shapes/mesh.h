// Triangle mesh: the union of closed triangles T_k = (V[i_k0], V[i_k1], V[i_k2]), a
// surface (DESIGN.md: a ray through a shared edge or vertex hits). Triangle k is prim k,
// in the order given (for OBJ files: the file order, a polygon's fan triangles in turn).
// Each triangle is checked by make_triangle from the shared vertex doubles, so a shared
// edge is the same segment in both triangles, in every tier; a zero-area triangle is
// dropped (DegeneratePolicy). The BVH is built once here. Readers of OFF, PLY and STL
// files: shapes/mesh_io.h.
//
// Storage (what a large mesh costs): the vertices and the index triples once, the BVH's
// four-child nodes (128 bytes, about one per eight triangles) and a 4-byte prim per
// triangle, and the index triples again in leaf order — about 56 bytes per triangle with
// half as many vertices as triangles; at the peak of building it the binary tree's nodes
// (56 bytes, about 0.6 per triangle) are resident too, and are freed once the four-child
// nodes are made from them (test MeshStorage.*). No Triangle (240 bytes) is kept: the robust, certified
// and exact tests read the corners, and the little they need besides (the double-double
// normal, for robust's t) is derived for the triangles a ray hits, bit for bit as
// make_triangle stores it (trusted_triangle). The fast tier keeps its own 88-byte faces,
// built when it is first used (intersect/mesh.h).
//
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
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "raycert/core/vec3.h"
#include "raycert/accel/bvh.h"
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/triangle.h"

namespace raycert {

// What a mesh does with a triangle whose corners are exactly collinear (zero area, a
// repeated vertex included): drop it (the default) or refuse the mesh. Dropped triangles
// bound no area; in a closed mesh the segment one lies on is an edge of its neighbours,
// which still hold it.
enum class DegeneratePolicy : unsigned char { drop, error };

struct Mesh {
  std::vector<Vec3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> indices;  // triangle k, in the order given
  Bvh bvh;  // over the triangles' exact boxes: its four-child nodes (the binary ones are freed once built)
  // indices[bvh.prims[k]] for each leaf position k: the corners of a leaf's triangles
  // without a second indirection (each leaf's triples in one or two cache lines)
  std::vector<std::array<std::uint32_t, 3>> leaf_indices;
  // The dropped triangles (ascending indices into `indices`): kept there so that every
  // prim is the index in the order given (the file's), left out of the BVH so that no tier
  // meets them.
  std::vector<std::uint32_t> degenerate;

  [[nodiscard]] std::size_t triangle_count() const { return indices.size(); }
  [[nodiscard]] bool is_degenerate(std::size_t k) const;
  // Corner j (0, 1, 2) of triangle k: V0, V1, V2 of its Triangle.
  [[nodiscard]] const Vec3d& corner(std::size_t k, int j) const { return vertices[indices[k][std::size_t(j)]]; }
  // Triangle k as make_triangle builds it (it derives the double-double normal: for
  // output and tests, not for inner loops). Not for a degenerate triangle.
  [[nodiscard]] Triangle triangle(std::size_t k) const;
};

// Throws InputError naming the field: `mesh.vertices[3]: coordinate 1 is not finite`,
// `mesh.triangles[17]: vertex index 40 out of range (40 vertices)`, a collinear triangle
// under DegeneratePolicy::error, no (non-degenerate) triangles at all.
[[nodiscard]] Mesh make_mesh(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
                             const std::string& field = "mesh",
                             DegeneratePolicy degenerate = DegeneratePolicy::drop);

// One line for the user when triangles were dropped ("" when none):
// `bunny.ply: dropped 2 degenerate (zero-area) triangles of 69,451: 1022, 5310`
// (at most the first 5 indices; prims keep the file's numbering).
[[nodiscard]] std::string degenerate_report(const Mesh& m, const std::string& name);

namespace detail {
// The readers' common end, in two steps so that a reader can free its positions before
// the BVH is built. check_triangles: the triangles (indices already in range, vertices
// finite) checked as make_triangle does, the collinear ones returned (ascending) or, under
// DegeneratePolicy::error, refused; `where(k)`: the position of triangle k for an error
// ("t.off:12", "t.ply: face 7"); `name`: the file, for "no triangles".
// assemble_mesh: the mesh and its BVH over the triangles not dropped.
[[nodiscard]] std::vector<std::uint32_t> check_triangles(const std::vector<Vec3d>& vertices,
                                                         const std::vector<std::array<std::uint32_t, 3>>& indices,
                                                         DegeneratePolicy degenerate, const std::string& name,
                                                         const std::function<std::string(std::size_t)>& where);
[[nodiscard]] Mesh assemble_mesh(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
                                 std::vector<std::uint32_t> degenerate);
}  // namespace detail

// The exact bounds of a triangle (min/max of its vertex doubles).
[[nodiscard]] Aabb bounds(const Triangle& t);
[[nodiscard]] Aabb bounds(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2);

// Throws InputError `name:LINE: message` (malformed number, face with fewer than 3
// vertices, index 0 or out of range, a degenerate triangle under DegeneratePolicy::error,
// unknown or unsupported statement) or `name: no triangles`.
[[nodiscard]] Mesh parse_obj(std::istream& in, const std::string& name,
                             DegeneratePolicy degenerate = DegeneratePolicy::drop);
[[nodiscard]] Mesh read_obj(const std::string& path, DegeneratePolicy degenerate = DegeneratePolicy::drop);

}  // namespace raycert
