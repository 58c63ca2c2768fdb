// Rays from far away (origins 10^3 … 10^8 from the shape, the fuzz set far-origin) at the
// quadrics and the capped solids: certified decides them without exact (the quadratic is
// solved from near the shape, certified_detail.h's shifted_origin), and its answers are
// exact's bit for bit — first hit with t, point and normal, and every event of mode all.
#include <gtest/gtest.h>

#include "../support/compare.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/quadric_sets.h"

namespace raycert {
namespace {

using test::same_bits;

class FarOrigin : public ::testing::TestWithParam<sets::QuadricKind> {};

TEST_P(FarOrigin, CertifiedDecidesAndEqualsExact) {
  constexpr long n = 3000;
  const sets::ObjectSet set = sets::quadric_far_origin(GetParam(), 7, n);
  const Query first{Mode::first, out::t | out::point | out::normal};
  const Query all{Mode::all, out::t | out::point};
  certified::Stats st, st_all;
  long hits = 0;
  for (const auto& item : set.items) {
    const Object& o = set.objects[item.object];
    const auto c = intersect(o, item.ray, first, Tier::certified, &st);
    const auto e = intersect(o, item.ray, first, Tier::exact, nullptr);
    ASSERT_TRUE(test::same_hit(c, e, first.outputs)) << test::describe(item.ray);
    hits += c.has_value();
    const Crossings cx = crossings(o, item.ray, all, Tier::certified, &st_all);
    const Crossings ex = crossings(o, item.ray, all, Tier::exact, nullptr);
    ASSERT_EQ(cx.events.size(), ex.events.size()) << test::describe(item.ray);
    for (std::size_t k = 0; k < cx.events.size(); ++k) {
      EXPECT_EQ(cx.events[k].kind, ex.events[k].kind);
      EXPECT_TRUE(test::same_hit(cx.events[k].hit, ex.events[k].hit, all.outputs)) << test::describe(item.ray);
    }
  }
  EXPECT_GT(hits, n / 4) << "the set aims at the shape";
  EXPECT_LT(hits, n) << "and misses it sometimes";
  // below 1 in 10^3 (before the shift: 6–17 % of these rays fell back)
  EXPECT_LT(st.fallbacks * 1000, st.rays) << st.fallbacks << " fallbacks in " << st.rays << " first hits";
  EXPECT_LT(st_all.fallbacks * 1000, st_all.rays) << st_all.fallbacks << " fallbacks in " << st_all.rays << " event lists";
  RecordProperty("fallbacks", std::to_string(st.fallbacks + st_all.fallbacks));
}

INSTANTIATE_TEST_SUITE_P(Quadrics, FarOrigin,
                         ::testing::Values(sets::QuadricKind::ellipsoid, sets::QuadricKind::hyperboloid,
                                           sets::QuadricKind::cylinder, sets::QuadricKind::cone,
                                           sets::QuadricKind::transformed_cylinder, sets::QuadricKind::sphere),
                         [](const auto& info) {
                           std::string name = sets::quadric_kind_name(info.param);
                           for (char& ch : name)
                             if (ch == ' ') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace raycert
