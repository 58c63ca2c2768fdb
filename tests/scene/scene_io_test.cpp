// The scene reader, the rays reader and the CSV writers (src/raycert/scene/scene_io.h).
// Expected positions are computed from the test's own text (pos_of), never typed in.
#include "raycert/scene/scene_io.h"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <unistd.h>

#include "raycert/core/error.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/trace.h"

namespace raycert {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

Scene parse(const std::string& text) {
  std::istringstream in(text);
  return read_scene(in, "scene.json");
}

// The message of the InputError that reading `text` throws ("" and a test failure if none).
std::string scene_error(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

// "line:col" (1-based, bytes) of the n-th occurrence of needle in text.
std::string pos_of(const std::string& text, const std::string& needle, int n = 1) {
  std::size_t at = std::string::npos;
  for (int i = 0; i < n; ++i) {
    at = text.find(needle, at == std::string::npos ? 0 : at + 1);
    if (at == std::string::npos) {
      ADD_FAILURE() << "needle '" << needle << "' #" << n << " not in the text";
      return "?";
    }
  }
  const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
  long line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  const std::size_t col = line_start == std::string::npos || at == 0 ? at + 1 : at - line_start;
  return std::to_string(line) + ":" + std::to_string(col);
}

// The text after the end of the input: where "unexpected end of input" points.
std::string pos_after_end(const std::string& text) {
  long line = 1, col = 1;
  for (const char c : text) {
    if (c == '\n') ++line, col = 1;
    else ++col;
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

std::string wrap(const std::string& objects) { return "{\"raycert_scene\": 1, \"objects\": [" + objects + "]}"; }

// --------------------------------------------------------------------------------------
// scene: good input
// --------------------------------------------------------------------------------------

TEST(scene_io_json, ReadsAGoodScene) {
  const std::string text = R"({
  "raycert_scene": 1,
  "objects": [
    {"id": "floor", "type": "plane", "normal": [0, 0, 1], "d": -0,
     "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0]},
    {"id": "wall", "type": "plane", "normal": [1, 0, 0], "d": "0x1.8p+1"},
    {"id": "tri", "type": "triangle", "vertices": [[0, 0, 1], [4, 0, 1], [0, 4, 1]]},
    {"id": "quad", "type": "parallelogram", "origin": [0.1, 0, 2], "u": [1, 0, 0], "v": [0, 1e-3, 0]}
  ]
})";
  const Scene s = parse(text);
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].id, "floor");
  EXPECT_EQ(s.objects[3].id, "quad");

  const auto& floor = std::get<Plane>(s.objects[0].shape);
  EXPECT_EQ(floor.normal, (Vec3d{0, 0, 1}));
  EXPECT_TRUE(std::signbit(floor.d)) << "-0 keeps its sign";
  ASSERT_TRUE(floor.frame.has_value());
  EXPECT_EQ(floor.frame->v, (Vec3d{0, 1, 0}));

  const auto& wall = std::get<Plane>(s.objects[1].shape);
  EXPECT_EQ(wall.d, 3.0);
  EXPECT_FALSE(wall.frame.has_value());

  const auto& tri = std::get<Triangle>(s.objects[2].shape);
  EXPECT_EQ(tri.v0, (Vec3d{0, 0, 1}));
  EXPECT_EQ(tri.v1, (Vec3d{4, 0, 1}));
  EXPECT_EQ(tri.v2, (Vec3d{0, 4, 1}));

  const auto& quad = std::get<Parallelogram>(s.objects[3].shape);
  EXPECT_EQ(bits(quad.v0.x), bits(std::strtod("0.1", nullptr)));
  EXPECT_EQ(bits(quad.e2.y), bits(std::strtod("1e-3", nullptr)));
}

TEST(scene_io_json, EmptyObjectListIsAScene) {
  EXPECT_TRUE(parse(wrap("")).objects.empty());
}

TEST(scene_io_json, HexfloatStringsReadExactly) {
  struct Case {
    const char* text;
    double value;
  };
  const Case cases[] = {
      {"0x1.8p+1", 3.0},
      {"-0x1p-1074", -std::numeric_limits<double>::denorm_min()},
      {"0x1p-1074", std::numeric_limits<double>::denorm_min()},
      {"0x1.fffffffffffffp+1023", DBL_MAX},
      {"0x1p-1022", DBL_MIN},
      {"0x0.fffffffffffffp-1022", DBL_MIN - std::numeric_limits<double>::denorm_min()},
      {"0x1.999999999999ap-4", 0.1},
      {"-0x0p+0", -0.0},
      {"0X1P+0", 1.0},
  };
  for (const Case& c : cases) {
    const Scene s = parse(wrap(std::string(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": ")") + c.text +
                               "\"}"));
    EXPECT_EQ(bits(std::get<Plane>(s.objects[0].shape).d), bits(c.value)) << c.text;
  }
}

TEST(scene_io_json, JsonNumbersRoundToNearest) {
  // 2^53 + 1 is not a double: the integer path rounds like strtod (to even, 2^53).
  const Scene s = parse(wrap(R"({"id": "t", "type": "triangle", "vertices":
      [[9007199254740993, 0, 0], [18446744073709551615, 0, 1], [0, 123456789012345678901234567890, 0]]})"));
  const auto& t = std::get<Triangle>(s.objects[0].shape);
  EXPECT_EQ(t.v0.x, 9007199254740992.0);
  EXPECT_EQ(bits(t.v1.x), bits(std::strtod("18446744073709551615", nullptr)));
  EXPECT_EQ(bits(t.v2.y), bits(std::strtod("123456789012345678901234567890", nullptr)));
}

TEST(scene_io_json, OrderOfFieldsDoesNotMatter) {
  const Scene s = parse(R"({"objects": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "type": "triangle", "id": "x"}],
                            "raycert_scene": 1})");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].id, "x");
}

