// The triangle mesh in four tiers: input errors, the OBJ reader, ties and modes, closed
// meshes that no ray escapes, certified equal to exact, and BVH against brute force.
#include <gtest/gtest.h>

#include "four_tiers.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/compare.h"
#include "../support/errors.h"
#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/intersect/mesh.h"
#include "raycert/scene/scene_io.h"
#include "raycert/exact/trace.h"
#include "raycert/scene/shape.h"

namespace raycert {
namespace {

// Triangle k of a mesh, built and checked independently by make_triangle from its corners.
Triangle triangle_of(const Mesh& m, std::size_t k) { return make_triangle(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2)); }
std::vector<Triangle> triangles_of(const Mesh& m) {
  std::vector<Triangle> t;
  for (std::size_t k = 0; k < m.triangle_count(); ++k) t.push_back(triangle_of(m, k));
  return t;
}

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const Query t_only{Mode::first, out::t};

using test::error_of;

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
  // exactly collinear: (0,0), (1,1), (2,2); and a repeated vertex: refused under the error
  // policy, dropped by default (mesh_io_test.cpp)
  const DegeneratePolicy refuse = DegeneratePolicy::error;
  EXPECT_EQ(error_of([&] { (void)make_mesh({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}, {{0, 1, 2}}, "mesh", refuse); }),
            "mesh.triangles[0]: the three vertices are collinear (zero area)");
  EXPECT_EQ(error_of([&] { (void)make_mesh(v, {{0, 1, 2}, {3, 3, 1}}, "mesh", refuse); }),
            "mesh.triangles[1]: the three vertices are collinear (zero area)");
  EXPECT_EQ(make_mesh(v, {{0, 1, 2}, {3, 3, 1}}).degenerate, (std::vector<std::uint32_t>{1}));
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
    // all: through the shared diagonals the ray crosses each square once. fast and robust
    // report every triangle hit, by t then prim (two per diagonal); certified and exact
    // one event per exact t, the lower prim's
    const Crossings x = tiers.all(tier, diagonal, Query{Mode::all, out::t});
    const std::vector<long> want_prim = tier < 2 ? std::vector<long>{2, 3, 0, 1} : std::vector<long>{2, 0};
    const std::vector<double> want_t = tier < 2 ? std::vector<double>{2, 2, 4, 4} : std::vector<double>{2, 4};
    ASSERT_EQ(x.events.size(), want_prim.size());
    for (std::size_t k = 0; k < want_prim.size(); ++k) {
      EXPECT_EQ(x.events[k].prim, want_prim[k]);
      EXPECT_EQ(x.events[k].hit.t, want_t[k]);
      EXPECT_EQ(x.events[k].kind, EventKind::cross);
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
  const auto ex0 = exact::intersect_exact(triangle_of(m, 0), r, t_only);
  const auto ex1 = exact::intersect_exact(triangle_of(m, 1), r, t_only);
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

// In every scalar the mesh's fast answer is the brute-force one over the triangles'
// PatchT<T>, bit for bit, with all outputs (the faces hold PatchT's values).
template <class T>
void expect_fast_mesh_is_brute_force_in() {
  const Mesh m = sets::random_mesh(915, 800);
  const auto f = fast::prepare<T>(m);
  std::vector<fast::PatchT<T>> patches;
  for (std::size_t k = 0; k < m.triangle_count(); ++k) patches.push_back(fast::prepare<T>(triangle_of(m, k)));
  const Query full{Mode::first, out::t | out::point | out::normal | out::uv};
  long hits = 0;
  for (const Ray& rd : sets::random_rays(916, 500)) {
    const auto r = fast::convert<T>(rd);
    std::optional<HitT<T>> want;
    long want_prim = -1, prim = -1;
    for (std::size_t k = 0; k < patches.size(); ++k)
      if (auto h = fast::intersect_triangle(patches[k], r, full))
        if (!want || h->t < want->t) want = h, want_prim = long(k);
    const auto got = fast::intersect(f, r, full, &prim);
    ASSERT_EQ(bool(want), bool(got)) << test::describe(rd);
    if (!want) continue;
    ++hits;
    EXPECT_TRUE(want->t == got->t && want->point == got->point && want->normal == got->normal &&
                want->u == got->u && want->v == got->v)
        << test::describe(rd);
    EXPECT_EQ(prim, want_prim);
  }
  EXPECT_GT(hits, 50);
}

TEST(MeshTiers, FastFacesArePatchesInEveryScalar) {
  expect_fast_mesh_is_brute_force_in<float>();
  expect_fast_mesh_is_brute_force_in<double>();
  expect_fast_mesh_is_brute_force_in<long double>();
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
    ASSERT_GE(c.mesh.triangle_count(), 10000u);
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
  for (std::size_t k = 0; k < m.triangle_count(); ++k)
    if (auto h = hit_of(k))
      if (!best || h->t < best->first.t) best = {{*h, long(k)}};  // k ascending: ties keep the lower
  return best;
}

// Exact brute force: least exact t, ties to the lower prim.
std::optional<std::pair<exact::ExactHit, long>> brute_exact(const std::vector<Triangle>& tris, const Ray& r, Query q) {
  std::optional<std::pair<exact::ExactHit, long>> best;
  for (std::size_t k = 0; k < tris.size(); ++k)
    if (auto e = exact::intersect_exact(tris[k], r, q))
      if (!best || e->t < best->first.t) best = {{*e, long(k)}};
  return best;
}

// The mesh keeps no Triangle: its fast and robust answers (t and, every other ray, the
// point, normal and [u,v]) are bit for bit those of the Triangles make_triangle builds.
TEST(MeshBvh, FastAndRobustAgreeWithBruteForce) {
  const Mesh m = sets::random_mesh(903, 3000);
  const auto f = fast::prepare<double>(m);
  const fast::MeshLazy lazy;
  const std::vector<Triangle> tris = triangles_of(m);
  std::vector<fast::PatchT<double>> patches;
  for (const Triangle& t : tris) patches.push_back(fast::prepare<double>(t));
  const Query full{Mode::first, out::t | out::point | out::normal | out::uv};
  long hits = 0, i = 0;
  for (const Ray& r : sets::random_rays(904, 3000)) {
    const Query q = i++ % 2 ? full : t_only;
    long pf = -1, pr = -1, pv = -1;
    const auto bf = brute_first(m, [&](std::size_t k) { return fast::intersect_triangle(patches[k], r, q); });
    const auto hf = fast::intersect(f, r, q, &pf);
    ASSERT_EQ(bool(bf), bool(hf)) << test::describe(r);
    if (bf) {
      EXPECT_TRUE(test::same_hit(bf->first, hf, q.outputs)) << test::describe(r);
      EXPECT_EQ(bf->first.normal, hf->normal);
      EXPECT_EQ(bf->second, pf);
      // a scene object's fast data (the mesh's nodes in place): the same
      const auto hv = fast::intersect(lazy.view(m), r, q, &pv);
      EXPECT_TRUE(test::same_hit(hf, hv, q.outputs)) << test::describe(r);
      EXPECT_EQ(pv, pf);
    }
    const auto br = brute_first(m, [&](std::size_t k) { return robust::intersect(tris[k], r, q); });
    const auto hr = robust::intersect(m, r, q, &pr);
    ASSERT_EQ(bool(br), bool(hr)) << test::describe(r);
    if (br) {
      EXPECT_TRUE(test::same_hit(br->first, hr, q.outputs)) << test::describe(r);
      EXPECT_TRUE(test::same_bits(br->first.t_err, hr->t_err)) << test::describe(r);
      EXPECT_EQ(br->first.normal, hr->normal);
      EXPECT_EQ(br->second, pr);
    }
    EXPECT_EQ(bool(br), bool(robust::intersect(m, r, Query{Mode::any, 0})));
    hits += bf ? 1 : 0;
  }
  EXPECT_GT(hits, 300);  // the comparison is not vacuous
}

TEST(MeshBvh, CertifiedAndExactAgreeWithExactBruteForce) {
  const Mesh m = sets::random_mesh(907, 600);
  const std::vector<Triangle> tris = triangles_of(m);
  long hits = 0;
  for (const Ray& r : sets::random_rays(908, 400)) {
    long pc = -1, pe = -1;
    const auto be = brute_exact(tris, r, t_only);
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
  const std::vector<Triangle> tris = triangles_of(m);
  const auto rays = sets::random_rays(906, 200);
  long many = 0;
  for (const Ray& r : rays) {
    // robust: every triangle's hit, sorted by t then prim
    Crossings want;
    for (std::size_t k = 0; k < m.triangle_count(); ++k)
      if (auto h = robust::intersect(tris[k], r, t_only)) want.events.push_back({*h, EventKind::cross, long(k)});
    std::stable_sort(want.events.begin(), want.events.end(),
                     [](const Event& a, const Event& b) { return a.hit.t < b.hit.t; });
    std::string why;
    EXPECT_TRUE(same_events(robust::crossings(m, r, Query{Mode::all, out::t}), want, why)) << why;
    // certified and exact: one event per distinct exact t of the triangles' exact hits,
    // the lowest prim's; a lone hit inside a triangle is a cross (the kind of an edge,
    // vertex or in-plane contact is the rule's, tested in MeshAll.*)
    std::vector<std::pair<exact::ExactHit, long>> ex;
    for (std::size_t k = 0; k < m.triangle_count(); ++k)
      if (auto e = exact::intersect_exact(tris[k], r, t_only)) ex.push_back({*e, long(k)});
    std::stable_sort(ex.begin(), ex.end(), [](const auto& a, const auto& b) { return a.first.t < b.first.t; });
    Crossings want_exact;
    std::vector<bool> lone_inside;
    for (std::size_t i = 0; i < ex.size(); ++i) {
      if (i > 0 && ex[i].first.t == ex[i - 1].first.t) {
        lone_inside.back() = false;
        continue;
      }
      want_exact.events.push_back({ex[i].first.hit, EventKind::cross, ex[i].second});
      lone_inside.push_back(!ex[i].first.hit.boundary);
    }
    for (const Crossings& got : {certified::crossings(m, r, Query{Mode::all, out::t}),
                                 exact::crossings(m, r, Query{Mode::all, out::t})}) {
      Crossings want_here = want_exact;
      for (std::size_t k = 0; k < want_here.events.size() && k < got.events.size(); ++k)
        if (!lone_inside[k]) want_here.events[k].kind = got.events[k].kind;
      EXPECT_TRUE(same_events(got, want_here, why)) << why;
    }
    many += want.events.size() > 1 ? 1 : 0;
  }
  EXPECT_GT(many, 20);
}

// ---------------------------------------------------------------------------------
// Mode all through shared edges and vertices (certified and exact): one event per exact
// t, `cross` when the ray passes through the surface there, `touch` where it grazes.
// Every coordinate below is a small dyadic, so rays hit edges and vertices exactly and
// the independent inside tests are exact in double.

// The octahedron |x| + |y| + |z| ≤ 1: 6 vertices, 8 faces, 12 shared edges.
Mesh octahedron() {
  std::vector<Vec3d> v{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<std::uint32_t, 3>> f;
  for (std::uint32_t x : {0u, 1u})
    for (std::uint32_t y : {2u, 3u})
      for (std::uint32_t z : {4u, 5u}) f.push_back({x, y, z});
  return make_mesh(std::move(v), std::move(f), "octahedron");
}
// The tetrahedron x, y, z ≥ 0, x + y + z ≤ 1.
Mesh tetrahedron() {
  return make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}},
                   "tetrahedron");
}

// Which side of a convex solid a point is on, by its half-spaces: −1 inside, 0 on the
// surface, +1 outside.
int octahedron_side(const Vec3d& p) {
  const double s = std::abs(p.x) + std::abs(p.y) + std::abs(p.z);  // exact on these dyadics
  return s < 1 ? -1 : (s > 1 ? 1 : 0);
}
int tetrahedron_side(const Vec3d& p) {
  const double m = std::max({-p.x, -p.y, -p.z, p.x + p.y + p.z - 1});
  return m < 0 ? -1 : (m > 0 ? 1 : 0);
}

// Points of the mesh's surface to aim at: every vertex, points along every edge
// (eighths) and a point inside every face.
std::vector<Vec3d> targets_on(const Mesh& m) {
  std::vector<Vec3d> t(m.vertices.begin(), m.vertices.end());
  for (const auto& ix : m.indices)
    for (int e = 0; e < 3; ++e) {
      const Vec3d a = m.vertices[ix[std::size_t(e)]], b = m.vertices[ix[std::size_t((e + 1) % 3)]];
      for (int j = 1; j < 8; ++j) t.push_back(a + (double(j) / 8) * (b - a));
      t.push_back(0.25 * m.vertices[ix[0]] + 0.25 * m.vertices[ix[1]] + 0.5 * m.vertices[ix[2]]);
    }
  return t;
}

long count_kind(const Crossings& x, EventKind k) {
  return std::count_if(x.events.begin(), x.events.end(), [&](const Event& e) { return e.kind == k; });
}

TEST(MeshAll, CrossingParityIsTheInsideChangeThroughSharedEdgesAndVertices) {
  struct Solid {
    const char* name;
    Mesh mesh;
    int (*side)(const Vec3d&);
    Vec3d centre;  // every point within 1/16 of it (max norm) is inside
  };
  const Solid solids[] = {{"octahedron", octahedron(), octahedron_side, {0, 0, 0}},
                          {"tetrahedron", tetrahedron(), tetrahedron_side, {0.25, 0.25, 0.25}}};
  const Query all{Mode::all, out::t};
  for (const Solid& s : solids) {
    SCOPED_TRACE(s.name);
    const std::vector<Vec3d> targets = targets_on(s.mesh);
    test::Rng rng(41);
    long from_inside = 0, grazing = 0, through_edges = 0;
    for (int i = 0; i < 4000; ++i) {
      // every other origin near the centre (inside), else anywhere in [−1.5, 1.5]³
      const int k = i % 2 ? 12 : 1, den = i % 2 ? 8 : 16;
      const Vec3d o = (i % 2 ? Vec3d{0, 0, 0} : s.centre) +
                      Vec3d{double(rng.integer(-k, k)) / den, double(rng.integer(-k, k)) / den,
                            double(rng.integer(-k, k)) / den};
      const Vec3d target = targets[std::size_t(rng.integer(0, int(targets.size()) - 1))];
      const int o_side = s.side(o);
      if (o_side == 0 || target == o) continue;
      // to infinity (outside), or stopping at 1/2 or 3/2 (exact dyadic end points)
      const double tmax = i % 3 == 0 ? inf : (i % 3 == 1 ? 0.5 : 1.5);
      const Ray r{o, target - o, 0, tmax};
      const int end_side = std::isinf(tmax) ? 1 : s.side(o + tmax * r.dir);
      if (end_side == 0) continue;
      const Crossings ex = exact::crossings(s.mesh, r, all);
      const Crossings ce = certified::crossings(s.mesh, r, all);
      std::string why;
      EXPECT_TRUE(same_events(ce, ex, why)) << why << " " << test::describe(r);
      const long crosses = count_kind(ex, EventKind::cross);
      EXPECT_EQ(crosses % 2 == 1, o_side != end_side) << test::describe(r);
      for (std::size_t k = 1; k < ex.events.size(); ++k)
        EXPECT_LT(ex.events[k - 1].hit.t, ex.events[k].hit.t) << "one event per t: " << test::describe(r);
      if (std::isinf(tmax)) {
        // convex: from inside one crossing; from outside in and out again, or a graze
        if (o_side < 0) {
          ++from_inside;
          EXPECT_EQ(ex.events.size(), 1u) << test::describe(r);
        } else {
          EXPECT_TRUE(crosses == 0 || crosses == 2) << crosses << " " << test::describe(r);
          EXPECT_GE(ex.events.size(), 1u) << test::describe(r);  // it passes through the target
          if (crosses == 0) ++grazing;
        }
      }
      through_edges += std::any_of(ex.events.begin(), ex.events.end(), [](const Event& e) { return e.hit.boundary; });
    }
    // not vacuous: many rays from inside, some that only graze, most through edges
    EXPECT_GT(from_inside, 100);
    EXPECT_GT(grazing, 20);
    EXPECT_GT(through_edges, 1000);
  }
}

TEST(MeshAll, AClosedNonConvexMeshIsLeftAnOddNumberOfTimes) {
  // bumpy_mesh(16) bounds a solid containing [−15, 15]³; rays_to_mesh aims from inside
  // [−14, 14]³ at vertices, edge points and face points: to infinity, an odd count
  const Mesh m = sets::bumpy_mesh(16);
  const Query all{Mode::all, out::t};
  long several = 0;
  certified::Stats st;
  for (const Ray& r : sets::rays_to_mesh(m, 14, 911, 1500)) {
    const Crossings ex = exact::crossings(m, r, all);
    const Crossings ce = certified::crossings(m, r, all, &st);
    std::string why;
    EXPECT_TRUE(same_events(ce, ex, why)) << why << " " << test::describe(r);
    EXPECT_EQ(count_kind(ex, EventKind::cross) % 2, 1) << test::describe(r);
    several += ex.events.size() > 1 ? 1 : 0;
  }
  EXPECT_GT(several, 50);  // non-convex: rays that leave, come back and leave again
  RecordProperty("certified_fallbacks", std::to_string(st.fallbacks));
}

TEST(MeshAll, AGrazedRidgeOrApexIsOneTouch) {
  // Each ray meets the closed solid in one point (checked by its half-spaces at t ± 1/8
  // and ± 1/2, outside), an edge or a vertex shared by several faces: one touch.
  struct Case {
    const char* what;
    Mesh mesh;
    int (*side)(const Vec3d&);
    Ray r;
    double t;
  };
  const Case cases[] = {
      {"octahedron ridge (1,0,0)-(0,1,0), across", octahedron(), octahedron_side, {{0.5, 0.5, -5}, {0, 0, 1}}, 5},
      {"octahedron ridge (1,0,0)-(0,0,1), across", octahedron(), octahedron_side, {{0.5, -4, 0.5}, {0, 1, 0}}, 4},
      {"octahedron ridge (1,0,0)-(0,1,0), skew", octahedron(), octahedron_side, {{-1.75, 2.75, -2}, {1, -1, 1}}, 2},
      {"octahedron apex (0,0,1)", octahedron(), octahedron_side, {{-3, -3, 1}, {1, 1, 0}}, 3},
      {"octahedron vertex (1,0,0)", octahedron(), octahedron_side, {{1, -2, -2}, {0, 1, 1}}, 2},
      {"tetrahedron ridge (1,0,0)-(0,0,1)", tetrahedron(), tetrahedron_side, {{-1.5, -2, 0.5}, {1, 1, 0}}, 2},
      {"tetrahedron vertex (0,0,0)", tetrahedron(), tetrahedron_side, {{1, -1, 0.5}, {-2, 2, -1}}, 0.5},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    ASSERT_EQ(c.side(c.r.origin + c.t * c.r.dir), 0);  // the contact is on the surface
    for (double dt : {-0.5, -0.125, 0.125, 0.5}) ASSERT_EQ(c.side(c.r.origin + (c.t + dt) * c.r.dir), 1);
    for (const Crossings& x : {exact::crossings(c.mesh, c.r, Query{Mode::all, out::t}),
                               certified::crossings(c.mesh, c.r, Query{Mode::all, out::t})}) {
      ASSERT_EQ(x.events.size(), 1u);
      EXPECT_EQ(x.events[0].kind, EventKind::touch);
      EXPECT_EQ(x.events[0].hit.t, c.t);
      EXPECT_TRUE(x.events[0].hit.boundary);
    }
  }
}

// det(a, b, c) = a · (b × c), exact on the small dyadics of the tests.
double det3(const Vec3d& a, const Vec3d& b, const Vec3d& c) { return dot(a, cross(b, c)); }

TEST(MeshAll, AnOpenFoldIsCrossedOrGrazedByTheOrientationRule) {
  // Two triangles folded along the edge a = (0,0,0) – b = (2,0,0), wings c1 = (1,1,1) and
  // c2 = (1,−1,1): a V open towards +z. Welded (shared indices) and unwelded (each
  // triangle its own copies of a and b): the rule is geometric, so both agree.
  const Vec3d a{0, 0, 0}, b{2, 0, 0}, c1{1, 1, 1}, c2{1, -1, 1};
  const Mesh welded = make_mesh({a, b, c1, c2}, {{0, 1, 2}, {1, 0, 3}}, "fold");
  const Mesh unwelded = make_mesh({a, b, c1, b, a, c2}, {{0, 1, 2}, {3, 4, 5}}, "fold");
  const Query all{Mode::all, out::t};
  test::Rng rng(43);
  long crossed = 0, grazed = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3d o{double(rng.integer(-16, 16)) / 8, double(rng.integer(-16, 16)) / 8, double(rng.integer(-16, 16)) / 8};
    const Vec3d x = (double(rng.integer(1, 7)) / 4) * Vec3d{1, 0, 0};  // inside the shared edge
    const Vec3d d = x - o;
    // the independent rule: c1 and c2 on opposite sides of the plane through the edge
    // and d cross, on the same side graze; 0 puts d in a wing's plane (skipped)
    const double s1 = det3(b - a, c1 - a, d), s2 = det3(b - a, c2 - a, d);
    if (s1 == 0 || s2 == 0) continue;
    const EventKind want = (s1 > 0) != (s2 > 0) ? EventKind::cross : EventKind::touch;
    (want == EventKind::cross ? crossed : grazed) += 1;
    const Ray r{o, d};
    for (const Mesh* m : {&welded, &unwelded}) {
      const Crossings ex = exact::crossings(*m, r, all), ce = certified::crossings(*m, r, all);
      std::string why;
      EXPECT_TRUE(same_events(ce, ex, why)) << why << " " << test::describe(r);
      // the line meets each wing's plane once, at x: one event at t = 1
      ASSERT_EQ(ex.events.size(), 1u) << test::describe(r);
      EXPECT_EQ(ex.events[0].hit.t, 1);
      EXPECT_EQ(ex.events[0].kind, want) << test::describe(r);
      EXPECT_EQ(ex.events[0].prim, 0);
    }
  }
  EXPECT_GT(crossed, 500);
  EXPECT_GT(grazed, 500);
  // through the fold's vertices and boundary edges (no independent rule): certified is exact
  for (int i = 0; i < 1000; ++i) {
    const Vec3d o{double(rng.integer(-16, 16)) / 8, double(rng.integer(-16, 16)) / 8, double(rng.integer(-16, 16)) / 8};
    const Vec3d ends[] = {a, b, c1, c2};
    const Vec3d p = ends[rng.integer(0, 3)], q = ends[rng.integer(0, 3)];
    const Vec3d target = p + (double(rng.integer(0, 4)) / 4) * (q - p);
    if (target == o) continue;
    const Ray r{o, target - o};
    for (const Mesh* m : {&welded, &unwelded}) {
      const Crossings ex = exact::crossings(*m, r, all);
      std::string why;
      EXPECT_TRUE(same_events(certified::crossings(*m, r, all), ex, why)) << why << " " << test::describe(r);
      EXPECT_LE(ex.events.size(), 2u) << test::describe(r);  // at most one contact per plane
    }
  }
}

