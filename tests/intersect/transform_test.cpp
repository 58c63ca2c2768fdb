// Affine transforms: the ray is mapped by M⁻¹ (t unchanged), points are on the world ray,
// normals go back by (M⁻¹)ᵀ. The exact tier on a transformed object is checked against the
// exact tier on the same shape built directly in world space (an integer M maps integer
// vertices and planes exactly), so two independent exact paths must agree bit for bit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/trace.h"

namespace raycert {
namespace {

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
