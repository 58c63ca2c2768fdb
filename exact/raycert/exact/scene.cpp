#include "raycert/exact/scene.h"

#include <cctype>
#include <fstream>

#include "raycert/exact/exact.h"
#include "raycert/scene/scene_io.h"

namespace raycert::exact {

namespace {
void check_shape(const Shape& s, const std::string& path) {
  if (const auto* p = std::get_if<ConvexPolyhedron>(&s)) check_nonempty(*p, path);
}
}  // namespace

Scene read_scene(std::istream& in, const std::string& filename, Precision precision) {
  return raycert::read_scene(in, filename, check_shape, precision);
}

Scene scene_of_obj(const std::string& path, Precision precision) {
  return raycert::scene_of_obj(path, check_shape, precision);
}

Scene read_scene_file(const std::string& path, Precision precision) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return scene_of_obj(path, precision);
  std::ifstream f = open_input(path);
  return read_scene(f, path, precision);
}

}  // namespace raycert::exact
