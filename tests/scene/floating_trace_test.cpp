// raycert::raycert alone (no CGAL, no exact library linked): a scene traced in fast and
// robust through raycert::floating gives the hand-checked answers of
// tests/scene/data/expected_hits.csv (an axis-aligned scene: every hit is exact in every
// tier), in modes first, any and all; certified and exact are refused with a message.
#include "raycert/scene/trace.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "raycert/core/error.h"
#include "raycert/scene/scene_io.h"

namespace raycert {
namespace {

struct Expected {
  bool hit = false;
  double t = 0;
  std::string object;
};

std::map<std::string, Expected> expected_hits() {
  std::ifstream f(std::string(RAYCERT_SCENE_DATA) + "/expected_hits.csv");
  std::string line;
  std::getline(f, line);  // header
  std::map<std::string, Expected> m;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string id, hit, t, object;
    std::getline(ss, id, ',');
    std::getline(ss, hit, ',');
    std::getline(ss, t, ',');
    std::getline(ss, object, ',');
    m[id] = {hit == "1", hit == "1" ? std::stod(t) : 0.0, object};
  }
  return m;
}

TEST(FloatingTrace, FastAndRobustWithoutTheExactLibrary) {
  const auto want = expected_hits();
  ASSERT_GE(want.size(), 5u);
  std::ifstream sf(std::string(RAYCERT_SCENE_DATA) + "/small.json");
  const Scene scene = read_scene(sf, "small.json");
  for (Tier tier : {Tier::fast, Tier::robust}) {
    std::ifstream rf(std::string(RAYCERT_SCENE_DATA) + "/small.csv");
    RayReader reader(rf, "small.csv");
    RayRow row;
    std::size_t rays = 0;
    while (reader.next(row)) {
      ++rays;
      const Expected& e = want.at(row.id);
      const auto h = floating::trace_first(scene, row.ray, Query{}, tier);
      ASSERT_EQ(h.has_value(), e.hit) << tier_name(tier) << " " << row.id;
      EXPECT_EQ(floating::trace_first(scene, row.ray, Query{Mode::any, 0}, tier).has_value(), e.hit);
      const SceneEvents ev = floating::trace_all(scene, row.ray, Query{Mode::all, out::t}, tier);
      if (!h) {
        EXPECT_TRUE(ev.events.empty()) << row.id;
        continue;
      }
      EXPECT_EQ(h->hit.t, e.t) << tier_name(tier) << " " << row.id;
      EXPECT_EQ(scene.objects[h->object].id, e.object) << tier_name(tier) << " " << row.id;
      ASSERT_FALSE(ev.events.empty()) << row.id;
      EXPECT_EQ(ev.events.front().hit.t, e.t) << row.id;  // the first event is the first hit
    }
    EXPECT_EQ(rays, want.size());
  }
  EXPECT_THROW((void)floating::trace_first(scene, Ray{{0, 0, 5}, {0, 0, -1}}, Query{}, Tier::exact), InputError);
  EXPECT_THROW((void)floating::trace_first(scene, Ray{{0, 0, 5}, {0, 0, -1}}, Query{}, Tier::certified), InputError);
}

}  // namespace
}  // namespace raycert
