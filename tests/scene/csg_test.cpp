// CSG (src/raycert/csg/csg.h): the answers on coincident, nearly coincident and tangent
// faces are derived by hand in each test's comment and asserted on exact; certified must
// equal exact event by event (on those scenes and on random rays through a 20-primitive
// CSG); fast and robust give the hand answers where the faces' t's are exact doubles.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/csg/csg.h"
#include "raycert/exact/trace.h"
#include "raycert/scene/scene_io.h"

namespace raycert {
namespace {

Scene scene(const std::string& objects) {
  std::istringstream in("{\"raycert_scene\": 1, \"objects\": [" + objects + "]}");
  return read_scene(in, "scene.json");
}

std::string box(const std::string& id, Vec3d lo, Vec3d hi) {
  auto v = [](Vec3d p) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << p.x << ", " << p.y << ", " << p.z << "]";
    return s.str();
  };
  return "{\"id\": \"" + id + "\", \"type\": \"box\", \"min\": " + v(lo) + ", \"max\": " + v(hi) + "}";
}

std::string csg(const std::string& id, const std::string& op, const std::vector<std::string>& children) {
  std::string s = "{\"id\": \"" + id + "\", \"type\": \"csg\", \"op\": \"" + op + "\", \"children\": [";
  for (std::size_t i = 0; i < children.size(); ++i) s += (i ? ", " : "") + children[i];
  return s + "]}";
}

Ray ray(Vec3d o, Vec3d d) { return Ray{o, d, 0, INFINITY}; }

struct Ev {
  double t;
  std::string kind;
};

std::vector<Ev> events(const Scene& s, const Ray& r, Tier tier, Query q = Query{Mode::all, out::t}) {
  std::vector<Ev> out;
  for (const auto& e : trace_all(s, r, q, tier).events) out.push_back({e.hit.t, e.kind});
  return out;
}

void expect_events(const std::vector<Ev>& got, const std::vector<Ev>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].t, want[k].t) << what << " event " << k;
    EXPECT_EQ(got[k].kind, want[k].kind) << what << " event " << k;
  }
}

// A = [0,1]³, B = [1,2]×[0,1]², sharing the face x = 1; the ray along x at y = z = 0.5 from
// x = −1 meets x = 0, 1, 2 at t = 1, 2, 3.
//   A − B: A's interior minus B's: enter at t = 1, leave at 2 (the shared face stays A's
//          boundary, normal +x from A);
//   A ∪ B: enter at 1, leave at 3, no event at the shared face;
//   A ∩ B: only the face in common, no interior: a miss.
TEST(Csg, CubeMinusCubeSharingAFace) {
  const std::string A = box("a", {0, 0, 0}, {1, 1, 1}), B = box("b", {1, 0, 0}, {2, 1, 1});
  const Ray r = ray({-1, 0.5, 0.5}, {1, 0, 0});
  for (Tier tier : all_tiers) {
    const std::string name = tier_name(tier);
    expect_events(events(scene(csg("d", "difference", {A, B})), r, tier), {{1, "enter"}, {2, "leave"}}, name + " A−B");
    expect_events(events(scene(csg("u", "union", {A, B})), r, tier), {{1, "enter"}, {3, "leave"}}, name + " A∪B");
    expect_events(events(scene(csg("i", "intersection", {A, B})), r, tier), {}, name + " A∩B");
    const auto h = trace_first(scene(csg("d", "difference", {A, B})), r, Query{Mode::first, out::t | out::normal}, tier);
    ASSERT_TRUE(h) << name;
    EXPECT_EQ(h->hit.t, 1) << name;
    EXPECT_EQ(h->hit.normal, (Vec3d{-1, 0, 0})) << name;
    // from inside A − B, the first boundary point is the shared face, A's normal +x
    const auto in = trace_first(scene(csg("d", "difference", {A, B})), ray({0.5, 0.5, 0.5}, {1, 0, 0}),
                                Query{Mode::first, out::t | out::normal}, tier);
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(in->hit.t, 0.5) << name;
    EXPECT_EQ(in->hit.normal, (Vec3d{1, 0, 0})) << name;
    EXPECT_FALSE(trace_first(scene(csg("i", "intersection", {A, B})), r, Query{Mode::any, 0}, tier)) << name;
  }
}

