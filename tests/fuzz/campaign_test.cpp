// Short seeded campaigns (fuzz/raycert/fuzz/campaign.h) over every family:
//  * certified never disagrees with exact; every ray falls in exactly one class;
//  * a run sharded three ways and merged equals the unsharded run (counts and histograms);
//  * threads do not change the result;
//  * reproducers written and read back re-judge to the same metrics;
//  * every object survives object_json and the scene reader unchanged;
//  * the naive plug-in (examples/naive_plugin) is caught.
#include <gtest/gtest.h>

#include <sstream>

#include "../support/compare.h"
#include "raycert/fuzz/campaign.h"
#include "raycert/sets/families.h"
#include "raycert/fuzz/plugin_loader.h"
#include "raycert/fuzz/report.h"
#include "raycert/scene/scene_io.h"

namespace raycert::fuzz {
namespace {

std::vector<Subject> our_tiers() {
  return {tier_subject(Tier::fast), tier_subject(Tier::robust), tier_subject(Tier::certified)};
}

Options quick(long rays) {
  Options o;
  o.seed = 17;
  o.rays = rays;
  o.threads = 2;
  o.progress = false;
  return o;
}


void expect_same(const Results& a, const Results& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t k = 0; k < a.runs.size(); ++k) {
    const RunStats &x = a.runs[k], &y = b.runs[k];
    const std::string what = x.family + " " + x.generator + " " + x.subject;
    EXPECT_EQ(x.family + x.generator + x.subject, y.family + y.generator + y.subject);
    EXPECT_EQ(x.rays, y.rays) << what;
    EXPECT_EQ(x.classes, y.classes) << what;
    EXPECT_EQ(x.degenerate_agree, y.degenerate_agree) << what;
    EXPECT_EQ(x.fallbacks, y.fallbacks) << what;
    EXPECT_EQ(x.t_ulp.count, y.t_ulp.count) << what;
    EXPECT_EQ(x.t_ulp.max, y.t_ulp.max) << what;
    EXPECT_EQ(x.point_ulp.count, y.point_ulp.count) << what;
    EXPECT_EQ(x.point_distance.count, y.point_distance.count) << what;
    EXPECT_EQ(x.normal_angle.count, y.normal_angle.count) << what;
    EXPECT_EQ(x.uv_error.count, y.uv_error.count) << what;
  }
}

TEST(Campaign, CertifiedNeverDisagreesAndEveryRayHasOneClass) {
  const Results r = run_campaign(quick(48), our_tiers());
  std::size_t generators = 0;
  for (const auto& f : sets::families()) generators += f.generators.size();
  ASSERT_EQ(r.runs.size(), 3 * generators);
  std::uint64_t fast_bad = 0, degenerate = 0, rejected = 0;
  for (const RunStats& s : r.runs) {
    const std::string what = s.family + " " + s.generator + " " + s.subject;
    EXPECT_EQ(s.rays, 48u) << what;
    std::uint64_t sum = 0;
    for (auto c : s.classes) sum += c;
    EXPECT_EQ(sum, s.rays) << what << ": the classes partition the rays";
    EXPECT_LE(s.degenerate_agree, s.classes[std::size_t(RayClass::degenerate)]) << what;
    if (s.subject == "certified") EXPECT_EQ(s.disagreements(), 0u) << what;
    // certified's t is the correctly rounded one on every ray both hit, degenerate ones too
    if (s.subject == "certified") EXPECT_EQ(s.t_differs(), 0u) << what;
    if (s.subject == "fast") fast_bad += s.disagreements();
    degenerate += s.classes[std::size_t(RayClass::degenerate)];
    rejected += s.classes[std::size_t(RayClass::rejected)];
  }
  EXPECT_GT(fast_bad, 0u) << "the hard generators catch the fast tier somewhere";
  EXPECT_GT(degenerate, 0u) << "the feature generators are exactly degenerate";
  EXPECT_GT(rejected, 0u) << "raw-bits makes invalid rays";
}

TEST(Campaign, ShardsMergeToTheUnshardedRunAndThreadsDoNotMatter) {
  Options o = quick(64);
  o.families = {"triangle", "box", "cylinder", "cone", "mesh", "transformed cylinder"};
  const Results whole = run_campaign(o, our_tiers());
  std::vector<Results> parts;
  for (int i = 0; i < 3; ++i) {
    Options s = o;
    s.shard = i;
    s.shards = 3;
    s.threads = 1 + i % 2;
    parts.push_back(run_campaign(s, our_tiers()));
  }
  // through results.json, as `raycert merge` reads them
  std::vector<Results> read;
  for (const Results& p : parts) {
    std::stringstream ss;
    write_results_json(p, ss);
    read.push_back(read_results_json(ss, "part.json"));
  }
  expect_same(merge(read), whole);
  Options one = o;
  one.threads = 1;
  expect_same(run_campaign(one, our_tiers()), whole);
}

TEST(Campaign, ReproducersReplayToTheSameMetrics) {
  Options o = quick(32);
  o.worst = 2;
  const Results r = run_campaign(o, our_tiers());
  ASSERT_GT(r.worst.size(), 20u);
  std::stringstream ss;
  write_reproducers(r, ss);
  const auto reps = read_reproducers(ss, "repro.jsonl");
  ASSERT_EQ(reps.size(), r.worst.size());
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const Reproducer& rep = reps[k];
    const RayVerdict v = judge(rep.object, rep.ray, ask(tier_subject(parse_tier(rep.subject)), rep.object, rep.ray, nullptr));
    EXPECT_EQ(v.cls, rep.cls) << rep.family << " " << rep.generator << " line " << rep.line;
    EXPECT_EQ(v.t_ulp, rep.t_ulp) << rep.family << " " << rep.generator << " line " << rep.line;
    EXPECT_EQ(v.point_ulp, rep.point_ulp) << rep.family << " " << rep.generator << " line " << rep.line;
    EXPECT_EQ(rep.cls, r.worst[k].verdict.cls);
  }
}

