// The OFF, PLY and STL readers (shapes/mesh_io.h) and zero-area triangles in meshes: every
// coordinate exactly as stored (never through float), polygons fanned in file order,
// errors naming the file and the line, element or byte, dropped triangles keeping the
// file's prim numbers in every tier.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/compare.h"
#include "../support/errors.h"
#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/scene.h"
#include "raycert/intersect/mesh.h"
#include "raycert/scene/scene_io.h"
#include "raycert/shapes/mesh_io.h"

namespace raycert {
namespace {

using Tris = std::vector<std::array<std::uint32_t, 3>>;

using test::error_of;

using test::same_bits;

// ---- writers of test files, independent of the readers -------------------------------

template <class T>
void put(std::string& out, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));  // the machine is little-endian (x86-64)
  out.append(b, sizeof(T));
}

// A PLY file of `vs` (property type `vtype`: "float" or "double") and polygonal faces, with
// an extra vertex property (a uchar colour) and an extra element after the faces.
std::string ply_file(const std::string& format, const std::string& vtype, const std::vector<Vec3d>& vs,
                     const std::vector<std::vector<int>>& faces) {
  std::string s = "ply\nformat " + format + " 1.0\ncomment written by the test\nelement vertex " +
                  std::to_string(vs.size()) + "\nproperty " + vtype + " x\nproperty " + vtype + " y\nproperty uchar red\nproperty " +
                  vtype + " z\nelement face " + std::to_string(faces.size()) +
                  "\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const bool big = format == "binary_big_endian";
  if (format == "ascii") {
    char buf[64];
    for (const Vec3d& v : vs) {
      for (int c : {0, 1}) {
        std::snprintf(buf, sizeof buf, "%.17g ", v[c]);
        s += buf;
      }
      std::snprintf(buf, sizeof buf, "7 %.17g\n", v[2]);
      s += buf;
    }
    for (const auto& f : faces) {
      s += std::to_string(f.size());
      for (int i : f) s += " " + std::to_string(i);
      s += "\n";
    }
    s += "0 1\n";
    return s;
  }
  for (const Vec3d& v : vs) {
    auto coord = [&](double x) {
      if (vtype == "float") put(s, float(x), big);
      else put(s, x, big);
    };
    coord(v.x);
    coord(v.y);
    put(s, std::uint8_t(7), big);
    coord(v.z);
  }
  for (const auto& f : faces) {
    put(s, std::uint8_t(f.size()), big);
    for (int i : f) put(s, std::int32_t(i), big);
  }
  put(s, std::int32_t(0), big);
  put(s, std::int32_t(1), big);
  return s;
}

// A binary STL of triangles given by their corners.
std::string stl_binary(const std::vector<std::array<Vec3d, 3>>& tris, std::uint32_t declared) {
  std::string s(80, ' ');
  s.replace(0, 11, "solid-ish: ");  // a binary header may begin like ASCII
  put(s, declared, false);
  for (const auto& t : tris) {
    for (int i = 0; i < 3; ++i) put(s, 0.0f, false);
    for (const Vec3d& v : t)
      for (int i = 0; i < 3; ++i) put(s, float(v[i]), false);
    put(s, std::uint16_t(0), false);
  }
  return s;
}

