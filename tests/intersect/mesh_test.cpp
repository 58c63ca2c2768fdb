// The triangle mesh in four tiers: input errors, the OBJ reader, ties and modes, closed
// meshes that no ray escapes, certified equal to exact, and BVH against brute force.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/compare.h"
#include "raycert/core/error.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/fuzz/mesh_sets.h"
#include "raycert/intersect/mesh.h"

namespace raycert {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const Query t_only{Mode::first, out::t};

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// The square [0,2]² at height z as two triangles sharing the diagonal (0,0)–(2,2).
std::vector<Vec3d> square(double z) { return {{0, 0, z}, {2, 0, z}, {2, 2, z}, {0, 2, z}}; }

// ---------------------------------------------------------------------------------
TEST(MeshInput, ErrorsNameTheField) {
  const auto v = square(0);
  EXPECT_EQ(error_of([&] { (void)make_mesh(v, {{0, 1, 2}, {0, 2, 4}}); }),
            "mesh.triangles[1]: vertex index 4 out of range (4 vertices)");
  EXPECT_EQ(error_of([&] { (void)make_mesh({{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}, {{0, 1, 2}}, "obj"); }),
            "obj.vertices[1]: coordinate 1 is not finite");
  EXPECT_EQ(error_of([&] { (void)make_mesh(v, {}); }), "mesh.triangles: no triangles");
  // exactly collinear: (0,0), (1,1), (2,2); and a repeated vertex
  EXPECT_EQ(error_of([&] { (void)make_mesh({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}, {{0, 1, 2}}); }),
            "mesh.triangles[0]: the three vertices are collinear (zero area)");
  EXPECT_EQ(error_of([&] { (void)make_mesh(v, {{0, 1, 2}, {3, 3, 1}}); }),
            "mesh.triangles[1]: the three vertices are collinear (zero area)");
  // collinear in double only after rounding is no error: 1 + 2^-52 breaks the line
  EXPECT_NO_THROW((void)make_mesh({{0, 0, 0}, {1, 1 + 0x1p-52, 0}, {2, 2, 0}}, {{0, 1, 2}}));
}

// ---------------------------------------------------------------------------------
// Ties, modes and outputs in every tier, on hand-made meshes with known answers.
struct Tiers {
  const Mesh& m;
  fast::MeshT<double> f;
  explicit Tiers(const Mesh& mesh) : m(mesh), f(fast::prepare<double>(mesh)) {}
  std::optional<Hit> run(int tier, const Ray& r, Query q, long* prim) const {
    switch (tier) {
      case 0: return fast::intersect(f, r, q, prim);
      case 1: return robust::intersect(m, r, q, prim);
      case 2: return certified::intersect(m, r, q, nullptr, prim);
      default: {
        auto e = exact::intersect_exact(m, r, q, prim);
        return e ? std::optional<Hit>(e->hit) : std::nullopt;
      }
    }
  }
  Crossings all(int tier, const Ray& r, Query q) const {
    switch (tier) {
      case 0: return fast::crossings(f, r, q);
      case 1: return robust::crossings(m, r, q);
      case 2: return certified::crossings(m, r, q);
      default: return exact::crossings(m, r, q);
    }
  }
};

TEST(MeshTiers, FirstHitTiesGoToTheLowerPrim) {
  // two stacked squares, the farther one listed first: prims 0, 1 at z = 1, prims 2, 3 at z = 3
  std::vector<Vec3d> v = square(1);
  for (const Vec3d& p : square(3)) v.push_back(p);
  const Mesh m = make_mesh(v, {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}});
  const Tiers tiers(m);
  const Ray diagonal{{0.5, 0.5, 5}, {0, 0, -1}};  // through the shared diagonals
  const Ray corner{{2, 2, 5}, {0, 0, -1}};        // through the shared vertex (2, 2)
  const Ray inner{{1.5, 0.5, 5}, {0, 0, -2}};     // inside prim 2 (and prim 0 below it)
  const Ray beside{{2.5, 0.5, 5}, {0, 0, -1}};    // misses both squares
  for (int tier = 0; tier < 4; ++tier) {
    SCOPED_TRACE(tier);
    long prim = -7;
    auto h = tiers.run(tier, diagonal, t_only, &prim);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->t, 2);
    EXPECT_EQ(prim, 2);
    h = tiers.run(tier, corner, t_only, &prim);
    ASSERT_TRUE(h);
    EXPECT_EQ(prim, 2);
    h = tiers.run(tier, inner, Query{Mode::first, out::t | out::point | out::normal}, &prim);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->t, 1);
    EXPECT_EQ(prim, 2);
    EXPECT_EQ(h->point, (Vec3d{1.5, 0.5, 3}));
    EXPECT_EQ(std::abs(h->normal.z), 1);
    // an interval that ends before the near square sees nothing; one after it, the far one
    EXPECT_FALSE(tiers.run(tier, Ray{inner.origin, inner.dir, 0, 0.75}, t_only, &prim));
    h = tiers.run(tier, Ray{inner.origin, inner.dir, 1.5, inf}, t_only, &prim);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->t, 2);
    EXPECT_EQ(prim, 0);
    EXPECT_FALSE(tiers.run(tier, beside, t_only, &prim));
    // any: some triangle that is hit
    h = tiers.run(tier, diagonal, Query{Mode::any, out::t}, &prim);
    ASSERT_TRUE(h);
    EXPECT_TRUE(prim >= 0 && prim < 4) << prim;
    EXPECT_FALSE(tiers.run(tier, beside, Query{Mode::any, 0}, &prim));
    // all: every triangle hit, by t then prim
    const Crossings x = tiers.all(tier, diagonal, Query{Mode::all, out::t});
    ASSERT_EQ(x.events.size(), 4u);
    const long want_prim[] = {2, 3, 0, 1};
    const double want_t[] = {2, 2, 4, 4};
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(x.events[std::size_t(k)].prim, want_prim[k]);
      EXPECT_EQ(x.events[std::size_t(k)].hit.t, want_t[k]);
      EXPECT_EQ(x.events[std::size_t(k)].kind, EventKind::cross);
    }
    EXPECT_FALSE(x.solid);
  }
}

