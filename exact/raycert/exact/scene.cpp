#include "raycert/exact/scene.h"

#include "raycert/exact/exact.h"
#include "raycert/scene/scene_io.h"

namespace raycert::exact {

Scene read_scene(std::istream& in, const std::string& filename) {
  return raycert::read_scene(in, filename, [](const Shape& s, const std::string& path) {
    if (const auto* p = std::get_if<ConvexPolyhedron>(&s)) check_nonempty(*p, path);
  });
}

}  // namespace raycert::exact
