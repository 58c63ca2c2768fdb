// The one list of shapes, and each shape's traits. Everything that handles "each shape"
// (the Shape and FastData variants, the scene reader's types and writer, the plug-in
// ABI's description, the tiers' dispatch) is derived from `Shapes` or visits it: a shape
// in the list without a ShapeTraits specialisation fails to compile, and a visit never
// falls through silently.
//
// ShapeTraits<S>:
//   name         the scene file's `type` (docs/formats.md); `raycert_shape.type_name`
//   solid        a solid (enter/leave events, inside at tmin) or a surface (cross)
//   family       which exact machinery answers it: rational (planar and polyhedral),
//                quadratic field (quadrics), real algebraic numbers (torus, algebraic
//                surface: polynomials of degree above 2), a BVH of triangles (mesh), or
//                MPFI interval search (implicit surfaces; exact algebraic where F is a polynomial)
//   plugin_type  the ABI's enum raycert_shape_type (src/raycert/plugin.h)
//   plugin_params(s, out)   the ABI's parameters, in the order plugin.h documents
//   write_json(s, w)        the fields after id and type, as the scene reader reads them
//
// Adding a shape: docs/notes.md, "The shape registry, and adding a primitive".
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "raycert/plugin.h"
// Each shape's tiers (intersect/P.h, which includes its data, shapes/P.h).
#include "raycert/intersect/algebraic.h"
#include "raycert/intersect/box.h"
#include "raycert/intersect/cone.h"
#include "raycert/intersect/convex_polyhedron.h"
#include "raycert/intersect/implicit.h"
#include "raycert/intersect/cylinder.h"
#include "raycert/intersect/mesh.h"
#include "raycert/intersect/parallel_planes.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/polygon.h"
#include "raycert/intersect/quadric.h"
#include "raycert/intersect/revolution.h"
#include "raycert/intersect/sphere.h"
#include "raycert/intersect/torus.h"
#include "raycert/intersect/triangle.h"

namespace raycert {

template <class... S>
struct TypeList {};

// The shapes, in the order of the Shape variant: RAYCERT_FOR_EACH_SHAPE(X) expands X(S)
// for each. The type list Shapes is made from it, and so are the tiers' declarations
// that a template cannot make (the overloads of certified.h and exact.h, one per shape).
#define RAYCERT_FOR_EACH_SHAPE(X) \
  X(Plane)                        \
  X(Triangle)                     \
  X(Parallelogram)                \
  X(ParallelPlanes)               \
  X(ConvexPolyhedron)             \
  X(Box)                          \
  X(Polygon)                      \
  X(Mesh)                         \
  X(Quadric)                      \
  X(Sphere)                       \
  X(Cylinder)                     \
  X(Cone)                         \
  X(Torus)                        \
  X(Algebraic)                    \
  X(SurfaceOfRevolution)          \
  X(Implicit)

namespace detail {
struct ListEnd;
template <class L>
struct DropEnd;
template <class... S>
struct DropEnd<TypeList<ListEnd, S...>> {
  using type = TypeList<S...>;
};
}  // namespace detail

#define RAYCERT_COMMA_SHAPE(S) , S
// TypeList<Plane, …, Cone>: ListEnd opens the list the X-list continues, and is dropped.
using Shapes = detail::DropEnd<TypeList<detail::ListEnd RAYCERT_FOR_EACH_SHAPE(RAYCERT_COMMA_SHAPE)>>::type;
#undef RAYCERT_COMMA_SHAPE

enum class ShapeFamily { rational, quadratic_field, algebraic, mesh, implicit };

// Writes a scene object's fields as `, "key": value` with every double a hexfloat string
// (scene_io.cpp defines the members; object_json uses it).
class JsonFields {
 public:
  explicit JsonFields(std::string& out) : out_(out) {}
  void number(std::string_view key, double x);
  void numbers(std::string_view key, const std::vector<double>& xs);
  void vec(std::string_view key, const Vec3d& v);
  void vecs(std::string_view key, const std::vector<Vec3d>& vs);
  // an array of arrays of numbers: [[a, b, c, d], …]
  void rows(std::string_view key, const std::vector<std::vector<double>>& rows);
  void index_triples(std::string_view key, const std::vector<std::array<std::uint32_t, 3>>& t);
  void text(std::string_view key, const std::string& s);  // a JSON string
  // an object of named numbers: {"a": x, …}
  void named_numbers(std::string_view key, const std::map<std::string, double>& xs);
  // an object of fields written by `inner` ({"min": …, "max": …})
  void vec_pair(std::string_view key, std::string_view k1, const Vec3d& a, std::string_view k2, const Vec3d& b);