TEST(scene_io_json, PolyhedralTypesAndTransforms) {
  const Scene s = parse(R"({"raycert_scene": 1, "objects": [
    {"id": "f", "type": "parallel_planes", "normal": [0, 0, 2], "d": [-1, "0x1.8p+1", 4]},
    {"id": "c", "type": "convex_polyhedron", "planes": [[1, 0, 0, -1], [-1, 0, 0, -1], [0, 1, 1, -2]]},
    {"id": "b", "type": "box", "min": [-1, -2, -3], "max": [1, 2, 3],
     "transform": [[2, 0, 0, 1], [0, 1, 0.5, 0], [0, 0, 3, -1], [0, 0, 0, 1]]},
    {"id": "t", "type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
     "transform": [1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1]}]})");
  ASSERT_EQ(s.objects.size(), 4u);
  const auto& f = std::get<ParallelPlanes>(s.objects[0].shape);
  EXPECT_EQ(f.d, (std::vector<double>{-1, 3, 4}));
  EXPECT_EQ(f.normal.z, 2);
  const auto& c = std::get<ConvexPolyhedron>(s.objects[1].shape);
  ASSERT_EQ(c.planes.size(), 3u);
  EXPECT_EQ(c.planes[2].n.y, 1);
  EXPECT_EQ(c.planes[2].d, -2);
  const auto& b = std::get<Box>(s.objects[2].shape);
  EXPECT_EQ(b.max.z, 3);
  ASSERT_TRUE(s.objects[2].transform);
  EXPECT_EQ(s.objects[2].transform->a(1, 2), 0.5);
  EXPECT_EQ(s.objects[2].transform->a(2, 3), -1);
  EXPECT_FALSE(s.objects[1].transform);
  ASSERT_TRUE(s.objects[3].transform);
  EXPECT_EQ(s.objects[3].transform->ai(0, 3), -5) << "the inverse's translation";
}

TEST(scene_io_json, PolygonsAndMeshesInlineAndFromObj) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("raycert_scene_io_" + std::to_string(::getpid()));
  fs::create_directories(dir / "models");
  {
    std::ofstream obj(dir / "models" / "quad.obj");
    obj << "# two triangles\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    std::ofstream bad(dir / "models" / "bad.obj");
    bad << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n";
  }
  const std::string text = R"({"raycert_scene": 1, "objects": [
    {"id": "L", "type": "polygon", "vertices": [[0, 0, 1], [2, 0, 1], [2, 1, 1], [1, 1, 1], [1, 2, 1], [0, 2, 1]]},
    {"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
     "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]},
    {"id": "q", "type": "mesh", "obj": "models/quad.obj"}]})";
  {
    std::ofstream f(dir / "scene.json");
    f << text;
  }
  std::ifstream in(dir / "scene.json");
  const Scene s = read_scene(in, (dir / "scene.json").string());
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(std::get<Polygon>(s.objects[0].shape).vertices.size(), 6u);
  EXPECT_EQ(std::get<Mesh>(s.objects[1].shape).triangle_count(), 4u);
  EXPECT_EQ(std::get<Mesh>(s.objects[2].shape).triangle_count(), 2u) << "a quad face is fanned";
  EXPECT_EQ(std::string(shape_type_name(s.objects[2].shape)), "mesh");

  // an OBJ error gives the scene position and the OBJ line
  const std::string bad_text = R"({"raycert_scene": 1, "objects": [{"id": "b", "type": "mesh", "obj": "models/bad.obj"}]})";
  {
    std::ofstream f(dir / "bad.json");
    f << bad_text;
  }
  std::ifstream bin(dir / "bad.json");
  try {
    (void)read_scene(bin, (dir / "bad.json").string());
    ADD_FAILURE() << "a bad OBJ index was accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("bad.json:" + pos_of(bad_text, "\"models/bad.obj\"") + ": objects[0].obj: "), std::string::npos) << w;
    EXPECT_NE(w.find("bad.obj:4"), std::string::npos) << w;
  }
  fs::remove_all(dir);
}

TEST(scene_io_json, PolygonAndMeshErrorsAreLocated) {
  const std::string self = wrap(R"({"id": "bow", "type": "polygon", "vertices": [[0, 0, 0], [4, 0, 0], [4, 3, 0], [1, -1, 0], [0, 3, 0]]})");
  EXPECT_NE(scene_error(self).find("objects[0].vertices"), std::string::npos);
  EXPECT_NE(scene_error(self).find("intersect"), std::string::npos) << scene_error(self);
  const std::string index = wrap(R"({"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "triangles": [[0, 1, 2], [0, 1, 3]]})");
  EXPECT_EQ(scene_error(index).rfind("scene.json:" + pos_of(index, "[0, 1, 3]") + ": objects[0].triangles[1]: ", 0), 0u)
      << scene_error(index);
  const std::string negative = wrap(R"({"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "triangles": [[0, -1, 2]]})");
  EXPECT_NE(scene_error(negative).find("objects[0].triangles[0][1]: expected a vertex index"), std::string::npos)
      << scene_error(negative);
  const std::string moved = wrap(R"({"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "triangles": [[0, 1, 2]], "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})");
  const Scene ms = parse(moved);  // a transform on a mesh is accepted
  ASSERT_TRUE(ms.objects[0].transform);
  EXPECT_EQ(std::get<Mesh>(ms.objects[0].shape).triangle_count(), 1u);
}

