// raycert validate's judge (validate/raycert/validate/validate.h): every expectation comes
// from the exact tier or from geometry worked out by hand, never from the judge itself.
#include "raycert/validate/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "raycert/exact/scene.h"
#include "raycert/exact/trace.h"
#include "raycert/validate/hits_input.h"
#include "raycert/validate/repro.h"
#include "../support/random.h"

namespace raycert {
namespace {

using validation::Claim;
using validation::Judge;
using validation::Judgement;
using validation::Options;
using validation::Verdict;

// A closed cube of 12 triangles (outward winding), a sphere, a box and a plane at z = 10.
// Triangle order: 0–1 z = −1, 2–3 z = +1, 4–5 y = −1, 6–7 y = +1, 8–9 x = −1, 10–11 x = +1.
constexpr const char* scene_json = R"({"raycert_scene": 1, "objects": [
  {"id": "cube", "type": "mesh",
   "vertices": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
   "triangles": [[0,2,1],[0,3,2],[4,5,6],[4,6,7],[0,1,5],[0,5,4],[3,7,6],[3,6,2],[0,4,7],[0,7,3],[1,2,6],[1,6,5]]},
  {"id": "ball", "type": "sphere", "center": [5, 0, 0], "radius": 1},
  {"id": "slab", "type": "box", "min": [-1, 4, -1], "max": [1, 6, 1]},
  {"id": "roof", "type": "plane", "normal": [0, 0, 1], "d": -10, "origin": [0, 0, 10], "u": [1, 0, 0], "v": [0, 1, 0]}
]})";

Scene read(const std::string& text, Precision p = Precision::float64) {
  std::istringstream in(text);
  return exact::read_scene(in, "scene.json", p);
}

// The claim a perfect tracer makes: exact's answer, with every output.
std::optional<Claim> exact_claim(const Scene& s, const Ray& r, std::optional<SceneHit>* h_out = nullptr) {
  const auto h = trace_first(s, r, Query{Mode::first, out::t | out::point | out::normal | out::uv}, Tier::exact);
  if (h_out) *h_out = h;
  Claim c;
  if (!h) return c;
  c.hit = true;
  c.t = h->hit.t;
  c.object = h->object;
  if (std::holds_alternative<Mesh>(s.objects[h->object].shape)) c.prim = h->prim;
  c.point = h->hit.point;
  c.normal = h->hit.normal;
  if (h->hit.has & out::uv) c.uv = std::array<double, 2>{h->hit.u, h->hit.v};
  return c;
}

double step_ulps(double x, int n) {
  for (int i = 0; i < std::abs(n); ++i) x = std::nextafter(x, n > 0 ? INFINITY : -INFINITY);
  return x;
}

struct Case {
  Ray ray;
  Claim claim;
  std::optional<SceneHit> exact;
};

// Random rays at the scene whose exact first hit (or miss) is no degenerate case.
std::vector<Case> clean_cases(const Scene& s, int n) {
  test::Rng rng(20261218);
  std::vector<Case> out;
  while (int(out.size()) < n) {
    const Vec3d o = rng.in_box(-8, 8), target = rng.in_box(-2, 6);
    const Ray r{o, target - o, 0, INFINITY};
    Case c{r, {}, {}};
    c.claim = *exact_claim(s, r, &c.exact);
    if (c.exact && (c.exact->hit.boundary || c.exact->hit.tangent || c.exact->hit.degenerate)) continue;
    out.push_back(c);
  }
  return out;
}

