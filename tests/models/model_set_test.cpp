// The public model set (CGAL's data set from Debian's libcgal-demo, scripts/models.list):
// our OFF, PLY and STL readers give CGAL's own reader's coordinates bit for bit, and on
// rays aimed exactly at the models' vertices and edge points, certified equals exact bit
// for bit, neither leaks (the first hit is at or before the target), and robust never
// passes through the surface. Skipped, with the reason, where the models are not there
// (scripts/model_set.sh installs the package and runs this test).
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "../support/compare.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/mesh.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/shapes/mesh_io.h"

namespace raycert {
namespace {

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

std::string model_path(const std::string& name) { return sets::model_dir() + "/" + name; }

// the closed models and two more for the readers: an open binary STL and a mesh with
// zero-area triangles
std::vector<std::string> all_models() {
  std::vector<std::string> m = sets::model_names();
  m.push_back("pig.stl");
  m.push_back("degtri_sliding.off");
  return m;
}

bool have_models() {
  for (const std::string& m : all_models())
    if (!std::filesystem::exists(model_path(m))) return false;
  return true;
}

#define REQUIRE_MODELS()                                                                                       \
  if (!have_models())                                                                                          \
  GTEST_SKIP() << "the model set is not in " << sets::model_dir()                                              \
               << " (Debian's libcgal-demo; scripts/model_set.sh installs it)"

using test::same_bits;

// Every coordinate as CGAL's IO::read_polygon_soup reads it (for OFF, ASCII PLY with double
// properties and binary STL the two readers mean the same values: strtod's or the float's
// double), every polygon the fan of CGAL's polygon, in file order.
TEST(ModelSet, ReadersGiveCgalsCoordinatesBitForBit) {
  REQUIRE_MODELS();
  for (const std::string& name : all_models()) {
    SCOPED_TRACE(name);
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    ASSERT_TRUE(CGAL::IO::read_polygon_soup(model_path(name), points, polygons));
    const Mesh m = read_mesh_file(model_path(name));
    ASSERT_EQ(m.vertices.size(), points.size());
    long differ = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int c = 0; c < 3; ++c) differ += !same_bits(m.vertices[i][c], points[i][c]) && !(m.vertices[i][c] == 0 && points[i][c] == 0);
    EXPECT_EQ(differ, 0);
    std::vector<std::array<std::uint32_t, 3>> fans;
    for (const auto& p : polygons)
      for (std::size_t k = 1; k + 1 < p.size(); ++k) fans.push_back({std::uint32_t(p[0]), std::uint32_t(p[k]), std::uint32_t(p[k + 1])});
    EXPECT_EQ(m.indices, fans);
  }
}

// The file with zero-area triangles: they are dropped, the others keep their file index.
TEST(ModelSet, ZeroAreaTrianglesAreDroppedWithTheirIndices) {
  REQUIRE_MODELS();
  const Mesh m = read_mesh_file(model_path("degtri_sliding.off"));
  EXPECT_FALSE(m.degenerate.empty());
  for (std::size_t k = 0; k < m.triangle_count(); ++k)
    EXPECT_EQ(m.is_degenerate(k), exactly_collinear(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2))) << k;
  EXPECT_EQ(m.bvh.prims.size(), m.triangle_count() - m.degenerate.size());
  for (std::uint32_t p : m.bvh.prims) EXPECT_FALSE(m.is_degenerate(p));
  EXPECT_THROW((void)read_mesh_file(model_path("degtri_sliding.off"), DegeneratePolicy::error), InputError);
}

// Every edge of the closed models is shared by exactly two triangles (so "no leak" means
// something), after the STL reader's welding too.
TEST(ModelSet, TheClosedModelsAreClosed) {
  REQUIRE_MODELS();
  for (const std::string& name : sets::model_names()) {
    const Mesh m = read_mesh_file(model_path(name));
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& t : m.indices)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = t[std::size_t(e)], b = t[std::size_t((e + 1) % 3)];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    long open = 0;
    for (const auto& [e, n] : edges) open += n != 2;
    EXPECT_EQ(open, 0) << name;
  }
}

TEST(ModelSet, VertexAndEdgeRaysHitAtOrBeforeTheTargetCertifiedEqualsExact) {
  REQUIRE_MODELS();
  const long n = 600;  // per model: 300 at vertices, 300 at edge midpoints
  for (const std::string& name : sets::model_names()) {
    SCOPED_TRACE(name);
    const auto t0 = std::chrono::steady_clock::now();
    const Mesh m = read_mesh_file(model_path(name));
    const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<Ray> rays = sets::rays_at_vertices_and_edges(m, 17, n);
    ASSERT_EQ(long(rays.size()), n);
    certified::Stats st;
    long robust_through = 0, robust_touch_missed = 0, touch_only = 0, mismatches = 0, leaks = 0;
    const Query q{Mode::first, out::t | out::point};
    for (const Ray& r : rays) {
      long pc = -1, px = -1;
      const auto x = exact::intersect_exact(m, r, q, &px);
      const auto c = certified::intersect(m, r, q, &st, &pc);
      const auto rb = robust::intersect(m, r, q);
      if (!x || !(x->hit.t <= 1)) ++leaks;
      if (!c || !x || !same_bits(c->t, x->hit.t) || pc != px || !(c->point == x->hit.point)) ++mismatches;
      // robust: never beyond the first place where the ray crosses the surface; a ray that
      // only touches it (a silhouette vertex or edge) may be missed there (robust's
      // watertight test sees the sheared, rounded corners: docs/guarantees.md)
      double first_cross = INFINITY;
      for (const Event& e : exact::crossings(m, r, Query{Mode::all, out::t}).events)
        if (e.kind != EventKind::touch) {
          first_cross = e.hit.t;
          break;
        }
      if (first_cross == INFINITY) ++touch_only;
      if (!rb ? first_cross < INFINITY : rb->t - rb->t_err > first_cross) ++robust_through;
      if (x && (!rb || rb->t - rb->t_err > x->hit.t)) ++robust_touch_missed;
    }
    EXPECT_EQ(leaks, 0);
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(robust_through, 0);
    // for the record (the note): triangles, load time, fallbacks on these rays
    std::printf("model %s: %zu triangles, %zu vertices, loaded in %.1f ms, %.1f bytes/triangle; certified fallbacks %lld "
                "of %lld rays; %ld rays only touch the surface, robust's first hit is after exact's on %ld (touches)\n",
                name.c_str(), m.triangle_count(), m.vertices.size(), load_ms,
                double(m.vertices.size() * sizeof(Vec3d) + m.indices.size() * 12 + m.leaf_indices.size() * 12 +
                       m.bvh.quads.size() * sizeof(Bvh4Node) + m.bvh.prims.size() * 4) /
                    double(m.triangle_count()),
                st.fallbacks, st.rays, touch_only, robust_touch_missed);
  }
}

}  // namespace
}  // namespace raycert