TEST(scene_io_json, QuadricsSphereAndRevolutionQuadric) {
  const Scene s = parse(R"({"raycert_scene": 1, "objects": [
    {"id": "q", "type": "quadric", "q": [1, 0, 0, 0,  0, 2, 0, 0.5,  0, 0, -1, 0,  0, 0.5, 0, -3]},
    {"id": "r", "type": "revolution_quadric", "a": -1, "b": 3, "c": -2},
    {"id": "s", "type": "sphere", "center": [1, 2, 3], "radius": "0x1.8p+0", "pole": [0, 1, 0], "equator": [0, 0, 2]}]})");
  ASSERT_EQ(s.objects.size(), 3u);
  const auto& q = std::get<Quadric>(s.objects[0].shape);
  EXPECT_EQ(q.at(1, 3), 0.5);
  EXPECT_EQ(q.at(3, 1), 0.5);
  EXPECT_EQ(q.at(2, 2), -1);
  EXPECT_EQ(q.at(3, 3), -3);
  // x² + y² − z² + 3z − 2 = 0: a = −1 on z², b/2 = 1.5 in (2, 3), c in (3, 3)
  const auto& r = std::get<Quadric>(s.objects[1].shape);
  EXPECT_EQ(r.at(0, 0), 1);
  EXPECT_EQ(r.at(2, 2), -1);
  EXPECT_EQ(r.at(2, 3), 1.5);
  EXPECT_EQ(r.at(3, 3), -2);
  const auto& sp = std::get<Sphere>(s.objects[2].shape);
  EXPECT_EQ(sp.radius, 1.5);
  EXPECT_EQ(sp.equator.z, 2);
}

TEST(scene_io_json, CylinderAndConeWithAndWithoutCaps) {
  const Scene s = parse(R"({"raycert_scene": 1, "objects": [
    {"id": "c", "type": "cylinder"},
    {"id": "d", "type": "cylinder", "zmin": -1, "zmax": "0x1.8p+1"},
    {"id": "k", "type": "cone", "zmin": 0},
    {"id": "l", "type": "cone", "zmin": "-inf", "zmax": 2, "transform": [2,0,0,0, 0,2,0,0, 0,0,1,0, 0,0,0,1]}]})");
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_TRUE(std::isinf(std::get<Cylinder>(s.objects[0].shape).zmin));
  EXPECT_TRUE(std::isinf(std::get<Cylinder>(s.objects[0].shape).zmax));
  EXPECT_EQ(std::get<Cylinder>(s.objects[1].shape).zmax, 3.0);
  EXPECT_EQ(std::get<Cone>(s.objects[2].shape).zmin, 0.0);
  EXPECT_TRUE(std::isinf(std::get<Cone>(s.objects[2].shape).zmax));
  EXPECT_EQ(std::get<Cone>(s.objects[3].shape).zmax, 2.0);
  EXPECT_TRUE(s.objects[3].transform);
}

