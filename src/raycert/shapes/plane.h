// Plane (SEED-NOTES §1–2): n·X + d = 0, two-sided, a surface (a closed set without
// inside); an optional frame X = origin + u·U + v·V gives its [u,v]. The first hit is
// t = −(n·P0 + d)/(n·p1) (a ray in the plane: tmin, degenerate). The robust tier keeps
// the unit normal and the frame's dominant projection.
// Its tiers: intersect/plane.h; its exact twin: exact/raycert/exact/planar_exact.cpp.
#pragma once

#include <optional>
#include <string>

#include "raycert/core/vec3.h"

namespace raycert {

struct PlaneFrame {
  Vec3d origin, u, v;
};

struct Plane {
  Vec3d normal;
  double d = 0;
  std::optional<PlaneFrame> frame;
  // precomputed
  Vec3d unit_normal;
  int proj_x = 0, proj_y = 1;  // dominant projection of the frame's U × V
  bool solve_v_on_x = true;    // seed §2: v from the projected coordinate where V is larger
};

// Throws InputError naming `field` on NaN/Inf, a zero normal, a degenerate frame.
[[nodiscard]] Plane make_plane(const Vec3d& normal, double d, std::optional<PlaneFrame> frame = {},
                               const std::string& field = "plane");

}  // namespace raycert
