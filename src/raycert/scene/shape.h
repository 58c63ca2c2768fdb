// A scene object: one primitive of any supported type, its id, and its fast-tier data.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "raycert/intersect/mesh.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/polygon.h"
#include "raycert/intersect/polyhedral.h"
#include "raycert/intersect/quadric.h"
#include "raycert/shapes/mesh.h"
#include "raycert/shapes/planar.h"
#include "raycert/shapes/polygon.h"
#include "raycert/shapes/polyhedral.h"
#include "raycert/shapes/quadric.h"
#include "raycert/scene/transform.h"

namespace raycert {

using Shape =
    std::variant<Plane, Triangle, Parallelogram, ParallelPlanes, ConvexPolyhedron, Box, Polygon, Mesh, Quadric, Sphere, Cylinder, Cone>;

// The fast tier's data for each shape, prepared once per object; a mesh's is built when
// the fast tier first uses it, and reads the mesh's BVH in place (fast::MeshLazy).
using FastData = std::variant<fast::PlaneT<double>, fast::PatchT<double>, fast::ParallelPlanesT<double>,
                              fast::ConvexPolyhedronT<double>, fast::BoxT<double>, fast::PolygonT<double>,
                              fast::MeshLazy, fast::QuadricT<double>, fast::SphereT<double>,
                              fast::CylinderT<double>, fast::ConeT<double>>;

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
};

}  // namespace raycert
