// The certified tier: the double-double filter of raycert::certified::filter decides
// almost every ray; what it cannot decide (hit or miss, an edge, t against tmin/tmax,
// which face or plane comes first, the rounding of t, of the point or of [u,v]) goes to
// the exact tier. The answer is the exact classification and the correctly rounded t.
// Stats counts the fallbacks.
#pragma once

#include <optional>

#include "raycert/intersect/mesh.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/polygon.h"
#include "raycert/intersect/polyhedral.h"
#include "raycert/intersect/quadric.h"
#include "raycert/intersect/triangle.h"

namespace raycert::certified {

struct Stats {
  long long rays = 0;
  long long fallbacks = 0;
};

[[nodiscard]] std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Quadric& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Sphere& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Cylinder& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Cone& s, const Ray& r, Query q, Stats* st = nullptr);
// mode all: the filter's events, or exact's when one is undecided (counted)
[[nodiscard]] Crossings crossings(const Cylinder& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] Crossings crossings(const Cone& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] Crossings crossings(const Sphere& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] Crossings crossings(const Quadric& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Polygon& s, const Ray& r, Query q, Stats* st = nullptr);
// `prim` receives the plane of the family, or the face of the solid, that is hit.
[[nodiscard]] std::optional<Hit> intersect(const ParallelPlanes& s, const Ray& r, Query q, Stats* st = nullptr,
                                           long* prim = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const ConvexPolyhedron& s, const Ray& r, Query q, Stats* st = nullptr,
                                           long* prim = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Box& s, const Ray& r, Query q, Stats* st = nullptr,
                                           long* prim = nullptr);

// Mode all.
[[nodiscard]] Crossings crossings(const ParallelPlanes& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] Crossings crossings(const ConvexPolyhedron& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] Crossings crossings(const Box& s, const Ray& r, Query q, Stats* st = nullptr);

// Triangle mesh (exact/raycert/exact/mesh_certified.cpp): certified::intersect per
// triangle through the BVH with the conservative slab test. first: the least exact t,
// ties at the same exact t to the lower prim (rounded t's that tie are compared
// exactly). all: one event per distinct exact t, the lowest prim's hit, `cross` or
// `touch` by the exact rule of mesh_certified.cpp (a ray through a shared edge or vertex
// crosses once, or touches where it grazes), event for event exact's. Stats count rays;
// a ray falls back when a triangle test, a comparison of tied t's or the edge/vertex
// rule needed the exact tier.
[[nodiscard]] std::optional<Hit> intersect(const Mesh& s, const Ray& r, Query q, Stats* st = nullptr,
                                           long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Mesh& s, const Ray& r, Query q, Stats* st = nullptr);

}  // namespace raycert::certified
