// General planar polygon (SEED-NOTES §5; definition in raycert/shapes/polygon.h): the
// plane n·X + D = 0 through V0 with the Newell normal n, then a point-in-polygon test on
// the projection that drops the stored axis.
//   t = −(n·P0 + D) / (n·p1),  X = P0 + t·p1,  X inside the projected closed polygon.
// fast: the seed's ray–plane part, 8± 9* 1/ for t and the point (n and D = −n·V0
//   precomputed: t is 5± 6* 1/, the point 3± 3*), plus the parallel test; then a 2D
//   crossing-number test on the projection with the edge vectors precomputed: one
//   comparison per vertex (is it above the point?) and, per edge that straddles the
//   point's height, 3± 2* and one comparison. No accuracy promise.
// robust: t from the plane with a running error bound (compensated dot products, the
//   double-double Newell normal), a conservative check against tmin; the inside test in
//   the ray's sheared frame (Woop et al. 2013): the polygon projected along the ray, the
//   origin tested against it with exact signs of the sheared vertices and of the 2D edge
//   functions — the sheared coordinates of a vertex depend only on the vertex and the
//   ray, so polygons sharing an edge decide that edge identically (watertight). A ray
//   lying in the plane is a miss.
// certified: double-double signs of D·(X − Vi) (heights of the vertices against the hit
//   point, and the edge functions of the straddling edges), each a polynomial in the
//   inputs multiplied through by D = n·p1; undecided → exact. Also on a bounded ray (a
//   transformed polygon).
#pragma once

#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/polygon.h"

namespace raycert {

namespace fast {

template <class T>
struct PolygonT {
  Vec3<T> n, unit_normal;
  T d{};
  int px = 0, py = 1;
  std::vector<T> x, y;    // projected vertices
  std::vector<T> ex, ey;  // projected edge vectors V(i+1) − Vi
};

template <class T>
[[nodiscard]] PolygonT<T> prepare(const Polygon& p) {
  PolygonT<T> s;
  s.n = Vec3<T>(p.normal);
  s.unit_normal = Vec3<T>(p.unit_normal);
  s.d = T(p.d);
  s.px = p.proj_x;
  s.py = p.proj_y;
  const std::size_t m = p.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {
    s.x.push_back(T(p.vertices[i][p.proj_x]));
    s.y.push_back(T(p.vertices[i][p.proj_y]));
  }
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    s.ex.push_back(s.x[j] - s.x[i]);
    s.ey.push_back(s.y[j] - s.y[i]);
  }
  return s;
}

// Crossing number of the horizontal half-line from (X, Y) towards +x: an edge counts when
// exactly one end lies strictly above Y and the crossing lies to the right of X, i.e. the
// edge function (e × (P − Vi)) is positive for an upward edge, negative for a downward one.
template <class T>
[[nodiscard]] bool inside_crossing(const PolygonT<T>& s, const T& X, const T& Y) {
  const std::size_t m = s.x.size();
  bool inside = false;
  bool above_i = s.y[0] > Y;
  const bool above_0 = above_i;
  for (std::size_t i = 0; i < m; ++i) {
    const bool above_j = (i + 1 == m) ? above_0 : s.y[i + 1] > Y;
    if (above_i != above_j) {
      const T f = s.ex[i] * (Y - s.y[i]) - s.ey[i] * (X - s.x[i]);
      if (above_j ? f > T(0) : f < T(0)) inside = !inside;
    }
    above_i = above_j;
  }
  return inside;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const PolygonT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  // Ray–plane: a parallel ray is rejected after 2± 3*.
  const T den = dot(s.n, r.dir);
  if (den == T(0)) return std::nullopt;
  const T t = -(dot(s.n, r.origin) + s.d) / den;
  if (!in_range(t, r.tmin, r.tmax)) return std::nullopt;
  const Vec3<T> p = r.origin + t * r.dir;
  if (!inside_crossing(s, p[s.px], p[s.py])) return std::nullopt;
  HitT<T> h;
  h.t = t;
  h.has = out::t;
  if (q.wants(out::point)) { h.point = p; h.has |= out::point; }
  if (q.wants(out::normal)) { h.normal = s.unit_normal; h.has |= out::normal; }
  return h;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Polygon& s, const Ray& r, Query q, long* prim = nullptr);
// mode all: the one crossing, if any
[[nodiscard]] inline Crossings crossings(const Polygon& s, const Ray& r, Query q) {
  return single_crossing(intersect(s, r, Query{Mode::first, q.outputs | out::t}));
}
}

namespace certified {
[[nodiscard]] Filtered filter(const Polygon& s, const Ray& r, Query q, long* prim = nullptr);
// A transformed polygon: the same signs on the ray mapped within bounds (stage 1 on the
// leading parts with the rest in its bound, stage 2 on the bounded values).
[[nodiscard]] Filtered filter(const Polygon& s, const BRay& r, Query q, long* prim = nullptr);
}

}  // namespace raycert
