// The general quadric (shapes/quadric.h) in the fast, robust and certified tiers
// (SEED-NOTES §10–11), and the helpers of the quadratic surfaces: the sphere
// (intersect/sphere.h) shares them, and its robust and certified bodies are here too, in
// intersect/quadric.cpp. The capped cylinder and cone are intersect/cylinder.h and cone.h.
// fast: a2 = p1ᵀQp1, a1 = 2·p1ᵀQP0, a0 = P0ᵀQP0 (p1 with w = 0, P0 with w = 1), the
// textbook roots (−a1 ± √(a1² − 4a2a0))/(2a2); the first root in [tmin, tmax].
// robust: the coefficients as compensated dot products with error bounds and the shared
// solver of roots/quadratic.h (Kahan discriminant, cancellation-free roots, scaling).
// certified: A, B, C in double-double with bounds; undecided when the sign of the
// discriminant, the sign of A, the order of the roots, a root against tmin/tmax or a
// rounding is not decided. A general quadric is a surface. Normals: the unit gradient (not
// flipped towards the ray).
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/quadric.h"

namespace raycert {

namespace fast {

template <class T>
struct QuadricT {
  T q[4][4];
};

template <class T>
[[nodiscard]] QuadricT<T> prepare(const Quadric& s) {
  QuadricT<T> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.q[i][j] = T(s.at(i, j));
  return p;
}

// The first of the two roots r0 ≤ r1 (or the double root) in [tmin, tmax].
template <class T>
[[nodiscard]] bool first_root(T r0, T r1, const RayT<T>& r, T& t) {
  if (in_range(r0, r.tmin, r.tmax)) {
    t = r0;
    return true;
  }
  if (in_range(r1, r.tmin, r.tmax)) {
    t = r1;
    return true;
  }
  return false;
}

// The real roots along the ray, increasing; n = 1 for the linear case (a2 = 0) or a
// double root (`touch`).
template <class T>
int quadric_roots(const QuadricT<T>& s, const RayT<T>& r, T (&t)[2], bool& touch) {
  const T o[4] = {r.origin.x, r.origin.y, r.origin.z, T(1)};
  const T d[3] = {r.dir.x, r.dir.y, r.dir.z};
  T a2 = T(0), a1 = T(0), a0 = T(0);
  for (int i = 0; i < 3; ++i) {
    T qd = T(0), qo = T(0);
    for (int j = 0; j < 3; ++j) qd = qd + s.q[i][j] * d[j];
    for (int j = 0; j < 4; ++j) qo = qo + s.q[i][j] * o[j];
    a2 = a2 + d[i] * qd;
    a1 = a1 + d[i] * qo;
  }
  for (int i = 0; i < 4; ++i) {
    T qo = T(0);
    for (int j = 0; j < 4; ++j) qo = qo + s.q[i][j] * o[j];
    a0 = a0 + o[i] * qo;
  }
  a1 = T(2) * a1;
  touch = false;
  if (a2 == T(0)) {
    if (a1 == T(0)) return 0;
    t[0] = -a0 / a1;
    return 1;
  }
  const T disc = a1 * a1 - T(4) * a2 * a0;
  if (disc < T(0)) return 0;
  using std::sqrt;
  const T sq = sqrt(disc);
  T r0 = (-a1 - sq) / (T(2) * a2), r1 = (-a1 + sq) / (T(2) * a2);
  if (r1 < r0) std::swap(r0, r1);
  t[0] = r0;
  t[1] = r1;
  touch = disc == T(0);
  return touch ? 1 : 2;
}

template <class T>
void quadric_outputs(const QuadricT<T>& s, const RayT<T>& r, Query q, HitT<T>& h) {
  if (q.wants(out::point) || q.wants(out::normal)) {
    h.point = r.origin + h.t * r.dir;
    if (q.wants(out::point)) h.has |= out::point;
  }
  if (q.wants(out::normal)) {
    const T x[4] = {h.point.x, h.point.y, h.point.z, T(1)};
    Vec3<T> g;
    for (int i = 0; i < 3; ++i) {
      T v = T(0);
      for (int j = 0; j < 4; ++j) v = v + s.q[i][j] * x[j];
      g[i] = v;
    }
    using std::sqrt;
    h.normal = (T(1) / sqrt(dot(g, g))) * g;
    h.has |= out::normal;
  }
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const QuadricT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  T t[2];
  bool touch;
  const int n = quadric_roots(s, r, t, touch);
  HitT<T> h;
  if (n == 0 || !first_root(t[0], n == 2 ? t[1] : t[0], r, h.t)) return std::nullopt;
  h.has = out::t;
  quadric_outputs(s, r, q, h);
  return h;
}

// Mode all (double): both roots of the quadric (cross, a double root a touch).
[[nodiscard]] inline Crossings crossings(const QuadricT<double>& s, const Ray& r, Query q) {
  Crossings x;
  double t[2];
  bool touch;
  const int n = quadric_roots(s, r, t, touch);
  for (int k = 0; k < n; ++k) {
    if (!in_range(t[k], r.tmin, r.tmax)) continue;
    Hit h;
    h.t = t[k];
    h.has = out::t;
    quadric_outputs(s, r, q, h);
    x.events.push_back({h, touch ? EventKind::touch : EventKind::cross, -1});
  }
  return x;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Quadric& s, const Ray& r, Query q, long* prim = nullptr);
// Mode all: both roots (a near-double root, within its bound of tangency, is one touch).
[[nodiscard]] Crossings crossings(const Quadric& s, const Ray& r, Query q);
}  // namespace robust

// certified: an exact zero discriminant from exact data is a decided tangent touch.
namespace certified {
[[nodiscard]] Filtered filter(const Quadric& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Quadric& s, const BRay& r, Query q, long* prim = nullptr);
// Mode all: every event decided, or undecided (the caller asks exact).
[[nodiscard]] FilteredCrossings filter_crossings(const Quadric& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