// The unit square in z = 0 and an apex (0.1 is not a float: any rounding through float shows)
const std::vector<Vec3d> pyramid_vertices{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.1, 0.2, 0.3}};
const std::vector<std::vector<int>> pyramid_faces{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
// the fans (0, m, m + 1) in file order
const Tris pyramid_tris{{0, 3, 2}, {0, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

void expect_vertices(const Mesh& m, const std::vector<Vec3d>& want) {
  ASSERT_EQ(m.vertices.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(m.vertices[i][c], want[i][c])) << i << " " << c << " " << std::hexfloat << m.vertices[i][c] << " " << want[i][c];
}

// ---------------------------------------------------------------------------------------
TEST(MeshFormats, ExtensionPicksTheReader) {
  EXPECT_EQ(mesh_format_of("a/b.OFF"), MeshFormat::off);
  EXPECT_EQ(mesh_format_of("b.Ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_of("b.stl"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_of("b.obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_of("b.json"), std::nullopt);
  EXPECT_EQ(mesh_format_of("dir.ply/b"), std::nullopt);
  EXPECT_EQ(error_of([] { (void)read_mesh_file("x.3ds"); }),
            "x.3ds: unknown mesh format (the extension must be .obj, .off, .ply or .stl)");
  EXPECT_EQ(error_of([] { (void)read_mesh_file("/nonexistent/raycert.ply"); }), "/nonexistent/raycert.ply: cannot open file");
}

TEST(MeshOff, ReadsCommentsColoursAndPolygonsExactly) {
  const std::string text =
      "# a comment\nCOFF\n5 5 8\n\n0 0 0 1 0 0\n1 0 0 1 0 0 # red\n1 1 0 0 1 0\n0 1 0 0 0 1\n"
      "0.1 0.2 0.3 1 1 1\n4 0 3 2 1 255 0 0\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
  const Mesh m = parse_off(text, "p.off");
  expect_vertices(m, pyramid_vertices);
  EXPECT_EQ(m.indices, pyramid_tris);
  EXPECT_NE(m.vertices[4].x, double(float(0.1)));  // strtod's double, not a float's
  // the counts on the header line; hexfloats through strtod
  const Mesh h = parse_off("OFF 3 1 0\n0x1p-3 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "h.off");
  EXPECT_EQ(h.vertices[0].x, 0.125);
}

TEST(MeshOff, ErrorsGiveTheLine) {
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";  // lines 1–5
  const std::pair<std::string, std::string> cases[] = {
      {"", "t.off: empty file (no OFF header)"},
      {"PLY\n", "t.off:1: expected the header 'OFF', got 'PLY'"},
      {"4OFF\n1 0 0\n", "t.off:1: '4OFF': 4-dimensional and n-dimensional OFF are not supported"},
      {"OFF BINARY\n", "t.off:1: binary OFF is not supported"},
      {"OFF\n3 x 0\n", "t.off:2: expected the counts 'vertices faces edges' (integers ≥ 0)"},
      {"OFF\n3 1 0\n0 0 0\n1 0\n", "t.off:4: vertex 1: expected x y z, got 2 values"},
      {"OFF\n3 1 0\n0 0 0\n1 0 zz\n", "t.off:4: vertex 1: malformed number 'zz'"},
      {"OFF\n3 1 0\n0 0 0\n1 0 inf\n", "t.off:4: vertex 1: coordinate 2 is not finite"},
      {"OFF\n3 1 0\n0 0 0\n", "t.off: the file ends after 1 of the 3 vertices the header declares"},
      {head, "t.off: the file ends after 0 of the 1 faces the header declares"},
      {head + "3 0 1 3\n", "t.off:6: face 0: vertex index 3 out of range (3 vertices)"},
      {head + "3 0 1\n", "t.off:6: face 0: declares 3 vertices, the line has 2"},
      {head + "2 0 1\n", "t.off:6: face 0: a face needs at least 3 vertices, got 2"},
      {head + "3 0 1 2 red\n", "t.off:6: face 0: malformed number 'red' after the vertex indices"},
      {head + "3 0 1 2\n3 0 1 2\n", "t.off:7: unexpected content after the 1 faces the header declares ('3')"},
      {"OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "t.off: no triangles"},
  };
  for (const auto& [text, want] : cases) EXPECT_EQ(error_of([&] { (void)parse_off(text, "t.off"); }), want) << text;
}

TEST(MeshPly, EveryFormatAndTypeReadsTheStoredValues) {
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for (const std::string vtype : {"float", "double"}) {
      SCOPED_TRACE(format + " " + vtype);
      const Mesh m = parse_ply(ply_file(format, vtype, pyramid_vertices, pyramid_faces), "p.ply");
      EXPECT_EQ(m.indices, pyramid_tris);
      std::vector<Vec3d> want = pyramid_vertices;
      // binary float data is the float's double; ASCII text and double data are the decimal's double
      if (vtype == "float" && format != "ascii")
        for (Vec3d& v : want)
          // (to_float, not a bare double(float(·)): GCC 12.2's SLP vectorizer at -O2 drops that
          // pair of conversions on x and y in this loop, docs/notes.md)
          for (int c = 0; c < 3; ++c) v[c] = double(to_float(v[c]));
      expect_vertices(m, want);
      if (vtype == "double" || format == "ascii") {
        EXPECT_EQ(m.vertices[4].x, 0.1);
        EXPECT_NE(m.vertices[4].x, double(float(0.1)));
      }
    }
}

TEST(MeshPly, ErrorsNameTheElementTheLineOrTheByte) {
  const std::string good = ply_file("binary_little_endian", "float", pyramid_vertices, pyramid_faces);
  const std::size_t header = good.find("end_header\n") + 11;
  // truncated inside vertex 2's y: 2 vertices of 13 bytes, then x (4 bytes), then 2 bytes of y
  const std::string cut = good.substr(0, header + 2 * 13 + 4 + 2);
  EXPECT_EQ(error_of([&] { (void)parse_ply(cut, "t.ply"); }),
            "t.ply: truncated at byte " + std::to_string(cut.size()) + ": vertex 2, property 'y' needs 4 bytes at byte " +
                std::to_string(header + 2 * 13 + 4));
  EXPECT_EQ(error_of([&] { (void)parse_ply(good + "x", "t.ply"); }),
            "t.ply: 1 bytes after the last element (at byte " + std::to_string(good.size()) + ")");
  const std::string ascii = ply_file("ascii", "double", pyramid_vertices, pyramid_faces);
  const std::size_t body_line = 15;  // the header has 14 lines
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = ascii;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::pair<std::string, std::string> cases[] = {
      {with("ply\n", "plx\n"), "t.ply:1: expected 'ply' (not a PLY file)"},
      {with("format ascii 1.0", "format ebcdic 1.0"), "t.ply:2: unknown format 'ebcdic'"},
      {with("property uchar red", "property colour red"), "t.ply:7: unknown property type 'colour'"},
      {with("end_header\n", "end_header_\n"), "t.ply:14: unknown header line 'end_header_'"},
      {with("element face 5", "element face 0"),
       // the edge element reads the first face's "4 0"
       "t.ply:" + std::to_string(body_line + 5) + ": unexpected content after the last element ('3')"},
      {with("\n4 0 3 2 1\n", "\n4 0 3 2 9\n"),
       "t.ply:" + std::to_string(body_line + 5) + ": face 0: vertex index 9 out of range (5 vertices)"},
      {with("\n4 0 3 2 1\n", "\n2 0 3\n"), "t.ply:" + std::to_string(body_line + 5) + ": face 0: a face needs at least 3 vertices, got 2"},
      {with("\n4 0 3 2 1\n", "\n4 0 3 2 1.5\n"),
       "t.ply:" + std::to_string(body_line + 5) + ": face 0, property 'vertex_indices' (item 3): expected an integer, got '1.5'"},
      {with(" 7 ", " 300 "), "t.ply:" + std::to_string(body_line) + ": vertex 0, property 'red': 300 is out of the range of its type"},
      {with("0 1\n", ""), "t.ply: the file ends in edge 0, property 'vertex1'"},
  };
  for (const auto& [text, want] : cases) EXPECT_EQ(error_of([&] { (void)parse_ply(text, "t.ply"); }), want) << text;
  EXPECT_EQ(error_of([&] { (void)parse_ply(ascii.substr(0, ascii.find("end_header")), "t.ply"); }),
            "t.ply: the header has no end_header");
  // a point cloud
  EXPECT_EQ(error_of([&] { (void)parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                           "property float z\nend_header\n0 0 0\n", "t.ply"); }),
            "t.ply: no element 'face' (a point cloud has no triangles)");
}

TEST(MeshStl, BinaryAndAsciiWeldEqualCorners) {
  // a tetrahedron; −0 and +0 are one point
  const Vec3d a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0.25, 0.5, 1}, a_neg{-0.0, 0, -0.0};
  const std::vector<std::array<Vec3d, 3>> tris{{a, c, b}, {a_neg, b, d}, {b, c, d}, {c, a, d}};
  const Mesh m = parse_stl(stl_binary(tris, 4), "t.stl");
  expect_vertices(m, {a, c, b, d});
  EXPECT_EQ(m.indices, (Tris{{0, 1, 2}, {0, 2, 3}, {2, 1, 3}, {1, 0, 3}}));
  std::string text = "solid tet\n";
  for (const auto& t : tris) {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (const Vec3d& v : t) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "   vertex %.17g %.17g %.17g\n", v.x, v.y, v.z);
      text += buf;
    }
    text += "  endloop\n endfacet\n";
  }
  text += "endsolid tet\n";
  const Mesh t = parse_stl(text, "t.stl");
  EXPECT_EQ(t.indices, m.indices);
  expect_vertices(t, {a, c, b, d});
  // ASCII keeps the decimal's double
  const std::string point1 = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0.1 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                             "endloop\nendfacet\nendsolid s\n";
  EXPECT_EQ(parse_stl(point1, "p.stl").vertices[0].x, 0.1);
}

TEST(MeshStl, ErrorsNameTheByteOrTheLine) {
  const Vec3d a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const std::string two = stl_binary({{a, b, c}, {a, c, b}}, 2);
  ASSERT_EQ(two.size(), 184U);
  EXPECT_EQ(error_of([&] { (void)parse_stl(two.substr(0, 150), "t.stl"); }),
            "t.stl: truncated at byte 150: the binary STL header declares 2 triangles, which need 84 + 50·2 = 184 bytes");
  EXPECT_EQ(error_of([&] { (void)parse_stl(two + std::string(50, '\0'), "t.stl"); }),
            "t.stl: the binary STL header declares 2 triangles (84 + 50·2 = 184 bytes), the file has 234 bytes");
  EXPECT_EQ(error_of([&] { (void)parse_stl(std::string(40, '\x01'), "t.stl"); }),
            "t.stl: truncated at byte 40: a binary STL needs an 84-byte header (and the file does not begin with 'solid')");
  std::string bad = two;
  const float inf = INFINITY;
  std::memcpy(bad.data() + 84 + 50 + 12 + 12 + 8, &inf, 4);  // facet 1, vertex 1, z
  EXPECT_EQ(error_of([&] { (void)parse_stl(bad, "t.stl"); }),
            "t.stl: facet 1 (byte 134): vertex 1 coordinate 2 is not finite");
  const std::string f = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
       "t.stl:6: a facet needs at least 3 vertices, got 2"},
      {f + "vertex 0 1\n", "t.stl:6: expected 'vertex x y z'"},
      {f + "vertex 0 1 q\n", "t.stl:6: malformed number 'q'"},
      {f + "vertex 0 1 0\nendloop\nendsolid s\n", "t.stl:8: expected 'endfacet', got 'endsolid'"},
      {f + "vertex 0 1 0\nendloop\nendfacet\n", "t.stl: the file ends inside a solid (no 'endsolid')"},
      {"solid s\nfacet 0 0 1\n", "t.stl:2: expected 'facet normal nx ny nz'"},
      {"solid s\nendsolid s\nnot stl\n", "t.stl:3: expected 'solid', got 'not'"},
      {"solid s\nendsolid s\n", "t.stl: no triangles"},
  };
  for (const auto& [text, want] : cases) EXPECT_EQ(error_of([&] { (void)parse_stl(text, "t.stl"); }), want) << text;
}