// ---------------------------------------------------------------------------------
// Storage: no Triangle per triangle, no copy of the mesh in the object layer, and the
// data derived on demand equal to what make_triangle stores.

std::string temp_path(const std::string& file);

bool same_vec(const Vec3d& a, const Vec3d& b) {
  return test::same_bits(a.x, b.x) && test::same_bits(a.y, b.y) && test::same_bits(a.z, b.z);
}

TEST(MeshStorage, TrustedTriangleIsMakeTriangleBitForBit) {
  // random corners over many magnitudes, and corners whose normal has exact zeros or
  // nearly cancelling components (where the exact sign is needed)
  test::Rng rng(61);
  std::vector<std::array<Vec3d, 3>> cases;
  for (int i = 0; i < 20000; ++i) {
    auto p = [&] { return Vec3d{rng.log_uniform(-6, 6), rng.log_uniform(-6, 6), rng.log_uniform(-6, 6)}; };
    cases.push_back({p(), p(), p()});
  }
  cases.push_back({Vec3d{0, 0, 3}, Vec3d{2, 0, 3}, Vec3d{0, 2, 3}});                       // axis-aligned
  cases.push_back({Vec3d{0.1, 0.2, 0.3}, Vec3d{0.4, 0.5, 0.3}, Vec3d{0.7, 0.1, 0.3}});     // z = 0.3, inexact edges
  cases.push_back({Vec3d{1, 1, 1}, Vec3d{1 + 0x1p-52, 1, 1 + 0x1p-52}, Vec3d{1, 1 + 0x1p-52, 1}});  // tiny edges
  cases.push_back({Vec3d{0, 0, 0}, Vec3d{1, 1 + 0x1p-52, 0}, Vec3d{2, 2, 0x1p-60}});       // nearly collinear
  long checked = 0;
  for (const auto& c : cases) {
    Triangle want;
    try {
      want = make_triangle(c[0], c[1], c[2]);
    } catch (const InputError&) {
      continue;  // refused: a mesh never holds it
    }
    ++checked;
    const Triangle got = trusted_triangle(c[0], c[1], c[2]);
    const PatchNormal pn = trusted_normal(c[0], c[1], c[2]);
    for (const auto& [a, b] : {std::pair{want.v0, got.v0}, {want.v1, got.v1}, {want.v2, got.v2}, {want.e1, got.e1},
                               {want.e2, got.e2}, {want.n, got.n}, {want.n_lo, got.n_lo}, {want.n_err, got.n_err},
                               {want.unit_normal, got.unit_normal}, {want.n, pn.n}, {want.n_lo, pn.n_lo},
                               {want.n_err, pn.n_err}, {want.unit_normal, unit_normal_of(want.n)}})
      ASSERT_TRUE(same_vec(a, b)) << checked;
    ASSERT_TRUE(test::same_bits(want.d, got.d));
    ASSERT_EQ(want.proj_x, got.proj_x);
    ASSERT_EQ(want.proj_y, got.proj_y);
    ASSERT_EQ(want.solve_v_on_x, got.solve_v_on_x);
  }
  EXPECT_GT(checked, 19000);
}

