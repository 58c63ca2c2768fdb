// Peers judged beside our tiers (raycert costs, docs/pictures.md): CGAL's own ray
// intersections as a CGAL user calls them, in the Epick kernel (exact predicates, double
// constructions) and the Epeck kernel (exact predicates and constructions).
//   triangle  intersection(Ray_3, Triangle_3): a point, or a segment when the ray lies in
//             the triangle's plane (its first point);
//   plane     intersection(Ray_3, Plane_3): a point, or the ray itself (t = 0);
//   box       intersection(Ray_3, Iso_cuboid_3): a point or a segment; the first boundary
//             point at or after the origin (the exit when the origin is inside, as ours);
// t = (P − S)·d / (d·d) from the start S = O + tmin·d (constructed in the kernel: rounded
// in Epick, exact in Epeck), plus tmin, in the kernel's numbers, then CGAL::to_double: what
// a user of CGAL computes from the point it returns. A finite tmax makes the query a
// Segment_3 from S to O + tmax·d. A start or end that is not finite throws
// std::domain_error (CGAL cannot take it): the campaign counts an error. Only objects
// without a transform are supported. CGAL stays inside peers.cpp.
#pragma once

#include <optional>
#include <string>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/scene/shape.h"

namespace raycert::peers {

enum class Cgal { epick, epeck };
[[nodiscard]] const char* peer_name(Cgal k);  // "cgal_epick", "cgal_epeck"

// Whether the peer answers for this object (an untransformed triangle, plane or box).
[[nodiscard]] bool supports(const Object& o);
// The first hit's t (has = out::t), or none.
[[nodiscard]] std::optional<Hit> first_hit(Cgal k, const Object& o, const Ray& r);

}  // namespace raycert::peers
