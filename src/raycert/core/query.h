// What a query asks for: the mode and the outputs. Intersectors compute nothing else.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "raycert/core/vec3.h"

namespace raycert {

enum class Mode : std::uint8_t { any, first, all };

namespace out {
inline constexpr unsigned t = 1u, point = 2u, normal = 4u, uv = 8u;
}

// How a transformed object's normal goes back to world space (SEED-NOTES §20): by the
// normal matrix (M⁻¹)ᵀ, or by two surface vectors nu, nv of the object-space normal mapped
// as vectors by M and crossed, n = M·nu × M·nv (times sign det M, so outward stays outward).
// The two are the same direction in exact arithmetic (M·a × M·b = det M·(M⁻¹)ᵀ(a × b)), so
// exact's normal does not depend on it; the floating tiers round differently.
enum class NormalMap : std::uint8_t { inverse_transpose, surface_vectors };

struct Query {
  Mode mode = Mode::first;
  unsigned outputs = out::t;
  NormalMap normal_map = NormalMap::inverse_transpose;
  [[nodiscard]] constexpr bool wants(unsigned o) const { return (outputs & o) != 0; }
};

// One hit. Fields not asked for keep their default value; `has` says which were filled.
template <class T>
struct HitT {
  T t{};
  Vec3<T> point{};
  Vec3<T> normal{};  // unit geometric normal of the shape (not flipped towards the ray)
  T u{}, v{};
  unsigned has = 0;         // out::* bits that were computed
  bool degenerate = false;  // the ray lies in the surface: t is the first t of the overlap
  bool boundary = false;    // exact/certified only: the hit lies exactly on an edge or vertex
  bool tangent = false;     // exact/certified only: a double root, the ray touches the surface
  // implicit surfaces only: a possible root in [t − t_err, t + t_err] that the tier could
  // not resolve (a tangency of a transcendental F, roots too close to separate, the work
  // limit), with no root before it; never counted as agreement (docs/guarantees.md)
  bool undecided = false;
  double t_err = 0;         // robust: |t − t_exact| ≤ t_err; certified: 0 (t is the nearest double)
  double point_err = 0;     // robust/certified: max-norm bound on the point's error
};

using Hit = HitT<double>;

// Mode all: the ray's crossings of one shape, sorted by t (DESIGN.md, events file).
// enter/leave: a solid's boundary; touch: a tangent or degenerate contact (the ray grazes
// an edge, or lies in a face or plane); cross: a surface without inside.
enum class EventKind : std::uint8_t { enter, leave, touch, cross };
[[nodiscard]] const char* event_kind_name(EventKind k);

struct Event {
  Hit hit;
  EventKind kind = EventKind::cross;
  long prim = -1;  // the plane of a family, the triangle of a mesh
};

struct Crossings {
  std::vector<Event> events;
  bool solid = false;
  bool inside_at_tmin = false;  // solids: P(tmin) lies in the closed solid
};

// A surface met at one point at most (a plane, a triangle, a polygon): its first hit as
// the one event, `touch` where the ray lies in it.
[[nodiscard]] inline Crossings single_crossing(const std::optional<Hit>& h) {
  Crossings x;
  if (h) x.events.push_back({*h, h->degenerate ? EventKind::touch : EventKind::cross, -1});
  return x;
}

[[nodiscard]] Mode parse_mode(const std::string& s);
[[nodiscard]] unsigned parse_outputs(const std::string& s);
[[nodiscard]] std::string mode_name(Mode m);

}  // namespace raycert