TEST(Validate, ExactAnswersAgreeAndInjectedErrorsAreFlagged) {
  const Scene s = read(scene_json);
  const Judge judge(s, Options{});
  int hits = 0, misses = 0, mesh_hits = 0, uv_hits = 0;
  for (const Case& k : clean_cases(s, 400)) {
    SCOPED_TRACE(k.ray.origin.x);
    EXPECT_EQ(judge.judge(k.ray, k.claim).verdict, Verdict::agree);
    if (!k.exact) {
      ++misses;
      Claim c = k.claim;  // a hit where there is none
      c.hit = true;
      c.t = 1;
      EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::false_hit);
      continue;
    }
    ++hits;
    Claim c = k.claim;
    c.t = step_ulps(k.claim.t, 3);  // within the tolerance of 4 ulp
    Judgement j = judge.judge(k.ray, c);
    EXPECT_EQ(j.verdict, Verdict::agree);
    EXPECT_EQ(j.t_ulp, 3);
    c.t = step_ulps(k.claim.t, -1000);
    j = judge.judge(k.ray, c);
    EXPECT_EQ(j.verdict, Verdict::t_off);
    EXPECT_EQ(j.t_ulp, 1000);
    c = k.claim;
    c.hit = false;  // a dropped hit
    EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::false_miss);
    c = k.claim;  // another object, which the ray does not meet at that t
    c.object = (*k.claim.object + 1) % s.objects.size();
    c.prim.reset();
    EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::wrong_object);
    c = k.claim;
    c.normal = -*k.claim.normal;  // flipped
    EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::normal_off);
    Options as_line;
    as_line.normal_as_line = true;
    EXPECT_EQ(Judge(s, as_line).judge(k.ray, c).verdict, Verdict::agree);
    c = k.claim;
    (*c.point)[1] = step_ulps((*c.point)[1], 200) + 1e-9;
    EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::point_off);
    if (k.claim.prim) {
      ++mesh_hits;
      c = k.claim;  // the other triangle of the same face: the ray does not meet it
      c.prim = *k.claim.prim ^ 1;
      EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::wrong_prim);
    }
    if (k.claim.uv) {
      ++uv_hits;
      c = k.claim;
      (*c.uv)[0] += 0.01;
      EXPECT_EQ(judge.judge(k.ray, c).verdict, Verdict::uv_off);
    }
  }
  // the random rays reach every branch above
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 20);
  EXPECT_GT(mesh_hits, 20);
  EXPECT_GT(uv_hits, 20);
}

// Degenerate rays, worked out by hand on the cube of scene_json.
TEST(Validate, DegenerateRaysAcceptEveryLegitimateAnswerAndFlagLeaks) {
  const Scene s = read(scene_json);
  const Judge judge(s, Options{});
  const auto hit = [](double t, std::size_t obj, std::optional<long> prim = {}) {
    Claim c;
    c.hit = true;
    c.t = t;
    c.object = obj;
    c.prim = prim;
    return c;
  };
  const Claim miss;
  // From inside through the edge x = y = 1 (triangles 7 and 10 hold it): a crossing.
  const Ray edge{{0, 0, 0}, {1, 1, 0}, 0, INFINITY};
  EXPECT_EQ(judge.judge(edge, hit(1, 0, 7)).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(edge, hit(1, 0, 10)).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(edge, hit(1, 0, 2)).verdict, Verdict::wrong_prim);  // z = +1 does not hold it
  EXPECT_EQ(judge.judge(edge, miss).verdict, Verdict::degenerate_differs);           // a leak
  EXPECT_EQ(judge.judge(edge, hit(step_ulps(1, 100), 0, 7)).verdict, Verdict::t_off);
  EXPECT_EQ(judge.judge(edge, hit(step_ulps(1, 3), 0, 7)).verdict, Verdict::degenerate_agree);
  // From inside through the diagonal of the top face (triangles 2 and 3): a leak if missed.
  const Ray diagonal{{0, 0, 0}, {0.5, 0.5, 1}, 0, INFINITY};
  EXPECT_EQ(judge.judge(diagonal, hit(1, 0, 3)).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(diagonal, miss).verdict, Verdict::degenerate_differs);
  // Grazing the edge x = y = 1 from outside at z = 0: a touch, and nothing after it.
  const Ray graze{{0, 2, 0}, {1, -1, 0}, 0, INFINITY};
  EXPECT_EQ(judge.judge(graze, miss).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(graze, hit(1, 0, 10)).verdict, Verdict::degenerate_agree);
  // Tangent to the ball at t = 5, then through the roof (z = 10) at t = 15: the tracer may
  // skip the touch and report the roof, but not miss everything.
  const Ray tangent{{5, 1, -5}, {0, 0, 1}, 0, INFINITY};
  EXPECT_EQ(judge.judge(tangent, hit(5, 1)).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(tangent, hit(15, 3)).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(tangent, miss).verdict, Verdict::degenerate_differs);
  EXPECT_EQ(judge.judge(tangent, hit(15, 1)).verdict, Verdict::wrong_object);  // the ball is not at 15
  // Through the slab's edge x = 1, y = 4 from outside, crossing into it: boundary of a box.
  const Ray box_edge{{2, 3, 0}, {-1, 1, 0}, 0, INFINITY};
  EXPECT_EQ(judge.judge(box_edge, hit(1, 2)).verdict, Verdict::degenerate_agree);
  EXPECT_EQ(judge.judge(box_edge, miss).verdict, Verdict::degenerate_differs);
}