TEST(scene_io_json, ShapeCheckErrorsAreLocated) {
  const std::string text = R"({"raycert_scene": 1, "objects": [
    {"id": "ok", "type": "box", "min": [0, 0, 0], "max": [1, 1, 1]},
    {"id": "empty", "type": "convex_polyhedron", "planes": [[1, 0, 0, 0], [-1, 0, 0, 1]]}]})";
  std::istringstream in(text);
  try {
    (void)read_scene(in, "scene.json", [](const Shape& sh, const std::string& path) {
      if (const auto* p = std::get_if<ConvexPolyhedron>(&sh)) exact::check_nonempty(*p, path);
    });
    ADD_FAILURE() << "the empty polyhedron was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("scene.json:" + pos_of(text, "[[1, 0") + ": objects[1].planes: ", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("empty polyhedron"), std::string::npos) << e.what();
  }
}

// --------------------------------------------------------------------------------------
// scene: bad input names the file, the position and the path
// --------------------------------------------------------------------------------------

struct BadScene {
  const char* name;
  std::string text;
  std::string needle;  // where the error points ("" = 1:1; "<end>" = after the last byte)
  int occurrence;
  std::string path;     // "" at the root
  std::string message;  // a fragment of the message
};

std::vector<BadScene> bad_scenes() {
  const std::string tri = R"("id": "t", "type": "triangle", )";
  return {
      {"short vector", wrap("{" + tri + R"("vertices": [[0, 0, 0], [1, 0], [0, 1, 0]]})"), "[1, 0]", 1,
       "objects[0].vertices[1]", "expected 3 numbers"},
      {"two vertices", wrap("{" + tri + R"("vertices": [[0, 0, 0], [1, 0, 0]]})"), "[[", 1, "objects[0].vertices",
       "expected 3 points"},
      {"not a number", wrap("{" + tri + R"("vertices": [[0, 0, 0], [1, 0, true], [0, 1, 0]]})"), "true", 1,
       "objects[0].vertices[1][2]", "expected a number"},
      {"collinear", wrap("{" + tri + R"("vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]})"), "[[", 1,
       "objects[0].vertices", "collinear"},
      {"nan vertex", wrap("{" + tri + R"("vertices": [[0, 0, 0], [1, "nan", 1], [2, 2, 0]]})"), "[1, \"nan\"", 1,
       "objects[0].vertices[1]", "not finite"},
      {"inf d", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": "-inf"})"), "\"-inf\"", 1,
       "objects[0].d", "not finite"},
      {"zero normal", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 0], "d": 0})"), "[0, 0, 0]", 1,
       "objects[0].normal", "zero normal"},
      {"parallel frame", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "origin": [0, 0, 0], "u": [1, 0, 0], "v": [2, 0, 0]})"), "[1, 0, 0]", 1, "objects[0].u", "parallel"},
      {"partial frame", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0, "u": [1, 0, 0]})"),
       "{\"id\"", 1, "objects[0]", "missing origin, v"},
      {"parallel parallelogram", wrap(R"({"id": "q", "type": "parallelogram", "origin": [0, 0, 0],
          "u": [1, 2, 3], "v": [-2, -4, -6]})"), "[1, 2, 3]", 1, "objects[0].u", "parallel"},
      {"decimal in a string", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": "1.5"})"), "\"1.5\"", 1,
       "objects[0].d", "hexfloat"},
      {"bad hexfloat", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": "0x1.8q"})"), "\"0x1.8q\"", 1,
       "objects[0].d", "not a number"},
      {"hexfloat overflow", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": "0x1p+99999"})"),
       "\"0x1p", 1, "objects[0].d", "out of range"},
      {"json overflow", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 1e400})"), "1e400", 1,
       "objects[0].d", "number overflow"},
      {"implicit expr syntax", wrap(R"({"id": "s", "type": "implicit", "expr": "x + (y", "bounds": {"min": [0, 0, 0], "max": [1, 1, 1]}})"),
       "\"x + (y\"", 1, "objects[0].expr", "column 7: expected ')' to close the '(' at column 5"},
      {"implicit unknown name", wrap(R"({"id": "s", "type": "implicit", "expr": "x + b", "params": {"a": 1}, "bounds": {"min": [0, 0, 0], "max": [1, 1, 1]}})"),
       "\"x + b\"", 1, "objects[0].expr", "column 5: unknown name 'b'"},
      {"implicit without bounds", wrap(R"({"id": "s", "type": "implicit", "expr": "x"})"),
       "{\"id\": \"s\"", 1, "objects[0]", "missing field 'bounds'"},
      {"implicit empty box", wrap(R"({"id": "s", "type": "implicit", "expr": "x", "bounds": {"min": [2, 0, 0], "max": [1, 1, 1]}})"),
       "{\"min\"", 1, "objects[0].bounds", "min[0] is greater than max[0]"},
      {"implicit param not a number", wrap(R"({"id": "s", "type": "implicit", "expr": "a*x", "params": {"a": "zz"}, "bounds": {"min": [0, 0, 0], "max": [1, 1, 1]}})"),
       "\"zz\"", 1, "objects[0].params.a", "expected a number"},
      {"implicit step", wrap(R"({"id": "s", "type": "implicit", "expr": "x", "bounds": {"min": [0, 0, 0], "max": [1, 1, 1]}, "step": -1})"),
       "-1", 1, "objects[0].step", "must be positive"},
      {"profile of 5 points", wrap(R"({"id": "s", "type": "surface_of_revolution", "profile": [[0, 0], [1, 0], [1, 1], [0, 1], [0, 2]]})"),
       "[[0, 0]", 1, "objects[0].profile", "3n + 1"},
      {"profile negative r", wrap(R"({"id": "s", "type": "surface_of_revolution", "profile": [[0, 0], [-1, 0], [1, 1], [0, 1]]})"),
       "[-1, 0]", 1, "objects[0].profile[1]", "negative"},
      {"profile point of 3", wrap(R"({"id": "s", "type": "surface_of_revolution", "profile": [[0, 0], [1, 0, 2], [1, 1], [0, 1]]})"),
       "[1, 0, 2]", 1, "objects[0].profile[1]", "expected a control point"},
      {"profile piece a point", wrap(R"({"id": "s", "type": "surface_of_revolution", "profile": [[1, 1], [1, 1], [1, 1], [1, 1]]})"),
       "[1, 1]", 1, "objects[0].profile[0]", "coincide"},
      {"torus minor negative", wrap(R"({"id": "s", "type": "torus", "major": 2, "minor": -1})"), "-1", 1,
       "objects[0].minor", "positive"},
      {"torus major missing", wrap(R"({"id": "s", "type": "torus", "minor": 1})"), "{\"id\": \"s\"", 1,
       "objects[0]", "missing field 'major'"},
      {"algebraic exponent not an integer", wrap(R"({"id": "a", "type": "algebraic", "terms": [[1.5, 0, 0, 1]]})"),
       "1.5", 1, "objects[0].terms[0][0]", "exponent"},
      {"algebraic exponent above 16", wrap(R"({"id": "a", "type": "algebraic", "terms": [[2, 0, 0, 1], [0, 17, 0, 1]]})"),
       "17", 1, "objects[0].terms[1][1]", "exponent"},
      {"algebraic term of 3", wrap(R"({"id": "a", "type": "algebraic", "terms": [[2, 0, 1]]})"), "[2, 0, 1]", 1,
       "objects[0].terms[0]", "expected a term"},
      {"algebraic repeated term", wrap(R"({"id": "a", "type": "algebraic", "terms": [[2, 0, 0, 1], [2, 0, 0, 3]]})"),
       "[2, 0, 0, 3]", 1, "objects[0].terms[1]", "repeats"},
      {"algebraic degree 17", wrap(R"({"id": "a", "type": "algebraic", "terms": [[9, 8, 0, 1]]})"), "[9, 8, 0, 1]", 1,
       "objects[0].terms[0]", "degree above 16"},
      {"algebraic constant", wrap(R"({"id": "a", "type": "algebraic", "terms": [[0, 0, 0, 1], [1, 0, 0, 0]]})"),
       "[[0", 1, "objects[0].terms", "degree at least 1"},
      {"negative radius", wrap(R"({"id": "s", "type": "sphere", "center": [0, 0, 0], "radius": -1})"), "-1", 1,
       "objects[0].radius", "positive"},
      {"cylinder caps reversed", wrap(R"({"id": "c", "type": "cylinder", "zmin": 2, "zmax": 1})"), "1}", 1,
       "objects[0].zmax", "greater than zmin"},
      {"cone zmin +inf", wrap(R"({"id": "k", "type": "cone", "zmin": "inf"})"), "\"inf\"", 1, "objects[0].zmin",
       "-inf"},
      {"cylinder unknown field", wrap(R"({"id": "c", "type": "cylinder", "radius": 2})"), "\"radius\"", 1,
       "objects[0].radius", "unknown field"},
      {"asymmetric quadric", wrap(R"({"id": "q", "type": "quadric",
          "q": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, -1]]})"), "0, -1]", 1, "objects[0].q",
       "not symmetric"},
      {"pole not orthogonal", wrap(R"({"id": "s", "type": "sphere", "center": [0, 0, 0], "radius": 1,
          "pole": [0, 0, 1], "equator": [1, 0, 1]})"), "[1, 0, 1]", 1, "objects[0].equator", "orthogonal"},
      {"csg without children", wrap(R"({"id": "s", "type": "csg", "op": "union", "children": []})"), "[]", 1,
       "objects[0].children", "expected a non-empty array of objects"},
      {"csg of a surface", wrap(R"({"id": "s", "type": "csg", "op": "union", "children": [{"id": "p", "type": "triangle", "vertices": [[0,0,0],[1,0,0],[0,1,0]]}]})"), "\"triangle\"", 1,
       "objects[0].children[0].type", "a csg child must be a solid"},
      {"unknown type", wrap(R"({"id": "s", "type": "blob"})"), "\"blob\"", 1, "objects[0].type",
       "unknown type 'blob'"},
      {"singular transform", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "transform": [1,2,3,0, 2,4,6,0, 0,0,1,0, 0,0,0,1]})"), "[1,2", 1, "objects[0].transform",
       "singular"},
      {"last row not 0 0 0 1", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "transform": [1,2,3,0, 2,4,6,0, 0,0,1,0, 0,0,0,2]})"), "2]", 1, "objects[0].transform[15]",
       "last row"},
      {"projective transform", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "transform": [[1,0,0,0], [0,1,0,0], [0,0,1,0], [0,0.5,0,1]]})"), "0.5", 1, "objects[0].transform[3][1]",
       "last row"},
      {"short transform", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "transform": [1,0,0,0, 0,1,0,0]})"), "[1,0", 1, "objects[0].transform", "4×4 matrix"},
      {"bad transform row", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "transform": [[1,0,0,0], [0,1,0], [0,0,1,0], [0,0,0,1]]})"), "[0,1,0]", 1, "objects[0].transform[1]",
       "row of 4"},
      {"nan in transform", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0,
          "transform": [1,0,0,"nan", 0,1,0,0, 0,0,1,0, 0,0,0,1]})"), "\"nan\"", 1, "objects[0].transform[3]",
       "not finite"},
      {"box min above max", wrap(R"({"id": "b", "type": "box", "min": [0, 0, 0], "max": [1, -1, 1]})"), "[0, 0, 0]", 1,
       "objects[0].min", "empty box"},
      {"planes not arrays", wrap(R"({"id": "c", "type": "convex_polyhedron", "planes": [[1, 0, 0, -1], [0, 1, 0]]})"),
       "[0, 1, 0]", 1, "objects[0].planes[1]", "expected a plane [a, b, c, d]"},
      {"zero plane normal", wrap(R"({"id": "c", "type": "convex_polyhedron", "planes": [[0, 0, 0, -1]]})"), "[0, 0, 0, -1]", 1,
       "objects[0].planes[0]", "zero normal"},
      {"no offsets", wrap(R"({"id": "f", "type": "parallel_planes", "normal": [0, 0, 1], "d": []})"), "[]", 1,
       "objects[0].d", "non-empty array"},
      {"unknown field", wrap(R"({"id": "p", "type": "plane", "nromal": [0, 0, 1], "d": 0})"), "\"nromal\"", 1,
       "objects[0].nromal", "unknown field 'nromal'"},
      {"missing field", wrap(R"({"id": "p", "type": "plane", "d": 0})"), "{\"id\"", 1, "objects[0]",
       "missing field 'normal'"},
      {"missing id", wrap(R"({"type": "plane", "normal": [0, 0, 1], "d": 0})"), "{\"type\"", 1, "objects[0]",
       "missing field 'id'"},
      {"empty id", wrap(R"({"id": "", "type": "plane", "normal": [0, 0, 1], "d": 0})"), "\"\"", 1, "objects[0].id",
       "empty id"},
      {"numeric id", wrap(R"({"id": 7, "type": "plane", "normal": [0, 0, 1], "d": 0})"), "7", 1, "objects[0].id",
       "expected a string"},
      {"duplicate id", wrap(R"({"id": "a", "type": "plane", "normal": [0, 0, 1], "d": 0},
          {"id": "a", "type": "plane", "normal": [0, 1, 0], "d": 0})"), "\"a\"", 2, "objects[1].id",
       "duplicate id 'a' (also objects[0])"},
      {"duplicate key", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0, "d": 1})"), "\"d\"", 2,
       "objects[0].d", "duplicate key 'd'"},
      {"duplicate top key", R"({"raycert_scene": 1, "objects": [], "raycert_scene": 1})", "\"raycert_scene\"", 2,
       "raycert_scene", "duplicate key"},
      {"object not an object", wrap(R"([1, 2, 3])"), "[1", 1, "objects[0]", "expected an object"},
      {"objects not an array", R"({"raycert_scene": 1, "objects": {}})", "{}", 1, "objects", "expected an array"},
      {"wrong version", R"({"raycert_scene": 2, "objects": []})", "2", 1, "raycert_scene",
       "unsupported format version 2"},
      {"version as string", R"({"raycert_scene": "1", "objects": []})", "\"1\"", 1, "raycert_scene",
       "expected the format version 1"},
      {"no version", R"({"objects": []})", "", 1, "", "missing field 'raycert_scene'"},
      {"unknown top field", R"({"raycert_scene": 1, "objects": [], "camera": {}})", "\"camera\"", 1, "camera",
       "unknown field 'camera'"},
      {"root not an object", R"([])", "", 1, "", "expected a scene object"},
      {"empty file", "", "", 1, "", "unexpected end of input"},
      {"truncated", R"({"raycert_scene": 1, "objects": [{"id": "p", "type": )", "<end>", 1, "objects[0].type",
       "unexpected end of input"},
      {"missing comma", wrap(R"({"id": "p" "type": "plane"})"), "\"type\"", 1, "objects[0]",
       "unexpected string literal"},
      {"missing colon", wrap(R"({"id" "p"})"), "\"p\"", 1, "objects[0].id", "unexpected string literal"},
      {"number for a colon", wrap(R"({"id" 12})"), "12", 1, "objects[0].id", "unexpected number literal"},
      {"bad literal", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": nul})"), "}", 1, "objects[0].d",
       "invalid literal"},
      {"trailing comma", wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1,], "d": 0})"), "]", 1,
       "objects[0].normal[3]", "unexpected ']'"},
      {"trailing garbage", wrap("") + " x", "x", 1, "", "expected end of input"},
      // nlohmann's lexer takes a NUL byte for the end of the input: the reader does not
      {"NUL then garbage", wrap("") + std::string("\0garbage", 8), std::string(1, '\0'), 1, "",
       "a NUL byte after the scene's JSON document"},
      {"NUL at the end", wrap("") + std::string(" \0", 2), std::string(1, '\0'), 1, "",
       "a NUL byte after the scene's JSON document"},
      {"bad utf-8", wrap("{\"id\": \"a\xff\"}"), "\xff", 1, "objects[0].id", "UTF-8"},
      {"control char in string", wrap("{\"id\": \"a\tb\"}"), "\t", 1, "objects[0].id", "control character"},
  };
}

