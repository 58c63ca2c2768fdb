// Embree 3 as a peer (raycert costs: cli/embree_peer.cpp; the benchmarks bench_peers and
// bench_bvh): a triangle scene of float vertices, default or robust mode, and one ray's first
// hit through rtcIntersect1 with the ray rounded to float as a renderer's would be.
// Header-only: Embree stays out of the libraries.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <embree3/rtcore.h>

#include "raycert/core/ray.h"
#include "raycert/core/vec3.h"

namespace raycert::peers {

inline RTCScene embree_scene(RTCDevice device, const std::vector<Vec3d>& v,
                             const std::vector<std::array<std::uint32_t, 3>>& t, bool robust) {
  RTCScene scene = rtcNewScene(device);
  if (robust) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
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

// Embree's t of the first hit (its tfar), or nullopt for a miss.
inline std::optional<float> embree_first_t(RTCScene s, const Ray& r) {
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
  return rh.ray.tfar;
}

inline bool embree_hit(RTCScene s, const Ray& r) { return embree_first_t(s, r).has_value(); }

}  // namespace raycert::peers
