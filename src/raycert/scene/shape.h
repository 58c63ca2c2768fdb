// A scene object: one primitive of any supported type, its id, and its fast-tier data.
#pragma once

#include <memory>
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

// CSG (src/raycert/csg/csg.h): a regularised Boolean of solids. A difference takes its
// first child minus the union of the others.
enum class CsgOp { union_, intersection, difference };
[[nodiscard]] const char* csg_op_name(CsgOp op);
struct Csg;

struct Object {
  std::string id;
  Shape shape;
  FastData fast;
  std::optional<Transform> transform;  // object → world; none: the identity
  // a CSG object: its op and children (then `shape` and `transform` are unused: a CSG
  // node's transform is multiplied into its children's when the scene is read)
  std::shared_ptr<const Csg> csg;
  [[nodiscard]] bool is_csg() const { return csg != nullptr; }
};

inline constexpr int max_csg_depth = 64;  // CSG inside CSG, levels

struct Csg {
  CsgOp op = CsgOp::union_;
  std::vector<Object> children;  // solids or CSG objects
  std::size_t leaves = 0;        // primitives below, depth first: a CSG event's prim
  // the world box every point of the CSG lies in (scene/bounds.h), when there is one: a ray
  // that misses it is a miss without the children (make_csg sets it; refresh_bounds after
  // changing the children)
  bool bounded = false;
  Vec3d box_lo{}, box_hi{};
  void refresh_bounds();
};

[[nodiscard]] Object make_object(std::string id, Shape shape, std::optional<Transform> transform = {});
// Throws InputError naming `field` when a child is not a solid (nor CSG) or there is none.
[[nodiscard]] Object make_csg(std::string id, CsgOp op, std::vector<Object> children,
                              const std::string& field = "csg");
// Whether o may be a CSG child (a solid or CSG), and the solids' names for messages.
[[nodiscard]] bool csg_operand(const Object& o);
[[nodiscard]] std::string csg_solid_names();
// The scene file's type of o ("csg" for CSG).
[[nodiscard]] const char* object_type_name(const Object& o);

struct SceneIndex;  // scene/scene_index.h

struct Scene {
  std::vector<Object> objects;
  std::vector<std::string> files;  // the files read besides the scene itself (OBJ meshes)
  // a BVH over the objects' world bounds (index_scene, scene/scene_index.h; read_scene builds
  // it for 8 objects or more); none: every ray asks every object. Made after the last change
  // to `objects`.
  std::shared_ptr<const SceneIndex> index;
};

}  // namespace raycert
