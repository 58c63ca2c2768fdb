#include "raycert/exact/scene.h"

#include <cctype>
#include <fstream>

#include "raycert/exact/exact.h"
#include "raycert/scene/scene_io.h"
#include "raycert/shapes/mesh_io.h"

namespace raycert::exact {

namespace {
void check_shape(const Shape& s, const std::string& path) {
  if (const auto* p = std::get_if<ConvexPolyhedron>(&s)) check_nonempty(*p, path);
}
}  // namespace

Scene read_scene(std::istream& in, const std::string& filename, Precision precision) {
  return raycert::read_scene(in, filename, check_shape, precision);
}

Scene scene_of_mesh_file(const std::string& path, Precision precision) {
  return raycert::scene_of_mesh_file(path, check_shape, precision);
}

Scene read_scene_file(const std::string& path, Precision precision) {
  if (mesh_format_of(path)) return scene_of_mesh_file(path, precision);
  std::ifstream f = open_input(path);
  return read_scene(f, path, precision);
}

}  // namespace raycert::exact
