#include "embree_peer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include <embree3/rtcore.h>

#include "embree_scene.h"  // peers/

namespace raycert::cli::embree_peer {
namespace {

RTCDevice device() {
  static const RTCDevice d = [] {
    RTCDevice dev = rtcNewDevice("threads=1");
    if (!dev) throw std::runtime_error("embree: rtcNewDevice failed");
    return dev;
  }();
  return d;
}

// One triangle geometry of the object's corners, rounded to float.
RTCScene scene_of(const Object& o, bool robust) {
  if (const auto* tri = std::get_if<Triangle>(&o.shape))
    return peers::embree_scene(device(), {tri->v0, tri->v1, tri->v2}, {{0, 1, 2}}, robust);
  const Mesh& m = std::get<Mesh>(o.shape);
  return peers::embree_scene(device(), m.vertices, m.indices, robust);
}

// Embree's own preconditions on a ray (asserted in Debian's build: RayK::valid and
// tnear ≥ 0 in its BVH intersector): every origin and direction component within
// 1.844·10^18 in float, tnear and tfar not NaN, tnear not negative. A ray outside them is
// refused (an error in the campaign), not traced.
void require_valid(const Ray& r) {
  constexpr float large = 1.844E18f;
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(float(r.origin[i])) <= large) || !(std::abs(float(r.dir[i])) <= large))
      throw std::invalid_argument("embree: a ray component beyond 1.844e18 in float");
  if (std::isnan(float(r.tmin)) || std::isnan(float(r.tmax))) throw std::invalid_argument("embree: tnear or tfar is NaN");
  if (!(float(r.tmin) >= 0.0f)) throw std::invalid_argument("embree: tnear is negative");
}

std::optional<Hit> trace(RTCScene s, const Ray& r) {
  require_valid(r);
  const std::optional<float> t = peers::embree_first_t(s, r);
  if (!t) return std::nullopt;
  Hit h;
  h.t = double(*t);
  h.has = out::t;
  return h;
}

}  // namespace

std::string version() { return RTC_VERSION_STRING; }

std::string name(bool robust) { return robust ? "embree_robust" : "embree_default"; }

bool supports(const Object& o) {
  return !o.is_csg() && !o.transform && (std::holds_alternative<Triangle>(o.shape) || std::holds_alternative<Mesh>(o.shape));
}

std::optional<Hit> first_hit(const Object& o, const Ray& r, bool robust) {
  RTCScene s = scene_of(o, robust);
  const auto h = trace(s, r);
  rtcReleaseScene(s);
  return h;
}

double time_ns(const sets::ObjectSet& s, const std::vector<std::size_t>& items, bool robust, int repeats) {
  if (items.empty()) return NAN;
  std::map<std::size_t, RTCScene> scenes;
  for (std::size_t i : items) {
    const std::size_t k = s.items[i].object;
    if (!supports(s.objects[k])) {
      for (auto& [_, sc] : scenes) rtcReleaseScene(sc);
      return NAN;
    }
    try {
      require_valid(s.items[i].ray);
    } catch (const std::invalid_argument&) {
      for (auto& [_, sc] : scenes) rtcReleaseScene(sc);
      return NAN;
    }
    if (!scenes.count(k)) scenes[k] = scene_of(s.objects[k], robust);
  }
  std::vector<std::pair<RTCScene, const Ray*>> calls;
  for (std::size_t i : items) calls.emplace_back(scenes.at(s.items[i].object), &s.items[i].ray);
  std::vector<double> passes;
  long sink = 0;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& [sc, r] : calls) sink += trace(sc, *r).has_value();
    passes.push_back(1e9 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / double(calls.size()));
  }
  for (auto& [_, sc] : scenes) rtcReleaseScene(sc);
  std::sort(passes.begin(), passes.end());
  return sink < 0 ? NAN : passes[passes.size() / 2];
}

}  // namespace raycert::cli::embree_peer