TEST(scene_io_json, BadInputNamesFilePositionAndPath) {
  for (const BadScene& c : bad_scenes()) {
    SCOPED_TRACE(c.name);
    const std::string pos = c.needle.empty()       ? "1:1"
                            : c.needle == "<end>" ? pos_after_end(c.text)
                                                  : pos_of(c.text, c.needle, c.occurrence);
    const std::string prefix = "scene.json:" + pos + ": " + (c.path.empty() ? "" : c.path + ": ");
    const std::string msg = scene_error(c.text);
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
    EXPECT_NE(msg.find(c.message), std::string::npos) << "message: " << msg << "\nexpected: " << c.message;
  }
}

TEST(scene_io_json, DeepNestingIsAnErrorNotACrash) {
  // The root object is level 1, so the 256th '[' would open level 257.
  const std::string head = R"({"raycert_scene": 1, "objects": )";
  const std::string text = head + std::string(100000, '[');
  const std::string msg = scene_error(text);
  const std::string prefix = "scene.json:1:" + std::to_string(head.size() + 256) + ": objects[0][0][0]";
  EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
  EXPECT_NE(msg.find("nested deeper than 256 levels"), std::string::npos) << msg;
  EXPECT_LT(msg.size(), 300u) << "a deep path is shortened";
}