TEST(Validate, Float32IsJudgedInFloatUlpsAgainstTheInputsAsSeen) {
  // Coordinates that are not floats: rounding moves the triangle and the ray.
  const std::string text = R"({"raycert_scene": 1, "objects": [
    {"id": "tri", "type": "triangle", "vertices": [[0.1, 0.2, 3.3], [2.7, 0.3, 3.1], [0.4, 2.9, 3.7]]}]})";
  const Scene given = read(text), seen = read(text, Precision::float32);
  Options o32;
  o32.precision = Precision::float32;
  o32.tol_ulp = 0;
  Options o32_given = o32;
  o32_given.against = validation::Against::given;
  const Judge j_seen(seen, o32), j_given(given, o32_given);
  test::Rng rng(7);
  int judged = 0, differ = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3d o = rng.in_box(-1, 1), target{rng.uniform(0.3, 1.2), rng.uniform(0.3, 1.2), 3.4};
    const Ray r{o, target - o, 0, INFINITY};
    const Ray r32 = validation::rounded(r, Precision::float32);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(r32.origin[k], double(float(r.origin[k])));
      ASSERT_EQ(r32.dir[k], double(float(r.dir[k])));
    }
    const auto hs = trace_first(seen, r32, Query{}, Tier::exact);
    const auto hg = trace_first(given, r, Query{}, Tier::exact);
    if (!hs || !hg || hs->hit.boundary || hg->hit.boundary) continue;
    ++judged;
    const float ts = float(hs->hit.t), tg = float(hg->hit.t);
    differ += ts != tg;
    Claim c;
    c.hit = true;
    c.t = ts;
    EXPECT_EQ(j_seen.judge(r, c).verdict, Verdict::agree);
    c.t = std::nextafter(ts, INFINITY);  // one float ulp: judged in floats, not doubles
    Judgement jj = j_seen.judge(r, c);
    EXPECT_EQ(jj.verdict, Verdict::t_off);
    EXPECT_EQ(jj.t_ulp, 1);
    c.t = tg;
    EXPECT_EQ(j_given.judge(r, c).verdict, Verdict::agree);
  }
  EXPECT_GT(judged, 100);
  EXPECT_GT(differ, 10);  // the two exact answers are not the same: seen is not given
}

