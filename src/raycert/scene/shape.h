// A scene object: one primitive of any supported type, its id, and its fast-tier data.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "raycert/registry.h"
#include "raycert/scene/transform.h"

namespace raycert {

// Shape (the variant of every shape in the registry's list) comes from registry.h.

// The fast tier's data for each shape, prepared once per object: alternative k is the
// fast data of the registry's shape k (read it with std::get<shape_index<S>>) — its
// fast::prepare<double>, except a mesh's, which is built when the fast tier first uses it
// and reads the mesh's BVH in place (fast::MeshLazy).
template <class S>
struct FastDataFor {
  using type = decltype(fast::prepare<double>(std::declval<const S&>()));
};
template <>
struct FastDataFor<Mesh> {
  using type = fast::MeshLazy;
};
template <class L>
struct FastDataOf;
template <class... S>
struct FastDataOf<TypeList<S...>> {
  using type = std::variant<typename FastDataFor<S>::type...>;
};
using FastData = FastDataOf<Shapes>::type;

enum class Tier { fast, robust, certified, exact };

[[nodiscard]] Tier parse_tier(const std::string& s);
[[nodiscard]] const char* tier_name(Tier t);
inline constexpr Tier all_tiers[] = {Tier::fast, Tier::robust, Tier::certified, Tier::exact};

[[nodiscard]] const char* shape_type_name(const Shape& s);

struct Object {
  std::string id;
  Shape shape;
  FastData fast;
  std::optional<Transform> transform;  // object → world; none: the identity
};

[[nodiscard]] Object make_object(std::string id, Shape shape, std::optional<Transform> transform = {});

struct Scene {
  std::vector<Object> objects;
  std::vector<std::string> files;  // the files read besides the scene itself (OBJ meshes)
};

}  // namespace raycert