TEST(MeshStorage, FastFacesHoldEachTrianglesPatchDataInLeafOrder) {
  const Mesh m = sets::bumpy_mesh(8);
  const std::vector<fast::FaceT<double>> faces = fast::faces_of<double>(m);
  ASSERT_EQ(faces.size(), m.triangle_count());
  ASSERT_EQ(m.bvh.prims.size(), m.triangle_count());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const std::uint32_t p = m.bvh.prims[k];
    const fast::PatchT<double> t = fast::prepare<double>(triangle_of(m, p));
    const fast::FaceT<double>& f = faces[k];
    ASSERT_TRUE(same_vec(f.n, t.n)) << k;
    ASSERT_TRUE(test::same_bits(f.d, t.d)) << k;
    ASSERT_EQ(f.px(), t.px);
    ASSERT_EQ(f.py(), t.py);
    ASSERT_EQ(f.v_on_x(), t.v_on_x);
    for (const auto& [a, b] : {std::pair{f.v0x, t.v0[t.px]}, {f.v0y, t.v0[t.py]}, {f.e1x, t.e1[t.px]},
                               {f.e1y, t.e1[t.py]}, {f.e2x, t.e2[t.px]}, {f.e2y, t.e2[t.py]}})
      ASSERT_TRUE(test::same_bits(a, b)) << k;
    const Triangle u = m.triangle(p);
    ASSERT_TRUE(same_vec(u.n_lo, triangle_of(m, p).n_lo) && same_vec(u.v1, m.corner(p, 1))) << k;
  }
}

