// Affine transforms: the ray is mapped by M⁻¹ (t unchanged), points are on the world ray,
// normals go back by (M⁻¹)ᵀ. The exact tier on a transformed object is checked against the
// exact tier on the same shape built directly in world space (an integer M maps integer
// vertices and planes exactly), so two independent exact paths must agree bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/scene/scene_io.h"

namespace raycert {
namespace {

// Triangle k of a mesh, built and checked independently by make_triangle from its corners.
Triangle triangle_of(const Mesh& m, std::size_t k) { return make_triangle(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2)); }

using test::same_bits;

struct Affine {
  double a[3][3];
  Vec3d b;
  Vec3d map(const Vec3d& p) const {
    Vec3d r;
    for (int i = 0; i < 3; ++i) r[i] = a[i][0] * p.x + a[i][1] * p.y + a[i][2] * p.z + b[i];
    return r;
  }
  Transform transform() const {
    return make_transform({a[0][0], a[0][1], a[0][2], b.x, a[1][0], a[1][1], a[1][2], b.y, a[2][0], a[2][1],
                           a[2][2], b.z, 0, 0, 0, 1});
  }
  double det() const {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  }
  // the half-space n·X + d ≤ 0 in world space: n' = sgn·Cof·n, d' = sgn·det·d − n'·b
  HalfSpace map(const HalfSpace& h) const {
    double c[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        c[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
      }
    const double sg = det() > 0 ? 1 : -1;
    Vec3d n;
    for (int i = 0; i < 3; ++i) n[i] = sg * (c[i][0] * h.n.x + c[i][1] * h.n.y + c[i][2] * h.n.z) + 0.0;  // no −0
    return {n, sg * det() * h.d - dot(n, b)};
  }
};

// Shear and non-uniform scale: small integers, det ≠ 0.
Affine random_affine(test::Rng& rng) {
  Affine m;
  do {
    for (auto& row : m.a)
      for (double& v : row) v = rng.integer(-3, 3);
  } while (m.det() == 0);
  m.b = {double(rng.integer(-4, 4)), double(rng.integer(-4, 4)), double(rng.integer(-4, 4))};
  return m;
}

const Query all_out{Mode::first, out::t | out::point | out::normal};

void expect_same_exact(const Object& transformed, const Object& direct, const Ray& r) {
  long p1 = -2, p2 = -3;
  const auto a = intersect(transformed, r, all_out, Tier::exact, nullptr, &p1);
  const auto b = intersect(direct, r, all_out, Tier::exact, nullptr, &p2);
  ASSERT_TRUE(test::same_hit(a, b, all_out.outputs)) << test::describe(r);
  if (!a) return;
  EXPECT_EQ(p1, p2);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(a->normal[i], b->normal[i])) << "normal " << test::describe(r);
  // certified equals exact
  certified::Stats st;
  const auto c = intersect(transformed, r, all_out, Tier::certified, &st);
  EXPECT_TRUE(test::same_hit(c, a, all_out.outputs));
}

TEST(Transform, ExactTriangleAndPolyhedronMatchTheirWorldSpaceTwins) {
  test::Rng rng(51);
  long hits = 0;
  for (int k = 0; k < 40; ++k) {
    const Affine m = random_affine(rng);
    const Vec3d v0{double(rng.integer(-3, 3)), double(rng.integer(-3, 3)), double(rng.integer(-3, 3))};
    const Vec3d v1 = v0 + Vec3d{4, 1, 0}, v2 = v0 + Vec3d{-1, 3, 2};
    const Object tri_t = make_object("t", make_triangle(v0, v1, v2), m.transform());
    // (M⁻¹)ᵀ keeps a solid's outward normal; a triangle's winding normal flips under a
    // reflection (det < 0), so its world twin lists the vertices the other way round
    const Object tri_w = make_object("w", m.det() > 0 ? make_triangle(m.map(v0), m.map(v1), m.map(v2))
                                                      : make_triangle(m.map(v0), m.map(v2), m.map(v1)));
    const Box box = make_box({-1, -2, 0}, {2, 1, 3});
    std::vector<HalfSpace> mapped;
    for (const HalfSpace& h : box.planes.planes) mapped.push_back(m.map(h));
    const Object box_t = make_object("b", box, m.transform());
    const Object box_w = make_object("p", make_convex_polyhedron(mapped));
    for (int i = 0; i < 100; ++i) {
      // rays aimed exactly at mapped vertices, edge points and interior points
      const double a = rng.integer(0, 4) / 4.0, b = rng.integer(0, 4) / 4.0;
      const Vec3d target_t = m.map(v0 + a * (v1 - v0) + (b * (1 - a)) * (v2 - v0));
      const Vec3d o{rng.integer(-40, 40) / 2.0, rng.integer(-40, 40) / 2.0, rng.integer(-40, 40) / 2.0};
      const Ray r{o, target_t - o};
      expect_same_exact(tri_t, tri_w, r);
      const Vec3d target_b = m.map({-1 + 3 * a, -2 + 3 * b, double(rng.integer(0, 3))});
      const Ray rb{o, target_b - o};
      expect_same_exact(box_t, box_w, rb);
      hits += intersect(box_t, rb, Query{}, Tier::exact).has_value();
      // mode all on the box: the same events
      const Crossings xa = crossings(box_t, rb, all_out, Tier::exact), xb = crossings(box_w, rb, all_out, Tier::exact);
      ASSERT_EQ(xa.events.size(), xb.events.size());
      EXPECT_EQ(xa.inside_at_tmin, xb.inside_at_tmin);
      for (std::size_t e = 0; e < xa.events.size(); ++e) {
        EXPECT_TRUE(test::same_hit(xa.events[e].hit, xb.events[e].hit, all_out.outputs));
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(same_bits(xa.events[e].hit.normal[c], xb.events[e].hit.normal[c]))
              << std::hexfloat << xa.events[e].hit.normal[c] << " vs " << xb.events[e].hit.normal[c] << " det "
              << m.det() << " prim " << xa.events[e].prim << "/" << xb.events[e].prim << " " << test::describe(rb);
      }
    }
  }
  EXPECT_GT(hits, 2000);
}

TEST(Transform, FastAndRobustStayCloseToExactAndKeepTheMeaningOfT) {
  test::Rng rng(52);
  long n = 0;
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    const Affine m = random_affine(rng);
    const Object tri_t = make_object("t", make_triangle({0, 0, 0}, {4, 1, 0}, {-1, 3, 2}), m.transform());
    for (int i = 0; i < 500; ++i) {
      const Vec3d target = m.map(Vec3d{0, 0, 0} + rng.uniform(0.05, 0.45) * Vec3d{4, 1, 0} +
                                 rng.uniform(0.05, 0.45) * Vec3d{-1, 3, 2});
      const Vec3d o = rng.in_box(-20, 20);
      const Ray r{o, target - o};
      const auto e = intersect(tri_t, r, all_out, Tier::exact);
      ASSERT_TRUE(e) << "aimed well inside the triangle";
      for (Tier t : {Tier::fast, Tier::robust}) {
        const auto h = intersect(tri_t, r, all_out, t);
        ASSERT_TRUE(h) << tier_name(t) << test::describe(r);
        // t means the same in both spaces: the world point at t is the target
        EXPECT_NEAR(h->t, 1.0, 1e-9);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(h->point[c], target[c], 1e-9 * (1 + std::abs(target[c])));
        EXPECT_GT(dot(h->normal, e->normal), 1 - 1e-12) << "normal mapped by (M⁻¹)ᵀ";
        worst = std::max(worst, double(ulp_distance(h->t, e->t)));
        ++n;
      }
    }
  }
  RecordProperty("worst_ulp", std::to_string(worst));
  EXPECT_GT(n, 0);
}