TEST(MeshTiers, CertifiedBreaksRoundedTiesByTheExactT) {
  // The plane z = 0 (prim 1) and the tilted one through (0,0,0), (4,0,−2^-58), (0,4,0)
  // (prim 0), where z = −2^-60·x. From (1, 1, 1) along (0, 0, −3) they are hit at
  // t = 1/3 and (1 + 2^-60)/3: distinct exact values that round to the same double, and
  // the prim listed second is the nearer.
  const std::vector<Vec3d> v{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 0}, {4, 0, -0x1p-58}, {0, 4, 0}};
  const Mesh m = make_mesh(v, {{3, 4, 5}, {0, 1, 2}});  // prim 0 is the tilted one
  const Ray r{{1, 1, 1}, {0, 0, -3}};
  const auto ex0 = exact::intersect_exact(m.triangles[0], r, t_only);
  const auto ex1 = exact::intersect_exact(m.triangles[1], r, t_only);
  ASSERT_TRUE(ex0 && ex1);
  ASSERT_EQ(ex0->hit.t, ex1->hit.t);  // the rounded t's tie
  ASSERT_LT(ex1->t, ex0->t);          // prim 1 is nearer exactly
  long prim = -1;
  certified::Stats st;
  const auto c = certified::intersect(m, r, t_only, &st, &prim);
  ASSERT_TRUE(c);
  EXPECT_EQ(prim, 1);
  EXPECT_EQ(c->t, ex1->hit.t);
  EXPECT_GT(st.fallbacks, 0);
  const auto e = exact::intersect_exact(m, r, t_only, &prim);
  ASSERT_TRUE(e);
  EXPECT_EQ(prim, 1);
  EXPECT_EQ(e->t, ex1->t);
  const Crossings x = certified::crossings(m, r, Query{Mode::all, out::t});
  ASSERT_EQ(x.events.size(), 2u);
  EXPECT_EQ(x.events[0].prim, 1);
  EXPECT_EQ(x.events[1].prim, 0);
}

TEST(MeshTiers, FastIsGenericInTheScalar) {
  const Mesh m = make_mesh(square(3), {{0, 1, 2}, {0, 2, 3}});
  const auto f = fast::prepare<float>(m);
  long prim = -1;
  const auto h = fast::intersect(f, fast::convert<float>(Ray{{1.5, 0.5, 5}, {0, 0, -2}}), t_only, &prim);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 1.0f);
  EXPECT_EQ(prim, 0);
}

// ---------------------------------------------------------------------------------
// Closed meshes: every ray from inside leaves through the surface, so every ray hits.
struct ClosedCase {
  const char* name;
  Mesh mesh;
  std::vector<Ray> rays;
};

