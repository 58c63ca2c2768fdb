#include "raycert/shapes/mesh.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "raycert/core/error.h"
#include "raycert/shapes/validate_impl.h"

namespace raycert {
namespace {

// The message of an InputError without its "field: " prefix.
std::string message_of(const InputError& e) {
  const std::string w = e.what();
  return w.size() > e.field().size() + 2 ? w.substr(e.field().size() + 2) : w;
}

// The BVH from vertices and triangles that have been checked (finite vertices, indices
// in range, no collinear triangle).
Mesh assemble(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices) {
  Mesh m;
  m.vertices = std::move(vertices);
  m.indices = std::move(indices);
  m.vertices.shrink_to_fit();  // a reader's push_back leaves up to twice the size
  m.indices.shrink_to_fit();
  std::vector<Aabb> boxes;
  boxes.reserve(m.indices.size());
  for (std::size_t k = 0; k < m.indices.size(); ++k) boxes.push_back(bounds(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2)));
  // the boxes are freed before the nodes are allocated: they are never resident together
  m.bvh = build_bvh(std::move(boxes), [&](std::uint32_t k) { return bounds(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2)); });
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

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);  // accepts hexfloat, inf, nan; overflow gives ±inf
  return end == s.c_str() + s.size();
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

// A keyword as it appears in a message: at most 32 bytes of it.
std::string shown_keyword(const std::string& k) { return k.size() <= 32 ? k : k.substr(0, 32) + "..."; }

bool parse_long(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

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

Mesh make_mesh(std::vector<Vec3d> vertices, std::vector<std::array<std::uint32_t, 3>> indices,
               const std::string& field) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    detail::require_finite(vertices[i], field + ".vertices[" + std::to_string(i) + "]");
  if (indices.empty()) throw InputError(field + ".triangles", "no triangles");
  if (indices.size() > UINT32_MAX) throw InputError(field + ".triangles", "more than 2^32 - 1 triangles");
  for (std::size_t k = 0; k < indices.size(); ++k) {
    auto fail = [&](const std::string& msg) { throw InputError(field + ".triangles[" + std::to_string(k) + "]", msg); };
    for (std::uint32_t i : indices[k])
      if (i >= vertices.size())
        fail("vertex index " + std::to_string(i) + " out of range (" + std::to_string(vertices.size()) + " vertices)");
    const auto& ix = indices[k];
    check_triangle(vertices[ix[0]], vertices[ix[1]], vertices[ix[2]], fail);
  }
  return assemble(std::move(vertices), std::move(indices));
}

Mesh parse_obj(std::istream& in, const std::string& name) {
  std::vector<Vec3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> indices;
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
        if (!parse_double(tok, x)) fail(lineno, "malformed number '" + tok + "'");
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
        const bool ok = parts.size() <= 3 && parse_long(parts[0], idx) &&
                        (parts.size() < 2 || (parts[1].empty() ? parts.size() == 3 : parse_long(parts[1], other))) &&
                        (parts.size() < 3 || parse_long(parts[2], other));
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
      for (std::size_t m = 1; m + 1 < face.size(); ++m) {  // fan, each triangle checked here (its line is known)
        check_triangle(vertices[face[0]], vertices[face[m]], vertices[face[m + 1]],
                       [&](const std::string& msg) { fail(lineno, msg); });
        indices.push_back({face[0], face[m], face[m + 1]});
      }
    } else if (freeform_surface(tok)) {
      fail(lineno, "free-form surface statement '" + tok + "' is not supported (only polygonal faces 'f')");
    } else if (!ignored_statement(tok)) {
      fail(lineno, "unknown statement '" + shown_keyword(tok) + "'");
    }
  }
  if (in.bad()) throw InputError(name, "read error");
  if (indices.empty()) throw InputError(name, "no triangles");
  if (indices.size() > UINT32_MAX) throw InputError(name, "more than 2^32 - 1 triangles");
  return assemble(std::move(vertices), std::move(indices));
}

Mesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open file");
  return parse_obj(in, path);
}

}  // namespace raycert