// Non-integer shear and scale: the inverse is not exact in doubles, so certified must
// carry the mapped ray's bound; it agrees with exact and rarely falls back.
TEST(Transform, CertifiedOnGeneralMatricesEqualsExactAndRarelyFallsBack) {
  test::Rng rng(53);
  certified::Stats st;
  long n = 0, hits = 0;
  for (int k = 0; k < 30; ++k) {
    std::array<double, 16> m{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[std::size_t(4 * i + j)] = (i == j ? rng.log_uniform(-1, 1) : rng.uniform(-0.7, 0.7));
      m[std::size_t(4 * i + 3)] = rng.uniform(-3, 3);
    }
    m[15] = 1;
    const Transform T = make_transform(m);
    const Object objs[] = {
        make_object("t", make_triangle({-1, -1, 0.25}, {2, -0.5, 0}, {-0.5, 2, 0.125}), T),
        make_object("q", make_parallelogram({-1, -1, 0.25}, {2, 0.5, 0}, {0.25, 2, 0.125}), T),
        make_object("p", make_plane({0.3, -0.5, 0.8}, 0.1), T),
        make_object("b", make_box({-1, -0.5, -2}, {1, 1.5, 0.5}), T),
        make_object("f", make_parallel_planes({0.3, -0.5, 0.8}, {-1, 0, 2}), T)};
    for (const Object& o : objs)
      for (int i = 0; i < 400; ++i, ++n) {
        const Vec3d a{m[3], m[7], m[11]};  // the object's origin in world space
        const Vec3d org = a + rng.in_box(-6, 6);
        const Ray r{org, a + rng.in_box(-1.5, 1.5) - org};
        long pc = -2, pe = -3;
        const auto c = intersect(o, r, all_out, Tier::certified, &st, &pc);
        const auto e = intersect(o, r, all_out, Tier::exact, nullptr, &pe);
        ASSERT_TRUE(test::same_hit(c, e, all_out.outputs)) << o.id << " " << test::describe(r);
        if (e) {
          ++hits;
          EXPECT_EQ(pc, pe);
          EXPECT_GT(dot(c->normal, e->normal), 1 - 1e-14) << "the normal within a few ulp";
        }
        EXPECT_EQ(intersect(o, r, Query{Mode::any, 0}, Tier::certified).has_value(), e.has_value());
      }
  }
  RecordProperty("fallbacks", std::to_string(st.fallbacks));
  EXPECT_GT(hits, n / 5);
  EXPECT_LT(st.fallbacks, n / 200) << "fallbacks on ordinary rays through general transforms";
}