const std::vector<ClosedCase>& closed_cases() {
  static const std::vector<ClosedCase> cs = [] {
    std::vector<ClosedCase> v;
    // convex, 20172 triangles; vertices −4 + i·8/41 rounded (shared exactly), rays to
    // vertices, edge points and face points
    v.push_back({"cube_surface(41)", sets::cube_mesh(41), sets::rays_from_inside(41, 901, 100000)});
    // non-convex, 12288 triangles with dyadic vertices; the solid contains [-15, 15]^3
    Mesh bumpy = sets::bumpy_mesh(16);
    auto rays = sets::rays_to_mesh(bumpy, 14, 902, 100000);
    v.push_back({"bumpy_mesh(16)", std::move(bumpy), std::move(rays)});
    return v;
  }();
  return cs;
}

TEST(MeshClosed, RobustAndCertifiedNeverEscape) {
  for (const ClosedCase& c : closed_cases()) {
    SCOPED_TRACE(c.name);
    ASSERT_GE(c.mesh.triangles.size(), 10000u);
    ASSERT_GE(c.rays.size(), 100000u);
    const auto f = fast::prepare<double>(c.mesh);
    long robust_escapes = 0, robust_in_plane = 0, certified_escapes = 0, fast_escapes = 0;
    certified::Stats st;
    for (const Ray& r : c.rays) {
      if (!robust::intersect(c.mesh, r, t_only)) {
        // robust takes a ray lying in a triangle's plane as a miss (triangle.h): allowed
        // only where the exact crossings have such a contact
        const Crossings x = exact::crossings(c.mesh, r, Query{Mode::all, out::t});
        const bool in_plane = std::any_of(x.events.begin(), x.events.end(), [](const Event& e) { return e.hit.degenerate; });
        if (in_plane) ++robust_in_plane;
        else if (++robust_escapes < 5) ADD_FAILURE() << "robust escapes: " << test::describe(r);
      }
      if (!certified::intersect(c.mesh, r, Query{Mode::any, 0}, &st)) {
        if (++certified_escapes < 5) ADD_FAILURE() << "certified escapes: " << test::describe(r);
      }
      if (!fast::intersect(f, r, t_only)) ++fast_escapes;
    }
    EXPECT_EQ(robust_escapes, 0);
    EXPECT_EQ(certified_escapes, 0);
    EXPECT_LT(robust_in_plane, 10);
    RecordProperty(std::string(c.name) + ".robust_misses_in_a_triangle_plane", std::to_string(robust_in_plane));
    RecordProperty(std::string(c.name) + ".fast_escapes", std::to_string(fast_escapes));
    RecordProperty(std::string(c.name) + ".certified_fallbacks", std::to_string(st.fallbacks));
  }
}

bool same_events(const Crossings& a, const Crossings& b, std::string& why) {
  std::ostringstream os;
  os << std::hexfloat;
  if (a.events.size() != b.events.size()) os << a.events.size() << " events vs " << b.events.size();
  for (std::size_t k = 0; k < std::min(a.events.size(), b.events.size()); ++k) {
    const Event &x = a.events[k], &y = b.events[k];
    if (!test::same_bits(x.hit.t, y.hit.t) || x.prim != y.prim || x.kind != y.kind)
      os << " event " << k << ": t " << x.hit.t << " prim " << x.prim << " vs t " << y.hit.t << " prim " << y.prim;
  }
  why = os.str();
  return why.empty();
}

TEST(MeshClosed, CertifiedEqualsExactBitForBit) {
  // normals are within a bound in certified, not correctly rounded (DESIGN.md)
  const Query full{Mode::first, out::t | out::point | out::uv};
  for (const ClosedCase& c : closed_cases()) {
    SCOPED_TRACE(c.name);
    for (std::size_t i = 0; i < 3000; ++i) {
      const Ray& r = c.rays[i * 29 % c.rays.size()];
      const Query q = i % 2 ? full : t_only;
      long pc = -1, pe = -1;
      const auto cert = certified::intersect(c.mesh, r, q, nullptr, &pc);
      const auto ex = exact::intersect_exact(c.mesh, r, q, &pe);
      ASSERT_TRUE(ex) << test::describe(r);  // closed: the truth is a hit
      EXPECT_TRUE(test::same_hit(cert, ex->hit, q.outputs)) << test::describe(r);
      EXPECT_EQ(pc, pe) << test::describe(r);
    }
    // mode all, where the non-convex mesh gives several crossings per ray
    for (std::size_t i = 0; i < 300; ++i) {
      const Ray& r = c.rays[i * 331 % c.rays.size()];
      std::string why;
      EXPECT_TRUE(same_events(certified::crossings(c.mesh, r, Query{Mode::all, out::t}),
                              exact::crossings(c.mesh, r, Query{Mode::all, out::t}), why))
          << why << " " << test::describe(r);
    }
  }
}

