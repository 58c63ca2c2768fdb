#include "raycert/shapes/mesh.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "raycert/core/error.h"
#include "raycert/shapes/mesh_text_impl.h"
#include "raycert/shapes/validate_impl.h"

namespace raycert {
namespace {

// The message of an InputError without its "field: " prefix.
std::string message_of(const InputError& e) {
  const std::string w = e.what();
  return w.size() > e.field().size() + 2 ? w.substr(e.field().size() + 2) : w;
}

// The BVH from vertices and triangles that have been checked (finite vertices, indices
// in range, no collinear triangle outside `m.degenerate`), over the triangles not dropped.
Mesh assemble(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
              std::vector<std::uint32_t> degenerate) {
  Mesh m;
  m.vertices = std::move(vertices);
  m.indices = std::move(indices);
  m.degenerate = std::move(degenerate);
  m.vertices.shrink_to_fit();  // a reader's push_back leaves up to twice the size
  m.indices.shrink_to_fit();
  m.degenerate.shrink_to_fit();
  // the BVH's primitive j is triangle kept[j] (kept is empty, the identity, when none is dropped)
  std::vector<std::uint32_t> kept;
  if (!m.degenerate.empty()) {
    kept.reserve(m.indices.size() - m.degenerate.size());
    std::size_t d = 0;
    for (std::uint32_t k = 0; k < m.indices.size(); ++k) {
      if (d < m.degenerate.size() && m.degenerate[d] == k) ++d;
      else kept.push_back(k);
    }
  }
  auto tri = [&](std::uint32_t j) { return kept.empty() ? j : kept[j]; };
  auto box = [&](std::uint32_t j) {
    const std::uint32_t k = tri(j);
    return bounds(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2));
  };
  std::vector<Aabb> boxes;
  const std::size_t n = kept.empty() ? m.indices.size() : kept.size();
  boxes.reserve(n);
  for (std::uint32_t j = 0; j < n; ++j) boxes.push_back(box(j));
  // the boxes are freed before the nodes are allocated: they are never resident together
  m.bvh = build_bvh(std::move(boxes), box);
  if (!kept.empty())
    for (std::uint32_t& p : m.bvh.prims) p = kept[p];
  // every walk of a mesh reads the four-child nodes: the binary ones go before the leaf
  // order's triples come
  std::vector<BvhNode>().swap(m.bvh.nodes);
  m.leaf_indices.resize(m.bvh.prims.size());
  for (std::size_t k = 0; k < m.bvh.prims.size(); ++k) m.leaf_indices[k] = m.indices[m.bvh.prims[k]];
  return m;
}

// The checks make_triangle makes: InputError from it, without its field prefix.
template <class Fail>
void check_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, Fail&& fail) {
  try {
    (void)make_triangle(v0, v1, v2, "t");
  } catch (const InputError& e) {
    fail(message_of(e));
  }
}

// The statements of the OBJ specification without a polygonal surface (mesh.h).
bool ignored_statement(const std::string& k) {
  static const char* const ignored[] = {
      "vt", "vn", "vp", "cstype", "deg", "bmat", "step",         // vertex data
      "p", "l", "curv", "curv2",                                // points and curves
      "parm", "trim", "hole", "scrv", "sp", "end",              // free-form body
      "con",                                                    // connectivity
      "g", "s", "mg", "o",                                      // grouping
      "bevel", "c_interp", "d_interp", "lod", "maplib", "usemap",  // render attributes
      "usemtl", "mtllib", "shadow_obj", "trace_obj", "ctech", "stech"};
  return std::find(std::begin(ignored), std::end(ignored), k) != std::end(ignored);
}

// Free-form surfaces of the specification (and its superseded patch statements).
bool freeform_surface(const std::string& k) { return k == "surf" || k == "bsp" || k == "bzp" || k == "cdc" || k == "cdp"; }

}  // namespace

Aabb bounds(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2) {
  Aabb b{v0, v0};
  for (const Vec3d* p : {&v1, &v2})
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], (*p)[i]);
      b.hi[i] = std::max(b.hi[i], (*p)[i]);
    }
  return b;
}
Aabb bounds(const Triangle& t) { return bounds(t.v0, t.v1, t.v2); }

Triangle Mesh::triangle(std::size_t k) const { return trusted_triangle(corner(k, 0), corner(k, 1), corner(k, 2)); }

bool Mesh::is_degenerate(std::size_t k) const {
  return std::binary_search(degenerate.begin(), degenerate.end(), std::uint32_t(k));
}

std::string degenerate_report(const Mesh& m, const std::string& name) {
  if (m.degenerate.empty()) return "";
  auto grouped = [](std::size_t n) {  // 69451 -> 69,451
    std::string s = std::to_string(n);
    for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
    return s;
  };
  const std::size_t d = m.degenerate.size();
  std::string out = name + ": dropped " + grouped(d) + " degenerate (zero-area) triangle" + (d == 1 ? "" : "s") +
                    " of " + grouped(m.indices.size()) + ": ";
  for (std::size_t i = 0; i < std::min<std::size_t>(d, 5); ++i) out += (i ? ", " : "") + std::to_string(m.degenerate[i]);
  if (d > 5) out += ", ...";
  return out;
}