// ---------------------------------------------------------------------------------
// Meshes and polygons.

// A mesh's world twin: the vertices mapped by M (exact: small integers times dyadics);
// under a reflection each triangle's winding is reversed, so that its normal
// (V1 − V0) × (V2 − V0) points where (M⁻¹)ᵀ takes the object's normal.
Mesh map_mesh(const Mesh& m, const Affine& a) {
  std::vector<Vec3d> v;
  for (const Vec3d& p : m.vertices) v.push_back(a.map(p));
  auto idx = m.indices;
  if (a.det() < 0)
    for (auto& t : idx) std::swap(t[1], t[2]);
  return make_mesh(std::move(v), std::move(idx));
}

// Every event the same: t, point, normal bit for bit, prim and kind.
void expect_same_events(const Crossings& a, const Crossings& b, const Ray& r) {
  ASSERT_EQ(a.events.size(), b.events.size()) << test::describe(r);
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    const Event &x = a.events[e], &y = b.events[e];
    EXPECT_TRUE(test::same_hit(x.hit, y.hit, all_out.outputs)) << "event " << e << " " << test::describe(r);
    EXPECT_EQ(x.prim, y.prim) << "event " << e << " " << test::describe(r);
    EXPECT_EQ(x.kind, y.kind) << "event " << e << " " << test::describe(r);
    for (int c = 0; c < 3; ++c)
      EXPECT_TRUE(same_bits(x.hit.normal[c], y.hit.normal[c])) << "event " << e << " normal " << test::describe(r);
  }
}

// The BVH walk on the rational ray against every triangle, without culling.
void expect_culling_is_conservative(const Mesh& m, const exact::ExactRay& er) {
  const Query t_only{Mode::first, out::t};
  std::optional<exact::QuadNum> best;
  long best_prim = -1;
  std::vector<exact::QuadNum> hit_ts;  // the exact t of every triangle hit
  for (std::size_t k = 0; k < m.triangle_count(); ++k)
    if (auto e = exact::intersect_exact(triangle_of(m, k), er, t_only)) {
      hit_ts.push_back(e->t);
      if (!best || e->t < *best) {
        best = e->t;
        best_prim = long(k);
      }
    }
  long prim = -2;
  const auto e = exact::intersect_exact(m, er, t_only, &prim);
  ASSERT_EQ(e.has_value(), best.has_value());
  if (e) {
    EXPECT_EQ(e->t, *best);
    EXPECT_EQ(prim, best_prim);
  }
  std::vector<exact::QuadNum> ts;
  const Crossings x = exact::crossings(m, er, Query{Mode::all, out::t}, &ts);
  // one event per distinct exact t (triangles sharing an edge or vertex hit there give one)
  std::sort(hit_ts.begin(), hit_ts.end());
  hit_ts.erase(std::unique(hit_ts.begin(), hit_ts.end()), hit_ts.end());
  ASSERT_EQ(ts.size(), x.events.size());
  EXPECT_EQ(ts, hit_ts);
}