TEST(scene_io_json, PositionsCountLinesAndColumns) {
  // The error is on the fourth line; CRLF line ends do not shift columns.
  for (const std::string nl : {"\n", "\r\n"}) {
    const std::string text = "{\"raycert_scene\": 1," + nl + "  \"objects\": [" + nl +
                             "    {\"id\": \"t\", \"type\": \"triangle\"," + nl +
                             "     \"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1]]}" + nl + "]}" + nl;
    const std::string msg = scene_error(text);
    const std::string pos = pos_of(text, "[0, 1]");
    EXPECT_EQ(pos.substr(0, 2), "4:");
    EXPECT_EQ(msg.rfind("scene.json:" + pos + ": objects[0].vertices[2]: expected 3 numbers", 0), 0u) << msg;
  }
}

TEST(scene_io_json, ErrorIsAnInputErrorWithTheLocatedPathAsField) {
  try {
    (void)parse(wrap(R"({"id": "s", "type": "nurbs"})"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string text = wrap(R"({"id": "s", "type": "nurbs"})");
    EXPECT_EQ(e.field(), "scene.json:" + pos_of(text, "\"nurbs\"") + ": objects[0].type");
  }
}

TEST(scene_io_json, AFailedStreamIsAnError) {
  std::istringstream in("{}");
  in.setstate(std::ios::failbit);
  EXPECT_THROW((void)read_scene(in, "x.json"), InputError);
}

// --------------------------------------------------------------------------------------
// rays
// --------------------------------------------------------------------------------------

std::vector<RayRow> read_all_rays(const std::string& text) {
  std::istringstream in(text);
  RayReader r(in, "rays.csv");
  std::vector<RayRow> rows;
  RayRow row;
  while (r.next(row)) rows.push_back(row);
  return rows;
}

std::string rays_error(const std::string& text) {
  try {
    (void)read_all_rays(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

const std::string rays_header = "ray,ox,oy,oz,dx,dy,dz,tmin,tmax\n";

TEST(scene_io_rays, ReadsGoodRows) {
  const std::string text = rays_header +
                           "a,1,2,3,0,0,-1,,\n"
                           "b,0x1.8p+1,-0,1e-320,0.1,0,0,0.5,inf\n"
                           "\"c,d\",0,0,0,0,1,0,0,2\r\n"
                           "e,0,0,0,1,0,0,-3,-1";  // no newline at the end
  const auto rows = read_all_rays(text);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].id, "a");
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].ray.origin, (Vec3d{1, 2, 3}));
  EXPECT_EQ(rows[0].ray.tmin, 0.0);
  EXPECT_EQ(rows[0].ray.tmax, inf);
  EXPECT_EQ(rows[1].ray.origin.x, 3.0);
  EXPECT_TRUE(std::signbit(rows[1].ray.origin.y));
  EXPECT_EQ(bits(rows[1].ray.origin.z), bits(std::strtod("1e-320", nullptr)));
  EXPECT_EQ(bits(rows[1].ray.dir.x), bits(0.1));
  EXPECT_EQ(rows[1].ray.tmin, 0.5);
  EXPECT_EQ(rows[1].ray.tmax, inf);
  EXPECT_EQ(rows[2].id, "c,d");
  EXPECT_EQ(rows[2].ray.tmax, 2.0);
  EXPECT_EQ(rows[3].line, 5);
  EXPECT_EQ(rows[3].ray.tmin, -3.0);
}

TEST(scene_io_rays, HeaderOnlyIsNoRays) { EXPECT_TRUE(read_all_rays(rays_header).empty()); }

TEST(scene_io_rays, BadRowsNameFileLineAndColumn) {
  struct Case {
    std::string rows;   // after the header and one good row (so the bad row is line 3)
    std::string field;  // "rays.csv:3: <field>" or "rays.csv:3" when empty
    std::string message;
  };
  const Case cases[] = {
      {"r,0,0,0,0,0,abc,,", "dz", "not a number 'abc'"},
      {"r,0,0,0,0,0,1,,x", "tmax", "not a number 'x'"},
      {"r,0,0,0,0,0,1e999,,", "dz", "out of range '1e999'"},
      {"r, 1,0,0,0,0,1,,", "ox", "not a number ' 1'"},
      {"r,1 ,0,0,0,0,1,,", "ox", "not a number '1 '"},
      {"r,nan,0,0,0,0,1,,", "ox", "not finite 'nan'"},
      {"r,0,0,0,0,inf,1,,", "dy", "not finite 'inf'"},
      {"r,0,0,0,0,0,,,", "dz", "empty"},
      {",0,0,0,0,0,1,,", "ray", "empty ray id"},
      {"r,0,0,0,0,0,0,,", "dx,dy,dz", "zero direction"},
      {"r,0,0,0,0,0,1,2,1", "tmin", "greater than tmax"},
      {"r,0,0,0,0,0,1,inf,", "tmin", "must be finite"},
      {"r,0,0,0,0,0,1,nan,", "tmin", "must be finite"},
      {"r,0,0,0,0,0,1,0,-inf", "tmax", "must be a number or +inf"},
      {"r,0,0,0,0,0,1,0,nan", "tmax", "must be a number or +inf"},
      {"r,0,0,0,0,0,1,0", "", "expected 9 fields"},
      {"r,0,0,0,0,0,1,0,1,", "", "got 10"},
      {"", "", "empty line"},
      {"\"r,0,0,0,0,0,1,0,1", "", "unterminated quoted field"},
      {"\"r\"x,0,0,0,0,0,1,0,1", "", "after the closing quote"},
      {std::string("r,0,0,0,0,0,1\0,0,1", 18), "dz", "not a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.rows);
    const std::string msg = rays_error(rays_header + "ok,0,0,0,1,0,0,,\n" + c.rows + "\nlast,0,0,0,1,0,0,,\n");
    const std::string prefix = "rays.csv:3" + (c.field.empty() ? std::string(": ") : ": " + c.field + ": ");
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg << "\nexpected prefix: " << prefix;
    EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
  }
}

TEST(scene_io_rays, BadHeader) {
  for (const std::string h : {"ray,ox,oy,oz,dx,dy,dz,tmin", "ray,ox,oy,oz,dx,dy,dz,tmin,tmax,extra",
                              "RAY,ox,oy,oz,dx,dy,dz,tmin,tmax", "ray, ox,oy,oz,dx,dy,dz,tmin,tmax"}) {
    const std::string msg = rays_error(h + "\n");
    EXPECT_EQ(msg.rfind("rays.csv:1: header: expected 'ray,ox,oy,oz,dx,dy,dz,tmin,tmax'", 0), 0u) << msg;
  }
  EXPECT_EQ(rays_error("").rfind("rays.csv:1: empty file", 0), 0u);
}

TEST(scene_io_rays, StreamsRowsBeforeAnErrorFurtherOn) {
  // A reader hands out good rows one at a time and fails only when it reaches the bad one.
  std::istringstream in(rays_header + "a,0,0,0,1,0,0,,\nb,0,0,0,x,0,0,,\n");
  RayReader r(in, "rays.csv");
  RayRow row;
  ASSERT_TRUE(r.next(row));
  EXPECT_EQ(row.id, "a");
  EXPECT_THROW((void)r.next(row), InputError);
}

// --------------------------------------------------------------------------------------
// writing
// --------------------------------------------------------------------------------------

std::vector<double> round_trip_values() {
  constexpr double dmin = std::numeric_limits<double>::denorm_min();
  std::vector<double> v = {0.0,
                           -0.0,
                           dmin,
                           -dmin,
                           3 * dmin,
                           DBL_MIN,
                           DBL_MIN - dmin,  // the largest subnormal
                           std::nextafter(DBL_MIN, 1.0),
                           DBL_MAX,
                           -DBL_MAX,
                           0.1,
                           0.2,
                           0.1 + 0.2,
                           1.0 / 3,
                           2.0 / 3,
                           1e23,
                           5e-324,
                           9007199254740993.0,
                           std::strtod("0x1.fffffffffffffp-1", nullptr),
                           std::strtod("0x1.0000000000001p+0", nullptr),
                           std::strtod("-0x1.23456789abcdep-1000", nullptr),
                           std::strtod("0x1.8p+1", nullptr),
                           std::strtod("0x1p-1060", nullptr),
                           inf,
                           -inf};
  // Random bit patterns (every exponent, subnormals included); NaNs are checked apart.
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 20000; ++i) {
    const double d = std::bit_cast<double>(rng());
    if (!std::isnan(d)) v.push_back(d);
  }
  return v;
}

TEST(scene_io_write, DoublesRoundTripBitIdentical) {
  for (const double d : round_trip_values()) {
    const std::string s = format_double(d);
    char* end = nullptr;
    const double back = std::strtod(s.c_str(), &end);
    ASSERT_EQ(end, s.c_str() + s.size()) << s;
    ASSERT_EQ(bits(back), bits(d)) << s;
  }
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(inf), "inf");
  EXPECT_EQ(format_double(-inf), "-inf");
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_double(-std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(scene_io_write, DoublesRoundTripThroughWriterAndReaders) {
  // Hits CSV fields written by HitsWriter, rays CSV read by RayReader, JSON by read_scene.
  const auto values = round_trip_values();
  std::ostringstream rays;
  rays << rays_header;
  std::vector<double> finite;
  for (const double d : values)
    if (std::isfinite(d)) finite.push_back(d);
  for (std::size_t i = 0; i + 3 <= finite.size(); i += 3) {
    std::string row = "r" + std::to_string(i);
    for (int k = 0; k < 3; ++k) {
      row += ',';
      row += format_double(finite[i + k]);
    }
    row += ",1,0,0,,\n";
    rays << row;
  }
  const auto rows = read_all_rays(rays.str());
  ASSERT_EQ(rows.size(), finite.size() / 3);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(bits(rows[r].ray.origin[k]), bits(finite[3 * r + k]));

  std::ostringstream hits;
  HitsWriter w(hits, out::t | out::point);
  Hit h;
  h.has = out::t | out::point;
  for (std::size_t i = 0; i + 1 < values.size(); i += 2) {
    h.t = values[i];
    h.point = {values[i + 1], -values[i + 1], values[i]};
    w.write_hit("r", h, "o");
  }
  std::istringstream lines(hits.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, HitsWriter::header);
  for (std::size_t i = 0; i + 1 < values.size(); i += 2) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 8u) << line;
    ASSERT_EQ(bits(std::strtod(f[2].c_str(), nullptr)), bits(values[i])) << line;
    ASSERT_EQ(bits(std::strtod(f[5].c_str(), nullptr)), bits(values[i + 1])) << line;
    ASSERT_EQ(bits(std::strtod(f[6].c_str(), nullptr)), bits(-values[i + 1])) << line;
  }

  for (std::size_t i = 0; i < finite.size(); i += 997) {
    const Scene s = parse(wrap(R"({"id": "p", "type": "plane", "normal": [0, 0, 1], "d": )" +
                               format_double(finite[i]) + "}"));
    EXPECT_EQ(bits(std::get<Plane>(s.objects[0].shape).d), bits(finite[i])) << format_double(finite[i]);
  }
}

