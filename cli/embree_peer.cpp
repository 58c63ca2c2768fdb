#include "embree_peer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include <embree3/rtcore.h>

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
  std::vector<Vec3d> v;
  std::vector<std::array<std::uint32_t, 3>> t;
  if (const auto* tri = std::get_if<Triangle>(&o.shape)) {
    v = {tri->v0, tri->v1, tri->v2};
    t = {{0, 1, 2}};
  } else {
    const Mesh& m = std::get<Mesh>(o.shape);
    v = m.vertices;
    t = m.indices;
  }
  RTCScene scene = rtcNewScene(device());
  if (robust) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + std::size_t(k)] = float(v[i][k]);
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, t.size()));
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int k = 0; k < 3; ++k) ib[3 * i + std::size_t(k)] = t[i][std::size_t(k)];
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  return scene;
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
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = float(r.origin.x);
  rh.ray.org_y = float(r.origin.y);
  rh.ray.org_z = float(r.origin.z);
  rh.ray.dir_x = float(r.dir.x);
  rh.ray.dir_y = float(r.dir.y);
  rh.ray.dir_z = float(r.dir.z);
  rh.ray.tnear = float(r.tmin);
  rh.ray.tfar = std::isinf(r.tmax) ? INFINITY : float(r.tmax);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(s, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  Hit h;
  h.t = double(rh.ray.tfar);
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