TEST(Transform, ExactMeshMatchesItsWorldSpaceTwin) {
  test::Rng rng(54);
  // convex with integer vertices (192 triangles), and non-convex with dyadic ones (192):
  // several crossings per ray
  const Mesh meshes[] = {sets::cube_mesh(4), sets::bumpy_mesh(2)};
  long hits = 0, multi = 0, n = 0;
  certified::Stats st;
  for (int k = 0; k < 12; ++k) {
    const Affine m = random_affine(rng);
    const exact::ExactInverse inv = exact::exact_inverse(m.transform());
    for (const Mesh& mesh : meshes) {
      const Object mesh_t = make_object("m", mesh, m.transform());
      const Mesh world = map_mesh(mesh, m);
      const Object mesh_w = make_object("w", world);
      // rays to vertices, edge points and face points of the world twin
      for (const Ray& r : sets::rays_to_mesh(world, 3, std::uint64_t(100 + k), 50)) {
        ++n;
        long p1 = -2, p2 = -3;
        const auto a = intersect(mesh_t, r, all_out, Tier::exact, nullptr, &p1);
        const auto b = intersect(mesh_w, r, all_out, Tier::exact, nullptr, &p2);
        ASSERT_TRUE(test::same_hit(a, b, all_out.outputs)) << test::describe(r);
        EXPECT_EQ(intersect(mesh_t, r, Query{Mode::any, 0}, Tier::exact).has_value(), a.has_value());
        if (a) {
          ++hits;
          EXPECT_EQ(p1, p2) << test::describe(r);
          for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(a->normal[i], b->normal[i])) << test::describe(r);
        }
        const Crossings xa = crossings(mesh_t, r, all_out, Tier::exact), xb = crossings(mesh_w, r, all_out, Tier::exact);
        expect_same_events(xa, xb, r);
        multi += xa.events.size() > 2;
        // certified on the transformed mesh equals exact (these rays run through edges and
        // vertices, where a bounded ray cannot order tied triangles: many fall back)
        long pc = -4;
        const auto c = intersect(mesh_t, r, all_out, Tier::certified, &st, &pc);
        ASSERT_TRUE(test::same_hit(c, a, all_out.outputs)) << test::describe(r);
        if (a) { EXPECT_EQ(pc, p1); }
        if (n % 5 == 0) expect_culling_is_conservative(mesh, exact::to_object(inv, r));
      }
    }
  }
  RecordProperty("certified_fallbacks_on_edge_and_vertex_rays", std::to_string(st.fallbacks));
  EXPECT_GT(hits, n / 2);
  EXPECT_GT(multi, 20) << "the non-convex mesh gives rays with several crossings";
}

// Object-space points mapped to world space in doubles (rays need not be exact).
Vec3d to_world_point(const std::array<double, 16>& m, const Vec3d& p) {
  Vec3d w;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = std::size_t(4 * i);
    w[i] = m[k] * p.x + m[k + 1] * p.y + m[k + 2] * p.z + m[k + 3];
  }
  return w;
}

std::array<double, 16> general_matrix(test::Rng& rng) {
  std::array<double, 16> m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[std::size_t(4 * i + j)] = (i == j ? rng.log_uniform(-1, 1) : rng.uniform(-0.7, 0.7));
    m[std::size_t(4 * i + 3)] = rng.uniform(-3, 3);
  }
  m[15] = 1;
  return m;
}

// A non-convex planar polygon (a notch at (0, 0.5)) in the plane z = x/8 + y/4 + 1/2.
Polygon notched_polygon() {
  auto at = [](double x, double y) { return Vec3d{x, y, x / 8 + y / 4 + 0.5}; };
  return make_polygon({at(-2, -2), at(2, -2), at(2, 2), at(0, 0.5), at(-2, 2)});
}

