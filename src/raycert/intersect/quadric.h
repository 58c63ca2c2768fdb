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
  // the quadric of revolution in base position x² + y² + a·z² + b·z + c = 0 (SEED-NOTES §11:
  // Q = diag(1, 1, a, c) with b/2 in q[2][3] = q[3][2], nothing else), met by its own formulas
  bool revolution = false;
  T ra{}, rhb{}, rc{};  // a, b/2, c
};

template <class T>
[[nodiscard]] QuadricT<T> prepare(const Quadric& s) {
  QuadricT<T> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.q[i][j] = T(s.at(i, j));
  bool rev = s.at(0, 0) == 1 && s.at(1, 1) == 1;
  for (int i = 0; i < 4 && rev; ++i)
    for (int j = 0; j < 4 && rev; ++j) {
      const bool free = i == j || (i == 2 && j == 3) || (i == 3 && j == 2);
      if (!free && s.at(i, j) != 0) rev = false;
    }
  if (rev) {
    p.revolution = true;
    p.ra = T(s.at(2, 2));
    p.rhb = T(s.at(2, 3));
    p.rc = T(s.at(3, 3));
  }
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

// The coefficients of a2·t² + 2B·t + a0 along the ray (the half-b form of SEED-NOTES §10:
// a2 = p1ᵀQp1, B = p1ᵀQP0, a0 = P0ᵀQP0).
//   general: QP0 (rows 0–3: 12* 12±), Q₃p1 (9* 6±), a2 = p1·Q₃p1 (3* 2±), B = p1·(QP0)₀₋₂
//            (3* 2±), a0 = P0·(QP0)₀₋₂ + (QP0)₃ (3* 3±): 30* 25±
//   revolution (§11): a2 = x1² + y1² + a·z1² (4* 2±), B = x0x1 + y0y1 + (a·z0 + b/2)·z1
//            (4* 3±), a0 = x0² + y0² + (a·z0 + b)·z0 + c, with a·z0 shared and b = 2·(b/2)
//            (3* 5±): 11* 10±
template <class T>
void quadric_coefficients(const QuadricT<T>& s, const RayT<T>& r, T& a2, T& B, T& a0) {
  const T x0 = r.origin.x, y0 = r.origin.y, z0 = r.origin.z, x1 = r.dir.x, y1 = r.dir.y, z1 = r.dir.z;
  if (s.revolution) {
    const T az0 = s.ra * z0;
    a2 = x1 * x1 + y1 * y1 + s.ra * (z1 * z1);
    B = x0 * x1 + y0 * y1 + (az0 + s.rhb) * z1;
    a0 = x0 * x0 + y0 * y0 + (az0 + (s.rhb + s.rhb)) * z0 + s.rc;
    return;
  }
  T qo[4], qd[3];
  for (int i = 0; i < 4; ++i) qo[i] = s.q[i][0] * x0 + s.q[i][1] * y0 + s.q[i][2] * z0 + s.q[i][3];
  for (int i = 0; i < 3; ++i) qd[i] = s.q[i][0] * x1 + s.q[i][1] * y1 + s.q[i][2] * z1;
  a2 = x1 * qd[0] + y1 * qd[1] + z1 * qd[2];
  B = x1 * qo[0] + y1 * qo[1] + z1 * qo[2];
  a0 = x0 * qo[0] + y0 * qo[1] + z0 * qo[2] + qo[3];
}

// The real roots along the ray, increasing; n = 1 for the linear case (a2 = 0) or a
// double root (`touch`). After the coefficients: disc = B² − a2·a0 (2* 1±), then a miss;
// a hit adds √disc and (−B ∓ √disc)/a2 (2± 2/).
template <class T>
int quadric_roots(const QuadricT<T>& s, const RayT<T>& r, T (&t)[2], bool& touch) {
  T a2, B, a0;
  quadric_coefficients(s, r, a2, B, a0);
  touch = false;
  if (a2 == T(0)) {
    if (B == T(0)) return 0;
    t[0] = -a0 / (B + B);
    return 1;
  }
  const T disc = B * B - a2 * a0;
  if (disc < T(0)) return 0;
  using std::sqrt;
  const T sq = sqrt(disc);
  T r0 = (-B - sq) / a2, r1 = (-B + sq) / a2;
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