// A = [−1, e]×[−1,1]², B = [1.5e, 1]×[−1,1]² with e = 2^-54: a gap of 2^-55 between A's
// face and B's. From x = −2 along x: x = −1, e, 1.5e, 1 at t = 1, 2 + e, 2 + 1.5e, 3; the
// middle two round to the same double 2. A ∪ B has the gap: enter, leave, enter, leave
// (exact); certified must say the same (its rounded t's tie, so it asks exact). fast and
// robust see one t and merge the gap away (docs/guarantees.md says so).
TEST(Csg, FaceTwoToTheMinus55BeyondAnother) {
  const double e = 0x1p-54;
  const Scene s = scene(csg("u", "union", {box("a", {-1, -1, -1}, {e, 1, 1}), box("b", {1.5 * e, -1, -1}, {1, 1, 1})}));
  const Ray r = ray({-2, 0, 0}, {1, 0, 0});
  const std::vector<Ev> want = {{1, "enter"}, {2, "leave"}, {2, "enter"}, {3, "leave"}};
  expect_events(events(s, r, Tier::exact), want, "exact");
  certified::Stats st;
  const auto c = trace_all(s, r, Query{Mode::all, out::t}, Tier::certified, &st);
  std::vector<Ev> got;
  for (const auto& ev : c.events) got.push_back({ev.hit.t, ev.kind});
  expect_events(got, want, "certified");
  EXPECT_EQ(st.fallbacks, 1);
  expect_events(events(s, r, Tier::fast), {{1, "enter"}, {3, "leave"}}, "fast");
  // the same faces without the gap (B from e): one solid, in every tier
  const Scene joined = scene(csg("u", "union", {box("a", {-1, -1, -1}, {e, 1, 1}), box("b", {e, -1, -1}, {1, 1, 1})}));
  for (Tier tier : all_tiers) expect_events(events(joined, r, tier), {{1, "enter"}, {3, "leave"}}, tier_name(tier));
}

// The box [0,1]³ and the sphere of radius 1/2 at (0.5, 0.5, 1.5), tangent to the box's top
// face at (0.5, 0.5, 1).
// Along z at x = y = 0.5 from z = −1: the box is [1, 2] in t, the sphere [2, 3], meeting at 2.
//   box ∪ sphere: enter 1, leave 3;   box − sphere: enter 1, leave 2;
//   sphere − box: enter 2, leave 3;   box ∩ sphere: only the contact point: nothing.
// The rays tangent to the sphere at the contact point lie in the top face. Along x at
// y = 0.5, z = 1 from x = −1: the box alone reports the face as one touch at t = 1 (the first
// t of the overlap), the sphere a touch at t = 1.5. Each is a touch of the CSG where
// flipping that child would flip it:
//   box − sphere: the box's touch only (flipping the sphere at 1.5 changes nothing: the box
//   is not entered); box ∪ sphere: both; sphere − box: the sphere's only.
TEST(Csg, SphereTangentToABoxFace) {
  const std::string B = box("b", {0, 0, 0}, {1, 1, 1});
  const std::string S = R"({"id": "s", "type": "sphere", "center": [0.5, 0.5, 1.5], "radius": 0.5})";
  const Ray along = ray({-1, 0.5, 1}, {1, 0, 0}), up = ray({0.5, 0.5, -1}, {0, 0, 1});
  for (Tier tier : all_tiers) {
    const std::string name = tier_name(tier);
    expect_events(events(scene(csg("u", "union", {B, S})), up, tier), {{1, "enter"}, {3, "leave"}}, name + " B∪S");
    expect_events(events(scene(csg("d", "difference", {B, S})), up, tier), {{1, "enter"}, {2, "leave"}}, name + " B−S");
    expect_events(events(scene(csg("d", "difference", {S, B})), up, tier), {{2, "enter"}, {3, "leave"}}, name + " S−B");
    expect_events(events(scene(csg("i", "intersection", {B, S})), up, tier), {}, name + " B∩S");
  }
  expect_events(events(scene(csg("d", "difference", {B, S})), along, Tier::exact), {{1, "touch"}}, "exact B−S");
  expect_events(events(scene(csg("u", "union", {B, S})), along, Tier::exact), {{1, "touch"}, {1.5, "touch"}}, "exact B∪S");
  expect_events(events(scene(csg("d", "difference", {S, B})), along, Tier::exact), {{1.5, "touch"}}, "exact S−B");
  for (const char* op : {"difference", "union", "intersection"}) {
    const Scene s = scene(csg("c", op, {B, S}));
    expect_events(events(s, along, Tier::certified), events(s, along, Tier::exact), std::string("certified ") + op);
  }
}