// ---------------------------------------------------------------------------------------
// Zero-area triangles

// Two unit squares (z = 1 and z = 3) of two triangles each, with zero-area triangles in
// between in the file: a repeated vertex and three collinear points on the near square's
// diagonal.
struct WithDegenerate {
  std::vector<Vec3d> v{{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}, {1, 1, 1},
                       {0, 0, 3}, {2, 0, 3}, {2, 2, 3}, {0, 2, 3}};
  Tris t{{5, 6, 7}, {0, 0, 1}, {5, 7, 8}, {0, 4, 2}, {0, 1, 2}, {0, 2, 3}};
};

TEST(MeshDegenerate, DroppedTrianglesKeepTheFilesPrimsInEveryTier) {
  const WithDegenerate w;
  const Mesh m = make_mesh(w.v, w.t);
  EXPECT_EQ(m.degenerate, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(m.triangle_count(), 6U);
  EXPECT_EQ(degenerate_report(m, "w.off"), "w.off: dropped 2 degenerate (zero-area) triangles of 6: 1, 3");
  EXPECT_TRUE(m.is_degenerate(3));
  EXPECT_FALSE(m.is_degenerate(4));
  const fast::MeshT<double> f = fast::prepare<double>(m);
  const Query q{Mode::first, out::t};
  // through the near square's diagonal, where the collinear triangle 3 lies, and beside it
  const Ray diagonal{{0.5, 0.5, 0}, {0, 0, 1}};
  const Ray inside{{1.5, 0.5, 0}, {0, 0, 1}};
  const Ray far_only{{1.5, 0.5, 2}, {0, 0, 1}};
  const std::pair<Ray, std::vector<long>> cases[] = {{diagonal, {4, 5}}, {inside, {4}}, {far_only, {0}}};
  for (const auto& [r, prims] : cases) {
    long p[4] = {-1, -1, -1, -1};
    const auto h0 = fast::intersect(f, r, q, &p[0]);
    const auto h1 = robust::intersect(m, r, q, &p[1]);
    const auto h2 = certified::intersect(m, r, q, nullptr, &p[2]);
    const auto h3 = exact::intersect_exact(m, r, q, &p[3]);
    ASSERT_TRUE(h0 && h1 && h2 && h3);
    for (long x : p) EXPECT_NE(std::find(prims.begin(), prims.end(), x), prims.end()) << x;
    EXPECT_EQ(h3->hit.t, 1);
    EXPECT_EQ(h2->t, h3->hit.t);
  }
  // every crossing list names file prims, none a dropped one
  for (const auto& e : certified::crossings(m, diagonal, Query{Mode::all, out::t}).events)
    EXPECT_FALSE(m.is_degenerate(std::size_t(e.prim)));
  for (const auto& e : exact::crossings(m, inside, Query{Mode::all, out::t}).events) EXPECT_TRUE(e.prim == 4 || e.prim == 0);
}

TEST(MeshDegenerate, TheErrorPolicyRefusesWithThePosition) {
  const WithDegenerate w;
  EXPECT_EQ(error_of([&] { (void)make_mesh(w.v, w.t, "mesh", DegeneratePolicy::error); }),
            "mesh.triangles[1]: the three vertices are collinear (zero area)");
  EXPECT_EQ(error_of([&] { (void)make_mesh({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {{0, 1, 2}, {2, 1, 0}}); }),
            "mesh.triangles: no triangles (all 2 are degenerate)");
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 2\n3 0 1 3\n";
  EXPECT_EQ(parse_off(off, "d.off").degenerate, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(error_of([&] { (void)parse_off(off, "d.off", DegeneratePolicy::error); }),
            "d.off:8: the three vertices are collinear (zero area)");
  const std::string ply = ply_file("binary_little_endian", "double", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}},
                                   {{0, 1, 2}, {0, 1, 3}});
  EXPECT_EQ(error_of([&] { (void)parse_ply(ply, "d.ply", DegeneratePolicy::error); }),
            "d.ply: face 1: the three vertices are collinear (zero area)");
  const std::string stl = stl_binary({{Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}}, {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{2, 0, 0}}}, 2);
  EXPECT_EQ(parse_stl(stl, "d.stl").degenerate, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(error_of([&] { (void)parse_stl(stl, "d.stl", DegeneratePolicy::error); }),
            "d.stl: facet 1 (byte 134): the three vertices are collinear (zero area)");
  std::istringstream obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(error_of([&] { (void)parse_obj(obj, "d.obj", DegeneratePolicy::error); }),
            "d.obj:6: the three vertices are collinear (zero area)");
}

// A closed mesh with zero-area triangles along its edges leaks nowhere: the neighbours'
// edges hold the segments.
TEST(MeshDegenerate, AClosedMeshWithZeroAreaTrianglesOnItsEdgesDoesNotLeak) {
  // the octahedron, with a collinear triangle on each of its 12 edges (corners, midpoint)
  std::vector<Vec3d> v{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Tris t;
  for (std::uint32_t x : {0u, 1u})
    for (std::uint32_t y : {2u, 3u})
      for (std::uint32_t z : {4u, 5u}) t.push_back({x, y, z});
  const std::size_t faces = t.size();
  for (std::size_t k = 0; k < faces; ++k)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[k][std::size_t(e)], b = t[k][std::size_t((e + 1) % 3)];
      v.push_back(0.5 * (v[a] + v[b]));
      t.push_back({a, std::uint32_t(v.size() - 1), b});
    }
  const Mesh m = make_mesh(v, t);
  EXPECT_EQ(m.degenerate.size(), 24U);
  // rays from the centre through every edge's midpoint and every vertex
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Ray r{{0, 0, 0}, v[i]};
    const auto c = certified::intersect(m, r, Query{Mode::first, out::t});
    const auto x = exact::intersect_exact(m, r, Query{Mode::first, out::t});
    const auto rb = robust::intersect(m, r, Query{Mode::first, out::t});
    ASSERT_TRUE(c && x && rb) << i;
    EXPECT_EQ(x->hit.t, 1) << i;
    EXPECT_EQ(c->t, 1) << i;
    EXPECT_LE(std::abs(rb->t - 1), rb->t_err) << i;
  }
}