TEST(Validate, HitsCsvRowsAreReadOrNamedMalformedWithTheirLine) {
  const Scene s = read(scene_json);
  const Judge judge(s, Options{});
  std::istringstream in(
      "ray,hit,t,object,prim,nx,ny,nz\n"
      "a,1,2.5,cube,3,0,0,1\n"
      "b,0,,,,,,\n"
      "c,1,abc,cube,,,,\n"
      "d,1,2,nowhere,,,,\n"
      "e,1,2,cube,12,,,\n"
      "f,2,,,,,,\n"
      "g,1,2,cube,,1,,\n"
      "h,1,2\n"
      ",1,2,cube,,,,\n");
  validation::HitsCsvReader r(in, "hits.csv", judge);
  validation::ClaimRow row;
  std::vector<validation::ClaimRow> rows;
  while (r.next(row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 9u);
  ASSERT_TRUE(rows[0].claim);
  EXPECT_TRUE(rows[0].claim->hit);
  EXPECT_EQ(rows[0].claim->t, 2.5);
  EXPECT_EQ(rows[0].claim->object, 0u);
  EXPECT_EQ(rows[0].claim->prim, 3);
  EXPECT_EQ(*rows[0].claim->normal, (Vec3d{0, 0, 1}));
  EXPECT_FALSE(rows[0].claim->uv);
  ASSERT_TRUE(rows[1].claim);
  EXPECT_FALSE(rows[1].claim->hit);
  const char* errors[] = {"hits.csv:4: t: not a number 'abc'", "hits.csv:5: object: 'nowhere' is not in the scene",
                          "hits.csv:6: prim: 12 out of range", "hits.csv:7: hit: expected 0 or 1",
                          "hits.csv:8: nx…nz: some given, some empty", "hits.csv:9: expected 8 fields, got 3",
                          "hits.csv:10: ray: empty ray id"};
  for (std::size_t i = 2; i < rows.size(); ++i) {
    EXPECT_FALSE(rows[i].claim) << i;
    EXPECT_NE(rows[i].error.find(errors[i - 2]), std::string::npos) << rows[i].error;
  }
  EXPECT_EQ(rows[7].ray, "h");  // the id is kept, so the ray still gets its verdict
  // header errors are input errors
  for (const char* bad : {"ray,hit\n", "ray,hit,t,colour\n", "ray,hit,t,px,py\n", "ray,ray,hit,t\n", ""}) {
    std::istringstream b(bad);
    EXPECT_THROW(validation::HitsCsvReader(b, "bad.csv", judge), InputError) << bad;
  }
}

// Embree's RTCRayHit, as Embree 3 lays it out (rtcore_ray.h): 48 bytes of ray, 32 of hit.
struct Record32 {
  float org[3], tnear, dir[3], time, tfar;
  std::uint32_t mask, id, flags;
  float ng[3], u, v;
  std::uint32_t prim, geom, inst;
};
static_assert(sizeof(Record32) == 80);

TEST(Validate, EmbreeRecordsAreReadAtTheirOffsets) {
  const Scene s = read(scene_json);
  const Judge judge(s, Options{});
  std::string buf;
  const auto add = [&](std::uint32_t geom, std::uint32_t prim, float tfar) {
    Record32 r{};
    r.org[0] = 0.5f;
    r.dir[2] = 1;
    r.tfar = tfar;
    r.ng[2] = 2;
    r.u = 0.25f;
    r.v = 0.5f;
    r.prim = prim;
    r.geom = geom;
    buf.append(reinterpret_cast<const char*>(&r), sizeof r);
  };
  add(0, 2, 1);               // the cube's triangle 2
  add(0xFFFFFFFFu, 0, INFINITY);  // a miss
  add(7, 0, 1);               // no object 7
  add(0, 12, 1);              // no triangle 12
  buf.append(10, '\0');       // a truncated record
  std::istringstream in(buf);
  validation::EmbreeHitsReader r(in, "hits.bin", Precision::float32, judge);
  validation::ClaimRow row;
  std::vector<validation::ClaimRow> rows;
  while (r.next(row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 5u);
  ASSERT_TRUE(rows[0].claim);
  EXPECT_TRUE(rows[0].claim->hit);
  EXPECT_EQ(rows[0].claim->t, 1);
  EXPECT_EQ(rows[0].claim->object, 0u);
  EXPECT_EQ(rows[0].claim->prim, 2);
  EXPECT_EQ(*rows[0].claim->normal, (Vec3d{0, 0, 2}));
  EXPECT_EQ((*rows[0].claim->uv)[0], 0.25);
  EXPECT_EQ((*rows[0].claim->uv)[1], 0.5);
  EXPECT_EQ(rows[0].record_ray->origin, (Vec3d{0.5, 0, 0}));
  EXPECT_EQ(rows[0].record_ray->dir, (Vec3d{0, 0, 1}));
  ASSERT_TRUE(rows[1].claim);
  EXPECT_FALSE(rows[1].claim->hit);
  EXPECT_NE(rows[2].error.find("geomID 7 is not an object index"), std::string::npos) << rows[2].error;
  EXPECT_NE(rows[3].error.find("primID 12 out of range"), std::string::npos) << rows[3].error;
  EXPECT_NE(rows[4].error.find("record 4 (byte offset 320): truncated: 10 of 80 bytes"), std::string::npos)
      << rows[4].error;
  // A real hit read from a record is judged like any claim: this one is exact's answer.
  const Ray ray{{0.5, 0, 0}, {0, 0, 1}, 0, INFINITY};
  EXPECT_EQ(judge.judge(ray, *rows[0].claim).verdict, Verdict::agree);

  // The float64 twin: the same fields as doubles (docs/validate.md).
  std::string b64(144, '\0');
  const double org[3] = {0.5, 0, 0}, dir[3] = {0, 0, 1}, tfar = 1, ng[3] = {0, 0, 1}, u = 0.25, v = 0.5;
  std::memcpy(&b64[0], org, 24);
  std::memcpy(&b64[32], dir, 24);
  std::memcpy(&b64[64], &tfar, 8);
  std::memcpy(&b64[88], ng, 24);
  std::memcpy(&b64[112], &u, 8);
  std::memcpy(&b64[120], &v, 8);
  const std::uint32_t prim = 2, geom = 0;
  std::memcpy(&b64[128], &prim, 4);
  std::memcpy(&b64[132], &geom, 4);
  std::istringstream in64(b64);
  validation::EmbreeHitsReader r64(in64, "hits.bin", Precision::float64, judge);
  ASSERT_TRUE(r64.next(row));
  ASSERT_TRUE(row.claim);
  EXPECT_EQ(row.claim->prim, 2);
  EXPECT_EQ(row.record_ray->dir, (Vec3d{0, 0, 1}));
  EXPECT_EQ(judge.judge(ray, *row.claim).verdict, Verdict::agree);
  EXPECT_FALSE(r64.next(row));
}

TEST(Validate, ReproducersReadBackToTheSameClaim) {
  validation::Reproducer r;
  r.scene = "/tmp/scene.json";
  r.options.precision = Precision::float32;
  r.options.tol_ulp = 2;
  r.ray_id = "ray,7";
  r.ray = Ray{{0.1, -0.0, 3}, {1e-300, 2, -3}, 0.5, INFINITY};
  r.claim.hit = true;
  r.claim.t = 0.1;
  r.claim.prim = 4;
  r.claim.normal = Vec3d{0, -0.0, 1};
  r.claim.uv = std::array<double, 2>{0.25, 1.0 / 3};
  r.object_id = "cube";
  r.verdict = Verdict::degenerate_differs;
  r.t_ulp = 12;
  std::istringstream in(validation::reproducer_json(r) + "\n");
  const auto back = validation::read_reproducers(in, "r.jsonl");
  ASSERT_EQ(back.size(), 1u);
  const validation::Reproducer& b = back[0];
  EXPECT_TRUE(validation::is_validate_reproducer(validation::reproducer_json(r)));
  EXPECT_EQ(b.scene, r.scene);
  EXPECT_EQ(b.options.precision, Precision::float32);
  EXPECT_EQ(b.options.tol_ulp, 2);
  EXPECT_EQ(b.ray_id, r.ray_id);
  EXPECT_EQ(b.ray.origin, r.ray.origin);
  EXPECT_TRUE(std::signbit(b.ray.origin.y));
  EXPECT_EQ(b.ray.dir, r.ray.dir);
  EXPECT_EQ(b.ray.tmax, INFINITY);
  EXPECT_EQ(b.claim.t, 0.1);
  EXPECT_EQ(b.claim.prim, 4);
  EXPECT_EQ((*b.claim.uv)[1], 1.0 / 3);
  EXPECT_EQ(b.object_id, "cube");
  EXPECT_EQ(b.verdict, Verdict::degenerate_differs);
  EXPECT_EQ(b.t_ulp, 12);
}

TEST(Validate, SummaryBinsTheUlpDistances) {
  validation::Summary s;
  for (double u : {0.0, 1.0, 2.0, 3.0, 4.0, 1e300}) {
    Judgement j;
    j.verdict = u == 0 ? Verdict::agree : Verdict::t_off;
    j.t_ulp = u;
    s.add(j);
  }
  EXPECT_EQ(s.t_ulp_hist[0], 1);  // 0
  EXPECT_EQ(s.t_ulp_hist[1], 1);  // 1
  EXPECT_EQ(s.t_ulp_hist[2], 2);  // 2–3
  EXPECT_EQ(s.t_ulp_hist[3], 1);  // 4–7
  EXPECT_EQ(s.t_ulp_hist[validation::Summary::bins - 1], 1);
  EXPECT_EQ(s.rays, 6);
  EXPECT_EQ(s.disagreements(), 5);
}

}  // namespace
}  // namespace raycert