// ((A − B) − C) with A = [0,10]×[−1,1]², B = [2,4]×…, C = [3,6]×… (overlapping B), and the
// nested difference A − (B − C) = A − [2,3): along x from x = −1 (t = x + 1):
//   (A − B) − C: in [0,2] and [6,10]: enter 1, leave 3, enter 7, leave 11;
//   A − (B − C): B − C = [2,3); so A minus it: in [0,2] and [3,10]: enter 1, leave 3, enter 4, leave 11.
// At t = 7 (x = 6) the ray leaves C through C's +x face; the difference flips its normal to
// −x, out of the result (towards the part C removed).
TEST(Csg, NestedDifferences) {
  const std::string A = box("a", {0, -1, -1}, {10, 1, 1}), B = box("b", {2, -1, -1}, {4, 1, 1}),
                    C = box("c", {3, -1, -1}, {6, 1, 1});
  const Ray r = ray({-1, 0, 0}, {1, 0, 0});
  for (Tier tier : all_tiers) {
    const std::string name = tier_name(tier);
    const Scene s1 = scene(csg("x", "difference", {csg("ab", "difference", {A, B}), C}));
    expect_events(events(s1, r, tier), {{1, "enter"}, {3, "leave"}, {7, "enter"}, {11, "leave"}}, name + " (A−B)−C");
    const Scene s2 = scene(csg("x", "difference", {A, csg("bc", "difference", {B, C})}));
    expect_events(events(s2, r, tier), {{1, "enter"}, {3, "leave"}, {4, "enter"}, {11, "leave"}}, name + " A−(B−C)");
    const auto e = trace_all(s1, r, Query{Mode::all, out::t | out::normal}, tier).events;
    ASSERT_EQ(e.size(), 4u);
    EXPECT_EQ(e[2].hit.normal, (Vec3d{-1, 0, 0})) << name;
    EXPECT_EQ(e[2].prim, 2) << name;  // the leaves a, b, c are 0, 1, 2
    EXPECT_EQ(e[1].prim, 1) << name;
  }
}

// A difference whose first child is missed is a miss without the others: with a second
// child that would have been hit, the answer is the same miss, and an intersection with a
// missed child is a miss.
TEST(Csg, EarlyMisses) {
  const std::string far = box("a", {10, 10, 10}, {11, 11, 11}), near = box("b", {-1, -1, -1}, {1, 1, 1});
  const Ray r = ray({-5, 0, 0}, {1, 0, 0});
  for (Tier tier : all_tiers) {
    EXPECT_FALSE(trace_first(scene(csg("d", "difference", {far, near})), r, Query{}, tier));
    EXPECT_FALSE(trace_first(scene(csg("i", "intersection", {near, far})), r, Query{}, tier));
    EXPECT_TRUE(trace_first(scene(csg("u", "union", {far, near})), r, Query{}, tier));
  }
}