// ---------------------------------------------------------------------------------
// BVH against brute force over every triangle, on random self-intersecting meshes.

// The least t, ties to the lower prim, over all triangles with `hit_of(k)`.
template <class HitOf>
std::optional<std::pair<Hit, long>> brute_first(const Mesh& m, HitOf&& hit_of) {
  std::optional<std::pair<Hit, long>> best;
  for (std::size_t k = 0; k < m.triangles.size(); ++k)
    if (auto h = hit_of(k))
      if (!best || h->t < best->first.t) best = {{*h, long(k)}};  // k ascending: ties keep the lower
  return best;
}

// Exact brute force: least exact t, ties to the lower prim.
std::optional<std::pair<exact::ExactHit, long>> brute_exact(const Mesh& m, const Ray& r, Query q) {
  std::optional<std::pair<exact::ExactHit, long>> best;
  for (std::size_t k = 0; k < m.triangles.size(); ++k)
    if (auto e = exact::intersect_exact(m.triangles[k], r, q))
      if (!best || e->t < best->first.t) best = {{*e, long(k)}};
  return best;
}

TEST(MeshBvh, FastAndRobustAgreeWithBruteForce) {
  const Mesh m = sets::random_mesh(903, 3000);
  const auto f = fast::prepare<double>(m);
  std::vector<fast::PatchT<double>> patches;
  for (const Triangle& t : m.triangles) patches.push_back(fast::prepare<double>(t));
  long hits = 0;
  for (const Ray& r : sets::random_rays(904, 3000)) {
    long pf = -1, pr = -1;
    const auto bf = brute_first(m, [&](std::size_t k) { return fast::intersect_triangle(patches[k], r, t_only); });
    const auto hf = fast::intersect(f, r, t_only, &pf);
    ASSERT_EQ(bool(bf), bool(hf)) << test::describe(r);
    if (bf) {
      EXPECT_TRUE(test::same_bits(bf->first.t, hf->t)) << test::describe(r);
      EXPECT_EQ(bf->second, pf);
    }
    const auto br = brute_first(m, [&](std::size_t k) { return robust::intersect(m.triangles[k], r, t_only); });
    const auto hr = robust::intersect(m, r, t_only, &pr);
    ASSERT_EQ(bool(br), bool(hr)) << test::describe(r);
    if (br) {
      EXPECT_TRUE(test::same_bits(br->first.t, hr->t)) << test::describe(r);
      EXPECT_EQ(br->second, pr);
    }
    EXPECT_EQ(bool(br), bool(robust::intersect(m, r, Query{Mode::any, 0})));
    hits += bf ? 1 : 0;
  }
  EXPECT_GT(hits, 300);  // the comparison is not vacuous
}

TEST(MeshBvh, CertifiedAndExactAgreeWithExactBruteForce) {
  const Mesh m = sets::random_mesh(907, 600);
  long hits = 0;
  for (const Ray& r : sets::random_rays(908, 400)) {
    long pc = -1, pe = -1;
    const auto be = brute_exact(m, r, t_only);
    const auto hc = certified::intersect(m, r, t_only, nullptr, &pc);
    const auto he = exact::intersect_exact(m, r, t_only, &pe);
    ASSERT_EQ(bool(be), bool(hc)) << test::describe(r);
    ASSERT_EQ(bool(be), bool(he)) << test::describe(r);
    EXPECT_EQ(bool(be), bool(certified::intersect(m, r, Query{Mode::any, 0})));
    if (!be) continue;
    ++hits;
    EXPECT_TRUE(test::same_bits(be->first.hit.t, hc->t)) << test::describe(r);
    EXPECT_EQ(be->second, pc);
    EXPECT_EQ(be->second, pe);
    EXPECT_EQ(be->first.t, he->t);
  }
  EXPECT_GT(hits, 40);
}

