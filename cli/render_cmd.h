// raycert render: a pinhole camera's picture of a scene, shaded from the normals, or the
// heat map of one tier's error in t against exact per pixel (docs/pictures.md).
#pragma once

#include <string>

namespace raycert::cli {

struct RenderOptions {
  std::string scene, out, tier = "certified";
  std::string camera;           // "ex,ey,ez,tx,ty,tz,fov": eye, target, vertical field of view (°)
  std::string up = "0,0,1";
  std::string size = "480x360";  // WxH pixels
  bool error_map = false;
  int threads = 0;
  bool quiet = false;
};
int run_render(const RenderOptions& opt);

}  // namespace raycert::cli