TEST(Campaign, EveryObjectRoundTripsThroughTheSceneReader) {
  long n = 0;
  for (const auto& f : sets::families())
    for (const auto& g : f.generators) {
      const sets::ObjectSet s = g.make(5, 16);
      for (const Object& o : s.objects) {
        const std::string j = object_json(o);
        std::istringstream scene("{\"raycert_scene\": 1, \"objects\": [" + j + "]}");
        const Object back = read_scene(scene, "x").objects.at(0);
        // the same object, compared without the writer: type, id, transform and every
        // parameter bit for bit, and exact's answers (which see a sphere's pole and
        // equator and a plane's frame through [u,v]) on the set's own rays
        ASSERT_EQ(back.shape.index(), o.shape.index()) << f.name << " " << g.name;
        EXPECT_EQ(back.id, o.id);
        ASSERT_EQ(back.transform.has_value(), o.transform.has_value());
        if (o.transform)
          for (std::size_t k = 0; k < 16; ++k) EXPECT_TRUE(test::same_bits(back.transform->m[k], o.transform->m[k]));
        auto params = [](const Object& x) {
          std::vector<double> p;
          std::visit([&](const auto& sh) { ShapeTraits<std::decay_t<decltype(sh)>>::plugin_params(sh, p); }, x.shape);
          return p;
        };
        const std::vector<double> pa = params(o), pb = params(back);
        ASSERT_EQ(pa.size(), pb.size()) << f.name << " " << g.name;
        for (std::size_t k = 0; k < pa.size(); ++k) EXPECT_TRUE(test::same_bits(pa[k], pb[k])) << f.name << " " << k;
        const Query all{Mode::first, out::t | out::point | out::normal | out::uv};
        for (const auto& item : s.items) {
          if (&s.objects[item.object] != &o) continue;
          try {
            validate(item.ray);
          } catch (const InputError&) {
            continue;
          }
          EXPECT_TRUE(test::same_hit(intersect(back, item.ray, all, Tier::exact), intersect(o, item.ray, all, Tier::exact),
                                     all.outputs))
              << f.name << " " << g.name;
        }
        ++n;
      }
    }
  EXPECT_GT(n, 100);
}

TEST(Campaign, TheNaivePluginIsCaught) {
  const Subject naive = load_plugin(RAYCERT_NAIVE_PLUGIN);
  EXPECT_EQ(naive.name, "naive");
  Options o = quick(160);
  o.families = {"plane", "triangle", "sphere", "box"};
  const Results r = run_campaign(o, {tier_subject(Tier::certified), naive});
  std::uint64_t caught = 0, judged = 0;
  for (const RunStats& s : r.runs) {
    if (s.subject == "certified") EXPECT_EQ(s.disagreements(), 0u) << s.family << " " << s.generator;
    if (s.subject != "naive") continue;
    if (s.family == "box") EXPECT_EQ(s.rays, 0u) << "the plug-in does not support boxes";
    caught += s.disagreements();
    judged += s.rays;
  }
  EXPECT_GT(judged, 1000u);
  EXPECT_GT(caught, 20u) << "false hits and misses of the naive intersector";
  // and its t on far origins is far from exact's
  std::uint64_t worst = 0;
  for (const RunStats& s : r.runs)
    if (s.subject == "naive" && s.generator == "far-origin") worst = std::max(worst, s.t_ulp.max);
  EXPECT_GT(worst, 1u << 20);
}

TEST(Campaign, BadPluginIsANamedError) {
  try {
    (void)load_plugin("/nonexistent/plugin.so");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/plugin.so"), std::string::npos);
  }
}

// A reproducer's object gets every check a scene file gets, the exact one too: an empty
// convex polyhedron (x ≤ 0 and x ≥ 1) is refused, naming its planes.
TEST(Campaign, ReproducersAreReadWithEveryCheck) {
  const std::string ray = R"("ray": {"origin": [0, 0, 0], "dir": [1, 0, 0], "tmin": 0, "tmax": "inf"})";
  std::istringstream ok(R"({"subject": "certified", "class": "agree", "object": {"id": "p", "type": "convex_polyhedron", "planes": [[1, 0, 0, 0], [-1, 0, 0, -1]]}, )" + ray + "}\n");
  std::istringstream empty(R"({"subject": "certified", "class": "agree", "object": {"id": "p", "type": "convex_polyhedron", "planes": [[1, 0, 0, 0], [-1, 0, 0, 1]]}, )" + ray + "}\n");
  EXPECT_EQ(read_reproducers(ok, "ok.jsonl").size(), 1u);
  try {
    (void)read_reproducers(empty, "empty.jsonl");
    ADD_FAILURE() << "an empty polyhedron was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objects[0].planes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no common point"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace raycert::fuzz