// ---------------------------------------------------------------------------------------
// Scenes and the command's --scene

TEST(MeshFiles, SceneFileFieldAndDirectFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "raycert_mesh_io_test";
  std::filesystem::create_directories(dir);
  const std::string ply = (dir / "p.ply").string();
  std::ofstream(ply, std::ios::binary) << ply_file("binary_big_endian", "double", pyramid_vertices, pyramid_faces);
  const std::string off = (dir / "d.off").string();
  std::ofstream(off) << "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 3\n3 0 1 2\n";
  auto scene = [&](const std::string& object) {
    const std::string path = (dir / "s.json").string();
    std::ofstream(path) << R"({"raycert_scene": 1, "objects": [)" + object + "]}";
    return path;
  };
  const Scene s = exact::read_scene_file(scene(R"({"id": "m", "type": "mesh", "file": "p.ply"})"));
  ASSERT_EQ(s.objects.size(), 1U);
  EXPECT_EQ(std::get<Mesh>(s.objects[0].shape).indices, pyramid_tris);
  EXPECT_EQ(std::get<Mesh>(exact::read_scene_file(ply).objects[0].shape).indices, pyramid_tris);
  EXPECT_EQ(std::get<Mesh>(exact::read_scene_file(off).objects[0].shape).degenerate, (std::vector<std::uint32_t>{0}));
  const std::string refused = error_of([&] {
    (void)exact::read_scene_file(scene(R"({"id": "m", "type": "mesh", "file": "d.off", "degenerate": "error"})"));
  });
  EXPECT_NE(refused.find("objects[0].file: " + off + ":7: the three vertices are collinear (zero area)"), std::string::npos)
      << refused;
  const std::string inline_refused = error_of([&] {
    (void)exact::read_scene_file(scene(R"({"id": "m", "type": "mesh", "degenerate": "error", "vertices": [[0,0,0],[1,0,0],[2,0,0]], "triangles": [[0,1,2]]})"));
  });
  EXPECT_NE(inline_refused.find("collinear"), std::string::npos) << inline_refused;
  EXPECT_NE(error_of([&] { (void)exact::read_scene_file(scene(R"({"id": "m", "type": "mesh", "file": "p.ply", "degenerate": "maybe"})")); })
                .find(R"(objects[0].degenerate: expected "drop" or "error")"),
            std::string::npos);
  EXPECT_NE(error_of([&] { (void)exact::read_scene_file(scene(R"({"id": "m", "type": "mesh", "file": "p.ply", "obj": "p.obj"})")); })
                .find("give either 'file' or 'obj', not both"),
            std::string::npos);
  EXPECT_NE(error_of([&] { (void)exact::read_scene_file(scene(R"({"id": "m", "type": "mesh", "file": "p.3ds"})")); })
                .find("unknown mesh format of 'p.3ds'"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace raycert