TEST(scene_io_write, HitsRowsHaveEmptyFieldsWhereNotAskedOrNotApplicable) {
  std::ostringstream o;
  HitsWriter w(o, out::t | out::normal | out::uv);
  w.write_miss("m");
  Hit h;
  h.t = 2.5;
  h.point = {1, 2, 3};  // computed, but not asked for
  h.normal = {0, 0, -1};
  h.has = out::t | out::point | out::normal;  // no uv: not applicable (a plane without frame)
  w.write_hit("a", h, "floor");
  h.u = 0.25;
  h.v = -0.0;
  h.has |= out::uv;
  w.write_hit("b,c", h, "say \"hi\"", 7);
  EXPECT_EQ(o.str(),
            "ray,hit,t,object,prim,px,py,pz,nx,ny,nz,u,v\n"
            "m,0,,,,,,,,,,,\n"
            "a,1,2.5,floor,,,,,0,0,-1,,\n"
            "\"b,c\",1,2.5,\"say \"\"hi\"\"\",7,,,,0,0,-1,0.25,-0\n");
}

TEST(scene_io_write, EventsRows) {
  std::ostringstream o;
  EventsWriter w(o);
  w.write("r1", 0, 1.5, "tri", "cross");
  w.write("r1", 1, inf, "floor", "touch");
  EXPECT_EQ(o.str(),
            "ray,k,t,object,prim,kind\n"
            "r1,0,1.5,tri,,cross\n"
            "r1,1,inf,floor,,touch\n");
}


