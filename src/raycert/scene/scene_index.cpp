#include "raycert/scene/scene_index.h"

#include <memory>

#include "raycert/scene/bounds.h"

namespace raycert {

void index_scene(Scene& s) {
  auto idx = std::make_shared<SceneIndex>();
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    if (auto b = world_bounds(s.objects[i])) {
      boxes.push_back(*b);
      idx->bounded.push_back(std::uint32_t(i));
    } else {
      idx->unbounded.push_back(std::uint32_t(i));
    }
  }
  if (boxes.size() < 2) {
    s.index = nullptr;
    return;
  }
  idx->bvh = build_bvh(boxes);
  s.index = std::move(idx);
}

}  // namespace raycert