// The polygon the same way: its world twin has the mapped vertices (reversed under a
// reflection, which flips the Newell normal); rays aimed exactly at vertices and edge
// points, where the bounded ray cannot decide and certified must fall back correctly.
TEST(Transform, ExactAndCertifiedPolygonMatchItsWorldSpaceTwin) {
  test::Rng rng(57);
  const Polygon poly = notched_polygon();
  long hits = 0, boundary = 0;
  certified::Stats st;
  for (int k = 0; k < 30; ++k) {
    const Affine m = random_affine(rng);
    std::vector<Vec3d> mapped;
    for (const Vec3d& p : poly.vertices) mapped.push_back(m.map(p));
    if (m.det() < 0) std::reverse(mapped.begin(), mapped.end());
    const Object pt = make_object("p", poly, m.transform()), pw = make_object("w", make_polygon(mapped));
    const std::size_t nv = poly.vertices.size();
    for (int i = 0; i < 60; ++i) {
      // a vertex, a point k/4 along an edge, or a point of the plane near the middle
      const std::size_t e = std::size_t(rng.integer(0, int(nv) - 1));
      const Vec3d a = poly.vertices[e], b = poly.vertices[(e + 1) % nv];
      const double x = rng.integer(-8, 8) / 4.0, y = rng.integer(-8, 8) / 4.0;
      const Vec3d target = i % 3 == 0   ? a
                           : i % 3 == 1 ? a + (rng.integer(1, 3) / 4.0) * (b - a)
                                        : Vec3d{x, y, x / 8 + y / 4 + 0.5};
      const Vec3d o{rng.integer(-40, 40) / 2.0, rng.integer(-40, 40) / 2.0, rng.integer(-40, 40) / 2.0};
      const Ray r{o, m.map(target) - o};
      if (r.dir == Vec3d{0, 0, 0}) continue;
      const auto x1 = intersect(pt, r, all_out, Tier::exact), x2 = intersect(pw, r, all_out, Tier::exact);
      ASSERT_TRUE(test::same_hit(x1, x2, all_out.outputs)) << test::describe(r);
      const auto c = intersect(pt, r, all_out, Tier::certified, &st);
      ASSERT_TRUE(test::same_hit(c, x1, all_out.outputs)) << test::describe(r);
      EXPECT_EQ(intersect(pt, r, Query{Mode::any, 0}, Tier::certified).has_value(), x1.has_value());
      if (!x1) continue;
      ++hits;
      boundary += x1->boundary;
      for (int j = 0; j < 3; ++j) EXPECT_TRUE(same_bits(x1->normal[j], x2->normal[j])) << test::describe(r);
      EXPECT_EQ(c->boundary, x1->boundary) << test::describe(r);
    }
  }
  RecordProperty("certified_fallbacks_on_vertex_and_edge_rays", std::to_string(st.fallbacks));
  EXPECT_GT(hits, 600);
  EXPECT_GT(boundary, 300) << "rays through vertices and edges";
}