// Transforms: a node's transform carries into its children. A unit cylinder scaled by 0.5
// and a box, both under a translation by (10, 0, 0): box [9, 11]×[−1,1]² minus the
// cylinder of radius 0.5 about the z axis through (10, 0): along x at y = z = 0 from x = 0,
// enter 9, leave 9.5, enter 10.5, leave 11.
TEST(Csg, TransformOfTheNodeCarriesIntoTheChildren) {
  const std::string cyl =
      R"({"id": "h", "type": "cylinder", "transform": [0.5,0,0,0, 0,0.5,0,0, 0,0,1,0, 0,0,0,1]})";
  const std::string node = R"({"id": "x", "type": "csg", "op": "difference", "transform": [1,0,0,10, 0,1,0,0, 0,0,1,0, 0,0,0,1], "children": [)" +
                           box("b", {-1, -1, -1}, {1, 1, 1}) + ", " + cyl + "]}";
  const Scene s = scene(node);
  for (Tier tier : all_tiers)
    expect_events(events(s, ray({0, 0, 0}, {1, 0, 0}), tier),
                  {{9, "enter"}, {9.5, "leave"}, {10.5, "enter"}, {11, "leave"}}, tier_name(tier));
  // and it writes back to the same scene
  std::istringstream in("{\"raycert_scene\": 1, \"objects\": [" + object_json(s.objects[0]) + "]}");
  const Scene back = read_scene(in, "back.json");
  expect_events(events(back, ray({0, 0, 0}, {1, 0, 0}), Tier::exact), events(s, ray({0, 0, 0}, {1, 0, 0}), Tier::exact),
                "read back");
}

// A drilled block of 20 primitives (a box minus 18 cylinders of three axes, unioned with a
// sphere), random rays: certified equals exact ray by ray in mode first (t, point, normal)
// and mode all (every event).
std::string drilled(int holes_per_axis) {
  std::vector<std::string> kids = {box("block", {-4, -4, -4}, {4, 4, 4})};
  int n = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < holes_per_axis; ++k) {
      const double c = -3 + 6.0 * (k + 0.5) / holes_per_axis, r = 0.45;
      // the unit cylinder along z, scaled to radius r, turned onto the axis, moved to c
      std::ostringstream m;
      m.precision(17);
      if (axis == 2) m << "[" << r << ",0,0," << c << ", 0," << r << ",0," << -c << ", 0,0,1,0, 0,0,0,1]";
      if (axis == 0) m << "[0,0,1,0, " << r << ",0,0," << c << ", 0," << r << ",0," << c << ", 0,0,0,1]";
      if (axis == 1) m << "[0," << r << ",0," << c << ", 0,0,1,0, " << r << ",0,0," << -c << ", 0,0,0,1]";
      kids.push_back(R"({"id": "h)" + std::to_string(n++) + R"(", "type": "cylinder", "transform": )" + m.str() + "}");
    }
  return csg("part", "union",
             {csg("drilled", "difference", kids), R"({"id": "ball", "type": "sphere", "center": [4, 4, 4], "radius": 1.5})"});
}

TEST(Csg, DrilledBlockCertifiedEqualsExact) {
  const Scene s = scene(drilled(6));
  ASSERT_EQ(s.objects[0].csg->leaves, 20u);
  test::Rng rng(77);
  certified::Stats st;
  int hits = 0;
  for (int i = 0; i < 150; ++i) {
    const Vec3d o{rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-9, 9)};
    const Vec3d target{rng.uniform(-4, 5), rng.uniform(-4, 5), rng.uniform(-4, 5)};
    const Ray r = ray(o, target - o);
    const Query q{Mode::first, out::t | out::point | out::normal};
    const auto e = trace_first(s, r, q, Tier::exact);
    const auto c = trace_first(s, r, q, Tier::certified, &st);
    ASSERT_EQ(e.has_value(), c.has_value()) << i;
    if (e) {
      ++hits;
      EXPECT_EQ(e->hit.t, c->hit.t) << i;
      EXPECT_EQ(e->hit.point, c->hit.point) << i;
      EXPECT_EQ(e->prim, c->prim) << i;
    }
    if (i % 5 == 0) expect_events(events(s, r, Tier::certified), events(s, r, Tier::exact), "all " + std::to_string(i));
  }
  EXPECT_GT(hits, 60);
  std::printf("drilled block: %d of 150 rays hit; certified fell back on %lld of %lld\n", hits, st.fallbacks, st.rays);
}