// The CLI's every_planar, every_quadric, every_polynomial and every_implicit scenes in the robust tier: on every ray where
// robust and exact hit the same untransformed object, robust's t lies within its bound
// t_err of exact's (plus exact's own rounding, half an ulp); and every tier answers every
// ray (one answer per input row).
#ifdef RAYCERT_SCENE_DATA
TEST(scene_io_every, RobustTWithinItsBoundOfExact) {
  long compared = 0;
  for (const char* name : {"every_planar", "every_quadric", "every_polynomial", "every_implicit"}) {
    const std::string dir = RAYCERT_SCENE_DATA;
    std::ifstream sf(dir + "/" + name + ".json");
    ASSERT_TRUE(sf) << name;
    const Scene scene = read_scene(sf, dir + "/" + name + ".json");
    std::ifstream rf(dir + "/" + name + ".csv");
    RayReader reader(rf, name);
    RayRow row;
    long rows = 0;
    while (reader.next(row)) {
      ++rows;
      const auto e = trace_first(scene, row.ray, Query{}, Tier::exact);
      const auto r = trace_first(scene, row.ray, Query{}, Tier::robust);
      if (!e || !r || e->object != r->object || scene.objects[e->object].transform) continue;
      if (e->hit.undecided || r->hit.undecided) continue;  // an implicit surface's unresolved root: no t to compare
      const double half_ulp = (std::nextafter(std::abs(e->hit.t), INFINITY) - std::abs(e->hit.t)) / 2;
      EXPECT_LE(std::abs(r->hit.t - e->hit.t), r->hit.t_err + half_ulp)
          << name << " ray " << row.id << ": robust " << r->hit.t << " ± " << r->hit.t_err << ", exact " << e->hit.t;
      ++compared;
    }
    EXPECT_GT(rows, 10) << name;
  }
  EXPECT_GE(compared, 20);  // of the two files' rows, not none
}
#endif

}  // namespace
}  // namespace raycert