TEST(Transform, CertifiedMeshAndPolygonOnGeneralMatricesEqualExactAndRarelyFallBack) {
  test::Rng rng(55);
  const Mesh bumpy = sets::bumpy_mesh(2);
  const Polygon poly = notched_polygon();
  certified::Stats st_mesh, st_poly;
  long n = 0, mesh_hits = 0, poly_hits = 0;
  for (int k = 0; k < 20; ++k) {
    const std::array<double, 16> m = general_matrix(rng);
    const Transform T = make_transform(m);
    const Object om = make_object("m", bumpy, T), op = make_object("p", poly, T);
    for (int i = 0; i < 150; ++i, ++n) {
      // ordinary rays: from a point around the object to a point in it (object space),
      // mapped to world space
      const Vec3d org = to_world_point(m, rng.in_box(-8, 8));
      const Vec3d tm = to_world_point(m, rng.in_box(-2.5, 2.5));
      const double x = rng.uniform(-2.5, 2.5), y = rng.uniform(-2.5, 2.5);
      const Vec3d tp = to_world_point(m, {x, y, x / 8 + y / 4 + 0.5});
      for (const auto& [o, target, st, hits] :
           {std::tuple{&om, tm, &st_mesh, &mesh_hits}, std::tuple{&op, tp, &st_poly, &poly_hits}}) {
        const Ray r{org, target - org};
        long pc = -2, pe = -3;
        const auto c = intersect(*o, r, all_out, Tier::certified, st, &pc);
        const auto e = intersect(*o, r, all_out, Tier::exact, nullptr, &pe);
        ASSERT_TRUE(test::same_hit(c, e, all_out.outputs)) << o->id << " " << test::describe(r);
        if (e) {
          ++*hits;
          EXPECT_EQ(pc, pe) << o->id << " " << test::describe(r);
          EXPECT_GT(dot(c->normal, e->normal), 1 - 1e-14) << "the normal within a few ulp";
        }
        EXPECT_EQ(intersect(*o, r, Query{Mode::any, 0}, Tier::certified).has_value(), e.has_value());
        const auto t_only = intersect(*o, r, Query{Mode::first, out::t}, Tier::certified);
        EXPECT_TRUE(test::same_hit(t_only, e, out::t)) << o->id << " " << test::describe(r);
      }
    }
  }
  RecordProperty("mesh_fallbacks", std::to_string(st_mesh.fallbacks));
  RecordProperty("polygon_fallbacks", std::to_string(st_poly.fallbacks));
  RecordProperty("rays", std::to_string(n));
  EXPECT_GT(mesh_hits, n / 5);
  EXPECT_GT(poly_hits, n / 5);
  EXPECT_LT(st_mesh.fallbacks, n / 100) << "mesh fallbacks on ordinary rays through general transforms";
  EXPECT_LT(st_poly.fallbacks, n / 100) << "polygon fallbacks on ordinary rays through general transforms";
}

// Two triangles whose exact t's differ by less than half an ulp round to the same t: a
// bounded ray cannot order them, so certified must ask exact (the nearer one wins, and at
// an exact tie the lower prim), whichever order the triangles are listed and walked in.
TEST(Transform, TransformedMeshTiedRoundedTsGoToTheExactFirst) {
  const Transform T = make_transform({3, 0, 0, 0.5, 0, 3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1});
  // world ray: object origin (0.25, 0.25, −1024), direction +z; t = 1024 + z of the triangle
  const Ray r{{1.25, 0.75, -3072}, {0, 0, 3}};
  auto flat = [](double z) { return std::vector<Vec3d>{{-1, -1, z}, {2, -1, z}, {-1, 2, z}}; };
  const double near_z = 1, far_z = 1 + 0x1p-50;  // 1025 and 1025 + 2^-50: both round to 1025
  for (const auto& [z0, z1, expected] :
       {std::tuple{far_z, near_z, 1L}, std::tuple{near_z, far_z, 0L}, std::tuple{near_z, near_z, 0L}}) {
    std::vector<Vec3d> v = flat(z0);
    for (const Vec3d& p : flat(z1)) v.push_back(p + Vec3d{0.125, 0, 0});  // distinct vertices
    const Mesh mesh = make_mesh(v, {{0, 1, 2}, {3, 4, 5}});
    // both triangles are decided hits with the same rounded t: the filter must not choose
    const certified::BRay br = to_object_bounded(T, r);
    for (std::size_t k = 0; k < mesh.triangle_count(); ++k)
      ASSERT_EQ(certified::filter(triangle_of(mesh, k), br, Query{Mode::first, out::t}).verdict, certified::Verdict::hit);
    EXPECT_EQ(certified::filter(mesh, br, Query{Mode::first, out::t}).verdict, certified::Verdict::undecided);
    EXPECT_EQ(certified::filter(mesh, br, Query{Mode::any, 0}).verdict, certified::Verdict::hit);
    const Object o = make_object("m", mesh, T);
    for (Tier t : {Tier::certified, Tier::exact}) {
      SCOPED_TRACE(tier_name(t));
      long prim = -2;
      const auto h = intersect(o, r, all_out, t, nullptr, &prim);
      ASSERT_TRUE(h);
      EXPECT_EQ(h->t, 1025);
      EXPECT_EQ(prim, expected) << "z0 " << z0 << " z1 " << z1;
    }
  }
}