// Bad CSG input names the field.
TEST(Csg, BadInputNamesTheField) {
  const auto error_of = [](const std::string& objects) -> std::string {
    try {
      (void)scene(objects);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string A = box("a", {0, 0, 0}, {1, 1, 1});
  EXPECT_NE(error_of(csg("c", "union", {A, R"({"id": "p", "type": "plane", "normal": [0,0,1], "d": 0})"}))
                .find("objects[0].children[1].type"),
            std::string::npos);
  EXPECT_NE(error_of(csg("c", "xor", {A})).find("objects[0].op"), std::string::npos);
  EXPECT_NE(error_of(csg("c", "union", {})).find("objects[0].children"), std::string::npos);
  EXPECT_NE(error_of(csg("c", "union", {A, A})).find("duplicate id 'a'"), std::string::npos);
  EXPECT_NE(error_of(csg("a", "union", {A})).find("duplicate id 'a'"), std::string::npos);
  std::string deep = A;
  for (int k = 0; k < max_csg_depth + 1; ++k) deep = csg("n" + std::to_string(k), "union", {deep});
  EXPECT_NE(error_of(deep).find("nested deeper"), std::string::npos);
  EXPECT_NE(error_of(R"({"id": "c", "type": "csg", "op": "union", "children": [)" + A + R"(], "extra": 1})").find("extra"),
            std::string::npos);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

WorkCounts since(const WorkCounts& before) {
  const WorkCounts& now = work_counts();
  return {now.queries - before.queries, now.lists - before.lists, now.with_outputs - before.with_outputs};
}

// Compute only what the query asks for. 20 spheres on the x axis (centres 0, 3, …, 57,
// radius 1), all on the ray. Without the scene's BVH: mode first with the normal asks each
// sphere for t only and the winner once more for its normal (21 queries, 1 with outputs),
// builds no event list; mode any stops at the first sphere; t alone asks for nothing more.
// With the BVH (read_scene builds it for 8 objects or more) the boxes beyond the first hit
// are not opened: at most a leaf's 4 spheres and the winner again.
TEST(Work, ASceneWithoutCsgBuildsNoEventListAndOneNormal) {
  std::string objects;
  for (int k = 0; k < 20; ++k)
    objects += std::string(k ? ", " : "") + R"({"id": "s)" + std::to_string(k) + R"(", "type": "sphere", "center": [)" +
               std::to_string(3 * k) + ", 0, 0], \"radius\": 1}";
  const Scene indexed = scene(objects);
  ASSERT_TRUE(indexed.index);
  Scene linear = indexed;
  linear.index = nullptr;
  const Ray r = ray({-5, 0, 0}, {1, 0, 0});
  for (Tier tier : all_tiers)
    for (const Scene* s : {static_cast<const Scene*>(&linear), &indexed}) {
      const std::string name = std::string(tier_name(tier)) + (s == &linear ? " linear" : " indexed");
      WorkCounts before = work_counts();
      const auto h = trace_first(*s, r, Query{Mode::first, out::t | out::normal}, tier);
      WorkCounts w = since(before);
      ASSERT_TRUE(h) << name;
      EXPECT_EQ(h->object, 0u) << name;
      EXPECT_EQ(h->hit.normal, (Vec3d{-1, 0, 0})) << name;
      if (s == &linear) EXPECT_EQ(w.queries, 21) << name;
      else EXPECT_LE(w.queries, 5) << name;
      EXPECT_EQ(w.with_outputs, 1) << name;
      EXPECT_EQ(w.lists, 0) << name;
      before = work_counts();
      (void)trace_first(*s, r, Query{Mode::any, out::t}, tier);
      EXPECT_EQ(since(before).queries, 1) << name;
      before = work_counts();
      (void)trace_first(*s, r, Query{Mode::first, out::t}, tier);
      w = since(before);
      if (s == &linear) EXPECT_EQ(w.queries, 20) << name;
      else EXPECT_LE(w.queries, 4) << name;
      EXPECT_EQ(w.with_outputs, 0) << name;
    }
}

// Through the 20-primitive drilled block: mode first with the normal builds the children's
// event lists with t only and one leaf's again for the normal. A ray that misses the CSG's
// box (the union's: [−4, 5.5]³) costs that box test and nothing else: one list, the union's,
// ended by the box. A ray through the union's box beside the block (x = 5.3, along y, at
// z = 2.6: outside the block, through the sphere's box but 1.91 from the sphere's centre in
// xz) builds the union's list, the difference's (ended by its box, the block's) and the
// sphere's: three, without the block or any of the 18 holes.
TEST(Work, CsgBuildsOneNormalAndSkipsWhatIsSettled) {
  const Scene s = scene(drilled(6));
  const Ray hit = ray({-9, 0.1, 0.2}, {1, 0, 0}), miss = ray({-9, 4.5, -6}, {0, 0, 1}),
            beside = ray({5.3, -9, 2.6}, {0, 1, 0});
  for (Tier tier : all_tiers) {
    const std::string name = tier_name(tier);
    WorkCounts before = work_counts();
    const auto h = trace_first(s, hit, Query{Mode::first, out::t | out::normal}, tier);
    WorkCounts w = since(before);
    ASSERT_TRUE(h) << name;
    EXPECT_EQ(h->hit.t, 5) << name;  // the block's face x = −4
    EXPECT_EQ(h->hit.normal, (Vec3d{-1, 0, 0})) << name;
    EXPECT_EQ(w.with_outputs, 1) << name;
    EXPECT_EQ(w.queries, 1) << name;
    before = work_counts();
    EXPECT_FALSE(trace_first(s, miss, Query{Mode::first, out::t | out::normal}, tier)) << name;
    w = since(before);
    EXPECT_EQ(w.lists, 1) << name;
    EXPECT_EQ(w.with_outputs, 0) << name;
    before = work_counts();
    EXPECT_FALSE(trace_first(s, beside, Query{Mode::first, out::t | out::normal}, tier)) << name;
    w = since(before);
    EXPECT_EQ(w.lists, 3) << name;
    EXPECT_EQ(w.with_outputs, 0) << name;
  }
}

// A normal from a subtracted child comes back flipped through the leaf re-run: the ray
// starts inside the hole along z at (−2.5, 2.5) and enters the block through the hole's
// wall at t = 0.45; the cylinder's outward normal +y comes back as −y, the same as mode
// all's first event.
TEST(Work, DeferredNormalOfASubtractedChildIsFlipped) {
  const Scene s = scene(drilled(6));
  const Ray r = ray({-2.5, 2.5, 0.1}, {0, 1, 0});  // starts inside the hole along z at (−2.5, 2.5)
  for (Tier tier : all_tiers) {
    const auto first = trace_first(s, r, Query{Mode::first, out::t | out::normal}, tier);
    const auto all = trace_all(s, r, Query{Mode::all, out::t | out::normal}, tier);
    ASSERT_TRUE(first) << tier_name(tier);
    ASSERT_FALSE(all.events.empty()) << tier_name(tier);
    EXPECT_EQ(first->hit.t, all.events.front().hit.t) << tier_name(tier);
    EXPECT_EQ(first->hit.normal, all.events.front().hit.normal) << tier_name(tier);
    EXPECT_EQ(first->prim, all.events.front().prim) << tier_name(tier);
    EXPECT_LT(first->hit.normal.y, 0) << tier_name(tier);  // out of the block, into the hole
  }
}

}  // namespace
}  // namespace raycert