// The fast tier's walk of the four-child nodes (float boxes rounded outwards) against
// its own test on every triangle (brute force, the same tmax shrinking to the best hit):
// bit for bit the same first hits on uniform rays from inside and outside; on rays from
// inside exactly through vertices and edges every hit brute force finds, with t within 4
// ulp (there fast's answer depends on the order the walk meets the triangles at a vertex:
// it has no promise), and so no more leaks than brute force — on
// meshes with float and full-mantissa vertices, and on a mesh of one leaf.
std::optional<Hit> fast_brute_force(const fast::MeshView<double>& v, std::size_t faces, const Ray& r, Query q,
                                    long* prim) {
  std::optional<Hit> best;
  std::uint32_t best_prim = 0;
  Ray cur = r;
  for (std::uint32_t k = 0; k < faces; ++k)
    if (auto h = fast::intersect_face(v, k, cur, q)) {
      if (!best || h->t < best->t || (!(best->t < h->t) && v.prim[k] < best_prim)) {
        best = h;
        best_prim = v.prim[k];
      }
      cur.tmax = best->t;
    }
  if (best) *prim = long(best_prim);
  return best;
}

TEST(MeshBvh, FastFourChildWalkGivesBruteForcesHits) {
  static_assert(sizeof(Bvh4Node) == 128);
  // and the bumpy mesh with full-mantissa vertices, whose boxes are not floats: rounded
  // inwards, a float box would lose the hits at its faces
  const Mesh bumpy = sets::bumpy_mesh(6);
  std::vector<Vec3d> moved = bumpy.vertices;
  test::Rng jitter(11);
  for (Vec3d& v : moved) v = (1 + jitter.uniform(-1, 1) * 0x1p-20) * v;
  const Mesh full = make_mesh(moved, bumpy.indices);
  for (const Mesh& m : {bumpy, sets::cube_mesh(1), full}) {
    const auto fm = fast::prepare<double>(m);
    const fast::MeshView<double> walk = fast::view(fm);
    ASSERT_NE(walk.quads, nullptr);
    test::Rng rng(3);
    const std::vector<Ray> features = sets::rays_to_mesh(m, 2, 5, 3000);
    std::vector<Ray> uniform;
    for (int i = 0; i < 3000; ++i) {
      uniform.push_back(Ray{rng.in_box(-4, 4), rng.direction(), 0, INFINITY});
      const Vec3d o = 30.0 * rng.direction();
      uniform.push_back(Ray{o, rng.in_box(-7, 7) - o, 0, INFINITY});
    }
    const Query q{Mode::first, out::t | out::point | out::normal};
    long hits = 0, leaks_walk = 0, leaks_brute = 0;
    for (const std::vector<Ray>* set : {static_cast<const std::vector<Ray>*>(&uniform), &features})
      for (const Ray& r : *set) {
        long pa = -1, pb = -1;
        const auto a = fast::intersect(walk, r, q, &pa), b = fast_brute_force(walk, fm.faces.size(), r, q, &pb);
        if (set == &features) {
          // every feature ray starts inside the closed mesh: a miss is a leak
          if (b) {
            ASSERT_TRUE(a) << "the walk lost a hit brute force finds: " << test::describe(r);
            EXPECT_LE(raycert::ulp_distance(a->t, b->t), 4u) << test::describe(r);
          }
          leaks_walk += !a;
          leaks_brute += !b;
          hits += a.has_value();
          continue;
        }
        ASSERT_EQ(a.has_value(), b.has_value()) << test::describe(r);
        if (!a) continue;
        ++hits;
        EXPECT_TRUE(test::same_bits(a->t, b->t)) << test::describe(r);
        EXPECT_EQ(pa, pb) << test::describe(r);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(test::same_bits(a->point[k], b->point[k]));
      }
    EXPECT_GT(hits, 4000);
    EXPECT_LE(leaks_walk, leaks_brute) << "the outward float boxes leak no more than brute force";
    RecordProperty("leaks_walk_brute", std::to_string(leaks_walk) + "/" + std::to_string(leaks_brute));
  }
}