 private:
  void key(std::string_view k);
  std::string& out_;
};

namespace detail {
inline void push(std::vector<double>& p, const Vec3d& v) { p.insert(p.end(), {v.x, v.y, v.z}); }
}  // namespace detail

// The primary template is never defined: a shape without traits is a compile error.
template <class S>
struct ShapeTraits;

template <>
struct ShapeTraits<Plane> {
  static constexpr std::string_view name = "plane";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_PLANE;
  static void plugin_params(const Plane& s, std::vector<double>& p) {
    detail::push(p, s.normal);
    p.push_back(s.d);
  }
  static void write_json(const Plane& s, JsonFields& w) {
    w.vec("normal", s.normal);
    w.number("d", s.d);
    if (s.frame) {
      w.vec("origin", s.frame->origin);
      w.vec("u", s.frame->u);
      w.vec("v", s.frame->v);
    }
  }
};

template <>
struct ShapeTraits<Triangle> {
  static constexpr std::string_view name = "triangle";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_TRIANGLE;
  static void plugin_params(const Triangle& s, std::vector<double>& p) {
    detail::push(p, s.v0);
    detail::push(p, s.v1);
    detail::push(p, s.v2);
  }
  static void write_json(const Triangle& s, JsonFields& w) { w.vecs("vertices", {s.v0, s.v1, s.v2}); }
};

template <>
struct ShapeTraits<Parallelogram> {
  static constexpr std::string_view name = "parallelogram";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_PARALLELOGRAM;
  static void plugin_params(const Parallelogram& s, std::vector<double>& p) {
    detail::push(p, s.v0);
    detail::push(p, s.e1);
    detail::push(p, s.e2);
  }
  static void write_json(const Parallelogram& s, JsonFields& w) {
    w.vec("origin", s.v0);
    w.vec("u", s.e1);
    w.vec("v", s.e2);
  }
};

template <>
struct ShapeTraits<ParallelPlanes> {
  static constexpr std::string_view name = "parallel_planes";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_PARALLEL_PLANES;
  static void plugin_params(const ParallelPlanes& s, std::vector<double>& p) {
    detail::push(p, s.normal);
    p.insert(p.end(), s.d.begin(), s.d.end());
  }
  static void write_json(const ParallelPlanes& s, JsonFields& w) {
    w.vec("normal", s.normal);
    w.numbers("d", s.d);
  }
};

template <>
struct ShapeTraits<ConvexPolyhedron> {
  static constexpr std::string_view name = "convex_polyhedron";
  static constexpr bool solid = true;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_CONVEX_POLYHEDRON;
  static void plugin_params(const ConvexPolyhedron& s, std::vector<double>& p) {
    for (const HalfSpace& h : s.planes) {
      detail::push(p, h.n);
      p.push_back(h.d);
    }
  }
  static void write_json(const ConvexPolyhedron& s, JsonFields& w) {
    std::vector<std::vector<double>> planes;
    for (const HalfSpace& h : s.planes) planes.push_back({h.n.x, h.n.y, h.n.z, h.d});
    w.rows("planes", planes);
  }
};

template <>
struct ShapeTraits<Box> {
  static constexpr std::string_view name = "box";
  static constexpr bool solid = true;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_BOX;
  static void plugin_params(const Box& s, std::vector<double>& p) {
    detail::push(p, s.min);
    detail::push(p, s.max);
  }
  static void write_json(const Box& s, JsonFields& w) {
    w.vec("min", s.min);
    w.vec("max", s.max);
  }
};

template <>
struct ShapeTraits<Polygon> {
  static constexpr std::string_view name = "polygon";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::rational;
  static constexpr int plugin_type = RAYCERT_POLYGON;
  static void plugin_params(const Polygon& s, std::vector<double>& p) {
    for (const Vec3d& v : s.vertices) detail::push(p, v);
  }
  static void write_json(const Polygon& s, JsonFields& w) { w.vecs("vertices", s.vertices); }
};

template <>
struct ShapeTraits<Mesh> {
  static constexpr std::string_view name = "mesh";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::mesh;
  static constexpr int plugin_type = RAYCERT_MESH;
  static void plugin_params(const Mesh& s, std::vector<double>& p) {
    for (const auto& t : s.indices)
      for (std::uint32_t i : t) detail::push(p, s.vertices[i]);
  }
  static void write_json(const Mesh& s, JsonFields& w) {
    w.vecs("vertices", s.vertices);
    w.index_triples("triangles", s.indices);
  }
};

template <>
struct ShapeTraits<Quadric> {
  static constexpr std::string_view name = "quadric";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::quadratic_field;
  static constexpr int plugin_type = RAYCERT_QUADRIC;
  static void plugin_params(const Quadric& s, std::vector<double>& p) {
    for (int i = 0; i < 16; ++i) p.push_back(s.at(i / 4, i % 4));
  }
  static void write_json(const Quadric& s, JsonFields& w) {
    std::vector<double> q;
    for (int i = 0; i < 16; ++i) q.push_back(s.at(i / 4, i % 4));
    w.numbers("q", q);
  }
};

template <>
struct ShapeTraits<Sphere> {
  static constexpr std::string_view name = "sphere";
  static constexpr bool solid = true;
  static constexpr ShapeFamily family = ShapeFamily::quadratic_field;
  static constexpr int plugin_type = RAYCERT_SPHERE;
  static void plugin_params(const Sphere& s, std::vector<double>& p) {
    detail::push(p, s.center);
    p.push_back(s.radius);
  }
  static void write_json(const Sphere& s, JsonFields& w) {
    w.vec("center", s.center);
    w.number("radius", s.radius);
    w.vec("pole", s.pole);
    w.vec("equator", s.equator);
    if (s.method == SphereMethod::geometric) w.text("method", "geometric");
  }
};

// The unit cylinder and cone: capped solids whose only parameters are the caps.
template <class S>
struct CappedTraits {
  static constexpr bool solid = true;
  static constexpr ShapeFamily family = ShapeFamily::quadratic_field;
  static void plugin_params(const S& s, std::vector<double>& p) { p.insert(p.end(), {s.zmin, s.zmax}); }
  static void write_json(const S& s, JsonFields& w) {
    w.number("zmin", s.zmin);
    w.number("zmax", s.zmax);
  }
};

template <>
struct ShapeTraits<Cylinder> : CappedTraits<Cylinder> {
  static constexpr std::string_view name = "cylinder";
  static constexpr int plugin_type = RAYCERT_CYLINDER;
};

template <>
struct ShapeTraits<Cone> : CappedTraits<Cone> {
  static constexpr std::string_view name = "cone";
  static constexpr int plugin_type = RAYCERT_CONE;
};

template <>
struct ShapeTraits<Torus> {
  static constexpr std::string_view name = "torus";
  static constexpr bool solid = true;
  static constexpr ShapeFamily family = ShapeFamily::algebraic;
  static constexpr int plugin_type = RAYCERT_TORUS;
  static void plugin_params(const Torus& s, std::vector<double>& p) { p.insert(p.end(), {s.major, s.minor}); }
  static void write_json(const Torus& s, JsonFields& w) {
    w.number("major", s.major);
    w.number("minor", s.minor);
  }
};

template <>
struct ShapeTraits<Algebraic> {
  static constexpr std::string_view name = "algebraic";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::algebraic;
  static constexpr int plugin_type = RAYCERT_ALGEBRAIC;
  static void plugin_params(const Algebraic& s, std::vector<double>& p) {
    for (const AlgebraicTerm& t : s.terms) p.insert(p.end(), {double(t.i), double(t.j), double(t.k), t.a});
  }
  static void write_json(const Algebraic& s, JsonFields& w) {
    std::vector<std::vector<double>> rows;
    for (const AlgebraicTerm& t : s.terms) rows.push_back({double(t.i), double(t.j), double(t.k), t.a});
    w.rows("terms", rows);
  }
};

template <>
struct ShapeTraits<SurfaceOfRevolution> {
  static constexpr std::string_view name = "surface_of_revolution";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::algebraic;
  static constexpr int plugin_type = RAYCERT_SURFACE_OF_REVOLUTION;
  static void plugin_params(const SurfaceOfRevolution& s, std::vector<double>& p) {
    for (const auto& c : s.profile) p.insert(p.end(), {c[0], c[1]});
  }
  static void write_json(const SurfaceOfRevolution& s, JsonFields& w) {
    std::vector<std::vector<double>> rows;
    for (const auto& c : s.profile) rows.push_back({c[0], c[1]});
    w.rows("profile", rows);
  }
};

template <>
struct ShapeTraits<Implicit> {
  static constexpr std::string_view name = "implicit";
  static constexpr bool solid = false;
  static constexpr ShapeFamily family = ShapeFamily::implicit;
  static constexpr int plugin_type = RAYCERT_IMPLICIT;
  static void plugin_params(const Implicit& s, std::vector<double>& p) {
    detail::push(p, s.lo);
    detail::push(p, s.hi);
    p.push_back(s.step);
  }
  static void write_json(const Implicit& s, JsonFields& w) {
    w.text("expr", s.expr);
    if (!s.params.empty()) w.named_numbers("params", s.params);
    w.vec_pair("bounds", "min", s.lo, "max", s.hi);
    w.number("step", s.step);
  }
};

// --- derived from the list -------------------------------------------------------------
template <class L>
struct VariantOf;
template <class... S>
struct VariantOf<TypeList<S...>> {
  using type = std::variant<S...>;
};

using Shape = VariantOf<Shapes>::type;

// The position of S in Shapes (and in every variant derived from it).
template <class S, class L = Shapes>
struct ShapeIndex;
template <class S, class... R>
struct ShapeIndex<S, TypeList<S, R...>> : std::integral_constant<std::size_t, 0> {};
template <class S, class F, class... R>
struct ShapeIndex<S, TypeList<F, R...>>
    : std::integral_constant<std::size_t, 1 + ShapeIndex<S, TypeList<R...>>::value> {};
template <class S>
inline constexpr std::size_t shape_index = ShapeIndex<S>::value;

// Calls f(std::type_identity<S>{}) for every shape, in order.
template <class F, class... S>
constexpr void for_each_shape_in(TypeList<S...>, F&& f) {
  (f(std::type_identity<S>{}), ...);
}
template <class F>
constexpr void for_each_shape(F&& f) {
  for_each_shape_in(Shapes{}, f);
}

// Every name, and "a, b, c" for messages.
[[nodiscard]] inline std::string shape_names() {
  std::string s;
  for_each_shape([&](auto t) { s += std::string(s.empty() ? "" : ", ") + std::string(ShapeTraits<typename decltype(t)::type>::name); });
  return s;
}

// Every trait, checked once per shape when this header is compiled.
template <class S>
constexpr bool has_traits = requires(const S& s, std::vector<double>& p, JsonFields& w) {
  { ShapeTraits<S>::name } -> std::convertible_to<std::string_view>;
  { ShapeTraits<S>::solid } -> std::convertible_to<bool>;
  { ShapeTraits<S>::family } -> std::convertible_to<ShapeFamily>;
  { ShapeTraits<S>::plugin_type } -> std::convertible_to<int>;
  ShapeTraits<S>::plugin_params(s, p);
  ShapeTraits<S>::write_json(s, w);
};
template <class... S>
constexpr bool all_have_traits(TypeList<S...>) {
  return (has_traits<S> && ...);
}
static_assert(all_have_traits(Shapes{}), "every shape in Shapes needs a complete ShapeTraits specialisation");

}  // namespace raycert