namespace detail {
std::vector<std::uint32_t> check_triangles(const std::vector<Vec3d>& vertices,
                                           const std::vector<std::array<std::uint32_t, 3>>& indices,
                                           DegeneratePolicy degenerate, const std::string& name,
                                           const std::function<std::string(std::size_t)>& where) {
  if (indices.empty()) throw InputError(name, "no triangles");
  if (indices.size() > UINT32_MAX) throw InputError(name, "more than 2^32 - 1 triangles");
  std::vector<std::uint32_t> dropped;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const auto& ix = indices[k];
    const Vec3d &v0 = vertices[ix[0]], &v1 = vertices[ix[1]], &v2 = vertices[ix[2]];
    if (exactly_collinear(v0, v1, v2)) {
      if (degenerate == DegeneratePolicy::error)
        throw InputError(where(k), "the three vertices are collinear (zero area)");
      dropped.push_back(std::uint32_t(k));
      continue;
    }
    check_triangle(v0, v1, v2, [&](const std::string& msg) { throw InputError(where(k), msg); });
  }
  if (dropped.size() == indices.size())
    throw InputError(name, "no triangles (all " + std::to_string(indices.size()) + " are degenerate)");
  return dropped;
}

Mesh assemble_mesh(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
                   std::vector<std::uint32_t> degenerate) {
  return assemble(std::move(vertices), std::move(indices), std::move(degenerate));
}
}  // namespace detail

Mesh make_mesh(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
               const std::string& field, DegeneratePolicy degenerate) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    detail::require_finite(vertices[i], field + ".vertices[" + std::to_string(i) + "]");
  auto where = [&](std::size_t k) { return field + ".triangles[" + std::to_string(k) + "]"; };
  for (std::size_t k = 0; k < indices.size(); ++k)
    for (std::uint32_t i : indices[k])
      if (i >= vertices.size())
        throw InputError(where(k), "vertex index " + std::to_string(i) + " out of range (" +
                                       std::to_string(vertices.size()) + " vertices)");
  std::vector<std::uint32_t> dropped = detail::check_triangles(vertices, indices, degenerate, field + ".triangles", where);
  return assemble(std::move(vertices), std::move(indices), std::move(dropped));
}

Mesh parse_obj(std::istream& in, const std::string& name, DegeneratePolicy degenerate) {
  std::vector<Vec3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> indices;
  std::vector<long> line_of;  // of each triangle, for its errors
  std::string line, tok;
  long lineno = 0;
  auto fail = [&](long at, const std::string& msg) { throw InputError(name + ":" + std::to_string(at), msg); };
  while (std::getline(in, line)) {
    ++lineno;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    if (!(ls >> tok)) continue;  // blank
    if (tok == "v") {
      std::vector<double> xs;
      while (ls >> tok) {
        double x = 0;
        if (!detail::parse_double(tok, x)) fail(lineno, "malformed number '" + tok + "'");
        xs.push_back(x);
      }
      if (xs.size() < 3) fail(lineno, "a vertex needs 3 coordinates, got " + std::to_string(xs.size()));
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(xs[std::size_t(c)])) fail(lineno, "vertex coordinate " + std::to_string(c) + " is not finite");
      if (vertices.size() == UINT32_MAX) fail(lineno, "more than 2^32 - 1 vertices");
      vertices.push_back({xs[0], xs[1], xs[2]});
    } else if (tok == "f") {
      std::vector<std::uint32_t> face;
      while (ls >> tok) {
        // i, i/j, i//k or i/j/k: only i is used; j and k must be integers where present
        std::vector<std::string> parts{""};
        for (char ch : tok) {
          if (ch == '/') parts.emplace_back();
          else parts.back() += ch;
        }
        long idx = 0, other = 0;
        const bool ok = parts.size() <= 3 && detail::parse_long(parts[0], idx) &&
                        (parts.size() < 2 || (parts[1].empty() ? parts.size() == 3 : detail::parse_long(parts[1], other))) &&
                        (parts.size() < 3 || detail::parse_long(parts[2], other));
        if (!ok) fail(lineno, "malformed face vertex '" + tok + "'");
        if (idx == 0) fail(lineno, "vertex index 0 (OBJ indices start at 1; negative ones count back)");
        const long n = long(vertices.size());
        const long v = idx > 0 ? idx - 1 : n + idx;
        if (v < 0 || v >= n)
          fail(lineno, "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(n) +
                           " vertices so far)");
        face.push_back(std::uint32_t(v));
      }
      if (face.size() < 3) fail(lineno, "a face needs at least 3 vertices, got " + std::to_string(face.size()));
      for (std::size_t m = 1; m + 1 < face.size(); ++m) {  // fan; each triangle checked at the end, by its line
        indices.push_back({face[0], face[m], face[m + 1]});
        line_of.push_back(lineno);
      }
    } else if (freeform_surface(tok)) {
      fail(lineno, "free-form surface statement '" + tok + "' is not supported (only polygonal faces 'f')");
    } else if (!ignored_statement(tok)) {
      fail(lineno, "unknown statement '" + detail::shown_token(tok) + "'");
    }
  }
  if (in.bad()) throw InputError(name, "read error");
  std::vector<std::uint32_t> dropped = detail::check_triangles(
      vertices, indices, degenerate, name, [&](std::size_t k) { return name + ":" + std::to_string(line_of[k]); });
  std::vector<long>().swap(line_of);  // not resident while the BVH is built
  return assemble(std::move(vertices), std::move(indices), std::move(dropped));
}

Mesh read_obj(const std::string& path, DegeneratePolicy degenerate) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open file");
  return parse_obj(in, path, degenerate);
}

}  // namespace raycert