TEST(MeshBvh, CrossingsAgreeWithBruteForce) {
  const Mesh m = sets::random_mesh(905, 800);
  const auto rays = sets::random_rays(906, 200);
  long many = 0;
  for (const Ray& r : rays) {
    // robust: every triangle's hit, sorted by t then prim
    Crossings want;
    for (std::size_t k = 0; k < m.triangles.size(); ++k)
      if (auto h = robust::intersect(m.triangles[k], r, t_only)) want.events.push_back({*h, EventKind::cross, long(k)});
    std::stable_sort(want.events.begin(), want.events.end(),
                     [](const Event& a, const Event& b) { return a.hit.t < b.hit.t; });
    std::string why;
    EXPECT_TRUE(same_events(robust::crossings(m, r, Query{Mode::all, out::t}), want, why)) << why;
    // certified: the exact crossings of the triangles, by exact t then prim
    std::vector<std::pair<exact::ExactHit, long>> ex;
    for (std::size_t k = 0; k < m.triangles.size(); ++k)
      if (auto e = exact::intersect_exact(m.triangles[k], r, t_only)) ex.push_back({*e, long(k)});
    std::stable_sort(ex.begin(), ex.end(), [](const auto& a, const auto& b) { return a.first.t < b.first.t; });
    Crossings want_exact;
    for (const auto& [e, k] : ex)
      want_exact.events.push_back({e.hit, e.hit.degenerate ? EventKind::touch : EventKind::cross, k});
    EXPECT_TRUE(same_events(certified::crossings(m, r, Query{Mode::all, out::t}), want_exact, why)) << why;
    many += want.events.size() > 1 ? 1 : 0;
  }
  EXPECT_GT(many, 20);
}