TEST(MeshStorage, PerTriangleBytesAndNoCopyInTheObject) {
  // what a triangle costs (shapes/mesh.h): its index triple twice (file and leaf order),
  // half a vertex, an eighth of a 128-byte four-child node and a 4-byte prim, and no
  // binary node once the four-child ones are made; a Triangle alone was 240 bytes, a PatchT 144
  static_assert(sizeof(fast::FaceT<double>) == 88);
  const Mesh m = sets::bumpy_mesh(45);  // 97200 triangles, 48602 vertices
  const double n = double(m.triangle_count());
  EXPECT_EQ(m.bvh.nodes.capacity(), 0u);
  const double bytes = double(m.vertices.capacity() * sizeof(Vec3d) + m.indices.capacity() * sizeof(m.indices[0]) +
                              m.leaf_indices.capacity() * sizeof(m.leaf_indices[0]) +
                              m.bvh.quads.capacity() * sizeof(Bvh4Node) + m.bvh.prims.capacity() * 4);
  RecordProperty("bytes_per_triangle", std::to_string(bytes / n));
  EXPECT_LT(bytes / n, 64);
  // an object takes the mesh by move, and its fast data is built only when the fast tier
  // asks, reading the mesh's nodes in place
  Mesh moved = m;
  const Vec3d* vertices = moved.vertices.data();
  const Bvh4Node* nodes = moved.bvh.quads.data();
  const Object o = make_object("m", std::move(moved));
  const Mesh& held = std::get<Mesh>(o.shape);
  EXPECT_EQ(held.vertices.data(), vertices);
  EXPECT_EQ(held.bvh.quads.data(), nodes);
  const auto& lazy = std::get<fast::MeshLazy>(o.fast);
  EXPECT_FALSE(lazy.built());
  (void)intersect(o, Ray{{0, 0, 0}, {1, 0.25, 0.125}}, t_only, Tier::certified);
  EXPECT_FALSE(lazy.built());
  const auto h = intersect(o, Ray{{0, 0, 0}, {1, 0.25, 0.125}}, t_only, Tier::fast);
  EXPECT_TRUE(h.has_value());
  EXPECT_TRUE(lazy.built());
  EXPECT_EQ(lazy.view(held).quads, nodes);
  // a copy of the object (a fuzz block's) shares the faces instead of building its own
  const Object copy = o;
  const auto& copied = std::get<fast::MeshLazy>(copy.fast);
  EXPECT_TRUE(copied.built());
  EXPECT_EQ(copied.view(std::get<Mesh>(copy.shape)).faces, lazy.view(held).faces);
}