TEST(Transform, RaysFromInsideATransformedClosedMeshNeverEscapeInCertified) {
  test::Rng rng(56);
  const Mesh cube = sets::cube_mesh(8);  // 768 triangles, integer vertices, [-4, 4]^3
  certified::Stats st;
  long n = 0, escapes = 0;
  for (int k = 0; k < 8; ++k) {
    const std::array<double, 16> m = general_matrix(rng);
    const Object o = make_object("c", cube, make_transform(m));
    // object-space rays from inside to vertices, edge points and face points, mapped to
    // world space: rounding moves them by ~1e-16, the origins stay ≥ 0.5 inside
    const auto rays = sets::rays_from_inside(8, std::uint64_t(200 + k), 500);
    for (std::size_t i = 0; i < rays.size(); ++i, ++n) {
      const Vec3d org = to_world_point(m, rays[i].origin);
      const Ray r{org, to_world_point(m, rays[i].origin + rays[i].dir) - org};
      const bool any = intersect(o, r, Query{Mode::any, 0}, Tier::certified, &st).has_value();
      long pc = -2;
      const auto first = intersect(o, r, all_out, Tier::certified, &st, &pc);
      if ((!any || !first) && ++escapes < 5) ADD_FAILURE() << "certified escapes: " << test::describe(r);
      if (i % 10 == 0) {
        long pe = -3;
        const auto e = intersect(o, r, all_out, Tier::exact, nullptr, &pe);
        ASSERT_TRUE(e) << "closed: the truth is a hit " << test::describe(r);
        EXPECT_TRUE(test::same_hit(first, e, all_out.outputs)) << test::describe(r);
        EXPECT_EQ(pc, pe) << test::describe(r);
      }
    }
  }
  EXPECT_EQ(escapes, 0);
  RecordProperty("certified_fallbacks", std::to_string(st.fallbacks));
  RecordProperty("certified_queries", std::to_string(st.rays));
}

TEST(Transform, TransformedMeshesAndPolygonsKeepRejectingBadInput) {
  const Transform T = make_transform({2, 0, 0, 1, 0, 1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1});
  // a transform on a mesh is accepted now, in code and in a scene file
  EXPECT_NO_THROW((void)make_object("m", sets::cube_mesh(1), T));
  auto read = [](const std::string& objects) {
    std::istringstream in(R"({"raycert_scene": 1, "objects": [)" + objects + "]}");
    try {
      const Scene s = read_scene(in, "scene.json");
      return std::string(s.objects.at(0).transform ? "transformed" : "plain");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  const std::string mesh = R"({"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                              "triangles": [[0, 1, 2]])";
  EXPECT_EQ(read(mesh + R"(, "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 5, 0, 0, 0, 1]})"), "transformed");
  // bad matrices and bad meshes are still errors naming the field
  EXPECT_NE(read(mesh + R"(, "transform": [1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1]})").find("singular"),
            std::string::npos);
  EXPECT_NE(read(mesh + R"(, "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 2, 1]})")
                .find("objects[0].transform[14]"),
            std::string::npos);
  EXPECT_NE(read(R"({"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]],
                     "triangles": [[0, 1, 2]], "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})")
                .find("no triangles (all 1 are degenerate)"),
            std::string::npos);
  EXPECT_NE(read(R"({"id": "m", "type": "mesh", "vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]], "degenerate": "error",
                     "triangles": [[0, 1, 2]], "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})")
                .find("objects[0].triangles[0]: the three vertices are collinear"),
            std::string::npos);
  EXPECT_THROW((void)make_object("p", make_polygon({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}), T), InputError);
}

TEST(Transform, BadMatricesAreClearErrors) {
  auto msg = [](const std::array<double, 16>& m) {
    try {
      (void)make_transform(m, "objects[1].transform");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(msg({1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1}).find("singular"), std::string::npos);
  EXPECT_NE(msg({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}).find("objects[1].transform[14]"), std::string::npos);
  EXPECT_NE(msg({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, INFINITY, 0, 0, 0, 0, 1}).find("transform[10]"), std::string::npos);
  // tiny but regular: 1e-200 scale is not singular (decided exactly), and it is accepted
  EXPECT_EQ(msg({0x1p-300, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), "accepted");
  // exactly singular although no entry is zero: rows 2 and 3 are multiples of row 1
  EXPECT_NE(msg({3, 5, 7, 1, 6, 10, 14, 2, 0.75, 1.25, 1.75, 0, 0, 0, 0, 1}).find("singular"), std::string::npos);
}

}  // namespace
}  // namespace raycert
