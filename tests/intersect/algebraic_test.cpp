// Algebraic surface: the typed test over the four tiers on the degree-8 surface
// x⁸ + y⁸ + z⁸ = 2 (convex: points (±1, ±1, 0) and their permutations, normals (±1, ±1, 0));
// the algebraic torus against the torus (two exact paths: the torus's own quartic with its
// origin moved, and the general substitution); a ray lying in the monkey saddle
// (degenerate); an eighth-order contact; and every ray of the fuzz sets (certified equals
// exact).
#include <gtest/gtest.h>

#include <vector>

#include "../support/compare.h"
#include "four_tiers.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/polynomial_sets.h"

namespace raycert {
namespace {

Algebraic degree8() { return make_algebraic({{8, 0, 0, 1}, {0, 8, 0, 1}, {0, 0, 8, 1}, {0, 0, 0, -2}}); }

template <class T>
class AlgebraicTiers : public ::testing::Test {};
TYPED_TEST_SUITE(AlgebraicTiers, test::FourTiers);

TYPED_TEST(AlgebraicTiers, KnownHitsAndMissesOnADegree8Surface) {
  std::vector<test::SurfacePoint> pts;
  for (const double a : {1.0, -1.0})
    for (const double b : {1.0, -1.0})
      for (const Vec3d& p : {Vec3d{a, b, 0}, Vec3d{a, 0, b}, Vec3d{0, a, b}}) pts.push_back({p, p});
  test::expect_known_rays<TypeParam>(degree8(), pts, test::AllEvents{2, EventKind::cross}, 9201, 120);
}

const Query first_t{Mode::first, out::t | out::point}, all_t{Mode::all, out::t};

// The algebraic torus and the torus: the same events, bit for bit, in exact; certified
// equals exact on each.
TEST(AlgebraicSurface, TheAlgebraicTorusIsTheTorus) {
  const Object torus = make_object("t", make_torus(3.75, 1.25));
  const sets::ObjectSet s = sets::poly_sets()[1].make(sets::PolyKind::algebraic_torus, 11, 150);  // tangent
  const sets::ObjectSet u = sets::poly_sets()[0].make(sets::PolyKind::algebraic_torus, 12, 150);  // uniform
  ASSERT_EQ(sets::poly_sets()[1].name, "tangent");
  long hits = 0;
  for (const sets::ObjectSet* set : {&s, &u})
    for (const auto& item : set->items) {
      const Object& alg = set->objects[item.object];
      const Ray& r = item.ray;
      const Crossings a = crossings(alg, r, all_t, Tier::exact), t = crossings(torus, r, all_t, Tier::exact);
      ASSERT_EQ(a.events.size(), t.events.size()) << test::describe(r);
      for (std::size_t k = 0; k < a.events.size(); ++k) {
        EXPECT_EQ(a.events[k].hit.t, t.events[k].hit.t) << test::describe(r);
        // a surface crosses where the solid enters or leaves, touches where it touches
        EXPECT_EQ(a.events[k].kind == EventKind::touch, t.events[k].kind == EventKind::touch) << test::describe(r);
      }
      const auto ca = intersect(alg, r, first_t, Tier::certified), ea = intersect(alg, r, first_t, Tier::exact);
      ASSERT_TRUE(test::same_hit(ca, ea, first_t.outputs)) << test::describe(r);
      hits += bool(ea);
    }
  EXPECT_GT(hits, 100);
}

TEST(AlgebraicSurface, ARayInTheSurfaceIsDegenerateOneBesideItIsNot) {
  // x³ − 3xy² − z = 0 contains the line x = z = 0
  const Object saddle = make_object("m", make_algebraic({{3, 0, 0, 1}, {1, 2, 0, -3}, {0, 0, 1, -1}}));
  const Ray in{{0, -2, 0}, {0, 1, 0}, 0.5};
  for (const Tier tier : {Tier::exact, Tier::certified, Tier::robust, Tier::fast}) {
    SCOPED_TRACE(tier_name(tier));
    const auto h = intersect(saddle, in, first_t, tier);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->t, 0.5);
    EXPECT_TRUE(h->degenerate);
  }
  // 2^-60 above the line (z = 2^-60): the surface z = x³ − 3xy² meets it where x(x² − 3y²) = 2^-60,
  // not at a t the ray lies in; exact and certified agree and nothing is degenerate
  const Ray beside{{0, -2, 0x1p-60}, {0, 1, 0}};
  const auto e = intersect(saddle, beside, first_t, Tier::exact), c = intersect(saddle, beside, first_t, Tier::certified);
  EXPECT_TRUE(test::same_hit(c, e, first_t.outputs));
  EXPECT_FALSE(e && e->degenerate);
}

TEST(AlgebraicSurface, AnEighthOrderContactIsATouch) {
  // along z through (1, 1, 0): x⁸ + y⁸ + z⁸ − 2 = z⁸, a root of multiplicity 8 at t = 2
  const Object o = make_object("d", degree8());
  const Ray r{{1, 1, -2}, {0, 0, 1}};
  for (const Tier tier : {Tier::exact, Tier::certified}) {
    SCOPED_TRACE(tier_name(tier));
    const auto h = intersect(o, r, first_t, tier);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->t, 2);
    EXPECT_TRUE(h->tangent);
    const Crossings x = crossings(o, r, all_t, tier);
    ASSERT_EQ(x.events.size(), 1u);
    EXPECT_EQ(int(x.events[0].kind), int(EventKind::touch));
  }
  // 1 ulp outside (x = 1 + 2^-52): a miss; 1 ulp inside: two crossings 2 ∓ ε
  const Ray out{{std::nextafter(1.0, 2.0), 1, -2}, {0, 0, 1}}, inside{{std::nextafter(1.0, 0.0), 1, -2}, {0, 0, 1}};
  for (const Tier tier : {Tier::exact, Tier::certified}) {
    EXPECT_FALSE(intersect(o, out, first_t, tier)) << tier_name(tier);
    EXPECT_EQ(crossings(o, inside, all_t, tier).events.size(), 2u) << tier_name(tier);
  }
}

TEST(AlgebraicSets, CertifiedEqualsExactOnEveryGenerator) {
  long compared = 0;
  for (const sets::PolyKind k : {sets::PolyKind::algebraic_torus, sets::PolyKind::cubic, sets::PolyKind::degree8}) {
    SCOPED_TRACE(sets::poly_kind_name(k));
    for (const auto& g : sets::poly_sets()) {
      if (!g.applies(k)) continue;
      SCOPED_TRACE(g.name);
      const sets::ObjectSet s = g.make(k, 78, 100);
      for (const auto& item : s.items) {
        const Object& o = s.objects[item.object];
        const auto e = intersect(o, item.ray, first_t, Tier::exact);
        const auto c = intersect(o, item.ray, first_t, Tier::certified);
        ASSERT_TRUE(test::same_hit(c, e, first_t.outputs)) << test::describe(item.ray);
        const Crossings xe = crossings(o, item.ray, all_t, Tier::exact), xc = crossings(o, item.ray, all_t, Tier::certified);
        ASSERT_EQ(xe.events.size(), xc.events.size()) << test::describe(item.ray);
        for (std::size_t j = 0; j < xe.events.size(); ++j) {
          EXPECT_EQ(xe.events[j].hit.t, xc.events[j].hit.t) << test::describe(item.ray);
          EXPECT_EQ(int(xe.events[j].kind), int(xc.events[j].kind)) << test::describe(item.ray);
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

}  // namespace
}  // namespace raycert