// ---------------------------------------------------------------------------------
// Wavefront OBJ.
std::string temp_path(const std::string& file) {
  const auto dir = std::filesystem::temp_directory_path() / ("raycert_mesh_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / file).string();
}

TEST(MeshObj, ReadsEveryFaceFormAndRoundTrips) {
  const std::string text =
      "# a cube corner and a quad\n"
      "mtllib x.mtl\n"
      "o thing\n"
      "\n"
      "v 0 0 0\n"
      "v 1 0 0 1.0\n"
      "v 0x1p-1 1 0   # hexfloat, comment after\n"
      "vt 0 0\n"
      "vn 0 0 1\n"
      "v -1e-3 -2 3.5\r\n"
      "g group\n"
      "s off\n"
      "usemtl red\n"
      "f 1 2 3\n"
      "f 1/1 2/1 4/1\n"
      "f 1//1 3//1 4//1\n"
      "f 2/1/1 3/1/1 -1/1/1\n"
      "v 5 5 5\n"
      "f -5 -4 -1 -2\n";  // a quad (vertices 1, 2, 5, 4): the fan (1,2,5), (1,5,4)
  const std::string path = temp_path("in.obj");
  std::ofstream(path) << text;
  const Mesh m = read_obj(path);
  const std::vector<Vec3d> want_v{{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {-1e-3, -2, 3.5}, {5, 5, 5}};
  const std::vector<std::array<std::uint32_t, 3>> want_i{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}, {0, 1, 4}, {0, 4, 3}};
  EXPECT_EQ(m.vertices, want_v);
  EXPECT_EQ(m.indices, want_i);
  ASSERT_EQ(m.triangles.size(), 6u);
  EXPECT_EQ(m.triangles[4].v2, (Vec3d{5, 5, 5}));
  // write it back with round-trip hexfloats and read it again: the same mesh
  const std::string out = temp_path("out.obj");
  {
    std::ofstream o(out);
    o << std::hexfloat;
    for (const Vec3d& p : m.vertices) o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& t : m.indices) o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  const Mesh back = read_obj(out);
  EXPECT_EQ(back.vertices, m.vertices);
  EXPECT_EQ(back.indices, m.indices);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(MeshObj, ErrorsGiveTheLine) {
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";  // lines 1–3
  const std::pair<std::string, std::string> cases[] = {
      {head + "v 1 x 0\n", "t.obj:4: malformed number 'x'"},
      {head + "v 1 2\n", "t.obj:4: a vertex needs 3 coordinates, got 2"},
      {head + "v 1 2 inf\n", "t.obj:4: vertex coordinate 2 is not finite"},
      {head + "\n# c\nf 1 2\n", "t.obj:6: a face needs at least 3 vertices, got 2"},
      {head + "f 1 2 0\n", "t.obj:4: vertex index 0 (OBJ indices start at 1; negative ones count back)"},
      {head + "f 1 2 4\n", "t.obj:4: vertex index 4 out of range (3 vertices so far)"},
      {head + "f 1 2 -4\n", "t.obj:4: vertex index -4 out of range (3 vertices so far)"},
      {head + "f 1 2 3x\n", "t.obj:4: malformed face vertex '3x'"},
      {head + "f 1 2 3/a\n", "t.obj:4: malformed face vertex '3/a'"},
      {head + "f 1 2 3/\n", "t.obj:4: malformed face vertex '3/'"},
      {head + "f 1 2 3\nv 2 0 0\nf 1 2 4\n", "t.obj:6: the three vertices are collinear (zero area)"},
      {head + "f 1 2 3 1\n", "t.obj:4: the three vertices are collinear (zero area)"},
      {head, "t.obj: no triangles"},
  };
  for (const auto& [text, want] : cases) {
    std::istringstream in(text);
    EXPECT_EQ(error_of([&] { (void)parse_obj(in, "t.obj"); }), want) << text;
  }
  EXPECT_EQ(error_of([] { (void)read_obj("/nonexistent/raycert.obj"); }), "/nonexistent/raycert.obj: cannot open file");
}

TEST(MeshObj, AnUnknownStatementIsAnErrorNamingTheLine) {
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";  // lines 1–4
  const std::pair<std::string, std::string> cases[] = {
      // a typo of f would drop the triangle
      {head + "f 1 2 3\nF 2 4 3\n", "t.obj:6: unknown statement 'F'"},
      {head + "# a comment\n  fo 1 2 3\n", "t.obj:6: unknown statement 'fo'"},
      {head + "V 1 2 3\nf 1 2 3\n", "t.obj:5: unknown statement 'V'"},
      {head + "f 1 2 3\nvx 1 2 3\n", "t.obj:6: unknown statement 'vx'"},
      {head + "f 1 2 3\n\t\r\nface 1 2 3\n", "t.obj:7: unknown statement 'face'"},
      {head + std::string(40, 'q') + "\n", "t.obj:5: unknown statement '" + std::string(32, 'q') + "...'"},
      // a free-form surface would be lost too
      {head + "f 1 2 3\nsurf 0 1 0 1 1 2 3 4\n",
       "t.obj:6: free-form surface statement 'surf' is not supported (only polygonal faces 'f')"},
      {head + "bzp 1 2 3 4\n", "t.obj:5: free-form surface statement 'bzp' is not supported (only polygonal faces 'f')"},
  };
  for (const auto& [text, want] : cases) {
    std::istringstream in(text);
    EXPECT_EQ(error_of([&] { (void)parse_obj(in, "t.obj"); }), want) << text;
  }
}

TEST(MeshObj, EachIgnorableStatementIsIgnored) {
  // The OBJ specification's statements without a polygonal surface (mesh.h), each with
  // arguments of its usual form, before and after the face: the mesh is the one face.
  const char* const statements[] = {
      "vt 0.5 0.5", "vn 0 0 1", "vp 0.2 0.3", "cstype bspline", "deg 3", "bmat u 1 0 0 1", "step 1",
      "p 1", "l 1 2 3", "curv 0 1 1 2", "curv2 1 2", "parm u 0 1", "trim 0 1 1", "hole 0 1 1",
      "scrv 0 1 1", "sp 1", "end", "con 1 0 1 1 2 0 1 1", "g a b", "s 1", "s off", "mg 1 0.5",
      "o name", "bevel on", "c_interp off", "d_interp off", "lod 3", "maplib a.map", "usemap off",
      "usemtl red", "mtllib a.mtl", "shadow_obj s.obj", "trace_obj t.obj", "ctech cparm 1", "stech cparma 1 1"};
  for (const char* st : statements) {
    const std::string text = "v 0 0 0\nv 1 0 0\n" + std::string(st) + "\nv 0 1 0\nf 1 2 3\n" + st + "\n";
    std::istringstream in(text);
    Mesh m;
    ASSERT_NO_THROW(m = parse_obj(in, "t.obj")) << st;
    EXPECT_EQ(m.vertices, (std::vector<Vec3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})) << st;
    EXPECT_EQ(m.indices, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}})) << st;
  }
}

}  // namespace
}  // namespace raycert