// The resident memory of a process (kB): now, and its peak.
long status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::strlen(key)));
  return -1;
}

TEST(MeshStorage, AnObjSceneCostsAFewTimesItsFileSize) {
  // A 199200-triangle bumpy sphere written as an OBJ (about 10 MB), read through the scene
  // reader as the command does: the peak resident memory grows by far less than the
  // 650 bytes per triangle a copy of Triangle structs, a second mesh in the reader and the
  // fast tier's duplicate cost before.
  const std::string obj = temp_path("big.obj"), scene = temp_path("big.json");
  const int lat = 200, lon = 500;
  {
    std::ofstream o(obj);
    o << "v 0 0 1\n";
    for (int i = 1; i < lat; ++i)
      for (int j = 0; j < lon; ++j) {
        const double th = 3.141592653589793 * i / lat, ph = 2 * 3.141592653589793 * j / lon;
        const double rr = 1 + 0.05 * std::sin(7 * th) * std::cos(5 * ph);
        o << "v " << rr * std::sin(th) * std::cos(ph) << ' ' << rr * std::sin(th) * std::sin(ph) << ' '
          << rr * std::cos(th) << '\n';
      }
    o << "v 0 0 -1\n";
    auto ring = [&](int i, int j) { return 2 + (i - 1) * lon + j % lon; };
    for (int j = 0; j < lon; ++j) o << "f 1 " << ring(1, j) << ' ' << ring(1, j + 1) << '\n';
    for (int i = 1; i < lat - 1; ++i)
      for (int j = 0; j < lon; ++j)
        o << "f " << ring(i, j) << ' ' << ring(i + 1, j) << ' ' << ring(i + 1, j + 1) << ' ' << ring(i, j + 1) << '\n';
    for (int j = 0; j < lon; ++j) o << "f " << 2 + (lat - 1) * lon << ' ' << ring(lat - 1, j + 1) << ' ' << ring(lat - 1, j) << '\n';
    std::ofstream(scene) << R"({"raycert_scene": 1, "objects": [{"id": "b", "type": "mesh", "obj": "big.obj"}]})";
  }
  const double file_kb = double(std::filesystem::file_size(obj)) / 1024;
  // the peak so far is this process's earlier tests': reset it to the present (Linux ≥ 4.0)
  std::ofstream("/proc/self/clear_refs") << "5";
  const long before = status_kb("VmRSS:");
  if (status_kb("VmHWM:") > before + 1024) GTEST_SKIP() << "the peak resident set size cannot be reset here";
  std::ifstream in(scene);
  const Scene s = read_scene(in, scene);
  const long peak = status_kb("VmHWM:");
  // and certified on it builds nothing more
  certified::Stats st;
  (void)trace_first(s, Ray{{0, 0, 0}, {1, 0.25, 0.125}}, t_only, Tier::certified, &st);
  EXPECT_LE(status_kb("VmHWM:"), peak + 64);
  const double n = double(std::get<Mesh>(s.objects[0].shape).triangle_count());
  ASSERT_EQ(n, 2.0 * lon * (lat - 1));
  const double per_triangle = double(peak - before) * 1024 / n;
  RecordProperty("peak_bytes_per_triangle", std::to_string(per_triangle));
  RecordProperty("peak_over_file_size", std::to_string(double(peak - before) / file_kb));
  EXPECT_LT(per_triangle, 100);
  std::filesystem::remove_all(std::filesystem::path(obj).parent_path());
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
  ASSERT_EQ(m.triangle_count(), 6u);
  EXPECT_EQ(triangle_of(m, 4).v2, (Vec3d{5, 5, 5}));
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
      {head + "f 1 1 2\n", "t.obj: no triangles (all 1 are degenerate)"},
      {head, "t.obj: no triangles"},
  };
  for (const auto& [text, want] : cases) {
    std::istringstream in(text);
    EXPECT_EQ(error_of([&] { (void)parse_obj(in, "t.obj"); }), want) << text;
  }
  // a collinear triangle is refused, at its line, under the error policy
  for (const auto& [text, want] : {std::pair<std::string, std::string>{head + "f 1 2 3\nv 2 0 0\nf 1 2 4\n", "t.obj:6: the three vertices are collinear (zero area)"},
                                   {head + "f 1 2 3 1\n", "t.obj:4: the three vertices are collinear (zero area)"}}) {
    std::istringstream in(text);
    EXPECT_EQ(error_of([&] { (void)parse_obj(in, "t.obj", DegeneratePolicy::error); }), want) << text;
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

// Mesh: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
namespace raycert {
namespace {

template <class T>
class MeshTiers : public ::testing::Test {};
TYPED_TEST_SUITE(MeshTiers, test::FourTiers);

TYPED_TEST(MeshTiers, KnownHitsAndMisses) {
  // the octahedron with vertices (±2, 0, 0), (0, ±2, 0), (0, 0, ±2) as 8 triangles
  // (a closed convex mesh): points inside each face, the face's normal outward
  std::vector<Vec3d> vs{{2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<test::SurfacePoint> pts;
  for (const std::uint32_t ix : {0u, 1u})
    for (const std::uint32_t iy : {2u, 3u})
      for (const std::uint32_t iz : {4u, 5u}) {
        tris.push_back({ix, iy, iz});
        const Vec3d n{vs[ix].x / 2, vs[iy].y / 2, vs[iz].z / 2};
        for (const auto& w : {Vec3d{0.5, 0.5, 1}, Vec3d{1, 0.5, 0.5}, Vec3d{0.25, 0.75, 1}})
          pts.push_back({{n.x * w.x, n.y * w.y, n.z * w.z}, n});
      }
  const Mesh s = make_mesh(vs, tris);
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::cross}, 11017);
}

}  // namespace
}  // namespace raycert
