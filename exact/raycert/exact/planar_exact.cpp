// Exact plane, parallelogram and triangle in rationals (CGAL Simple_cartesian<mpq_class>).
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "raycert/exact/certified_impl.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/triangle.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/qray_impl.h"
#include "raycert/exact/rounding.h"

namespace raycert::exact {
namespace {

using detail::Q;
using detail::QRay;
using detail::mpq;
using K = CGAL::Simple_cartesian<Q>;
using P3 = K::Point_3;
using V3 = K::Vector_3;

V3 vec(const Vec3d& a) { return {Q(a.x), Q(a.y), Q(a.z)}; }
P3 pt(const Vec3d& a) { return {Q(a.x), Q(a.y), Q(a.z)}; }
double nearest(const Q& q) { return nearest_double(mpq(q)); }

struct Interval {  // [lo, hi] ⊂ ℝ, hi possibly +∞
  Q lo, hi;
  bool hi_inf = false;
  bool empty = false;
  // intersect with {t : a + b·t ≥ 0}
  void clip(const Q& a, const Q& b) {
    if (empty) return;
    if (CGAL::is_zero(b)) {
      if (CGAL::is_negative(a)) empty = true;
      return;
    }
    const Q root = -a / b;
    if (CGAL::is_positive(b)) {
      if (root > lo) lo = root;
    } else if (hi_inf || root < hi) {
      hi = root;
      hi_inf = false;
    }
    if (!hi_inf && lo > hi) empty = true;
  }
};

V3 vec(const std::array<Q, 3>& a) { return {a[0], a[1], a[2]}; }
P3 pt(const std::array<Q, 3>& a) { return {a[0], a[1], a[2]}; }
void set_normal(ExactHit& e, const V3& n) {
  const std::array<mpq_class, 3> ne{n[0], n[1], n[2]};
  e.hit.normal = unit_vector(ne);
  for (std::size_t i = 0; i < 3; ++i) e.normal_exact[i] = ne[i];
  e.hit.has |= out::normal;
}

Interval ray_interval(const QRay& r) {
  Interval iv;
  iv.lo = r.tmin;
  iv.hi_inf = !r.tmax;
  if (r.tmax) iv.hi = *r.tmax;
  return iv;
}

void fill(const QRay& r, Query q, const Q& t, ExactHit& e) {
  Hit& h = e.hit;
  e.t = t;
  h.t = nearest(t);
  h.has = out::t;
  if (q.wants(out::point)) {
    for (std::size_t i = 0; i < 3; ++i) h.point[int(i)] = nearest(r.o[i] + t * r.d[i]);
    h.has |= out::point;
  }
}


// A triangle V0, a = V1, b = V2, or a parallelogram V0, a = U, b = V.
template <bool IsTriangle>
std::optional<ExactHit> patch(const Vec3d& s_v0, const Vec3d& a, const Vec3d& b, const QRay& r, Query q) {
  const P3 v0 = pt(s_v0);
  const V3 e1 = IsTriangle ? pt(a) - v0 : vec(a);
  const V3 e2 = IsTriangle ? pt(b) - v0 : vec(b);
  const V3 d = vec(r.d);
  const V3 sv = pt(r.o) - v0;
  const V3 p = CGAL::cross_product(d, e2);
  const Q det = e1 * p;
  ExactHit e;
  Q u, v, t;
  if (!CGAL::is_zero(det)) {
    // Möller–Trumbore: u = s·(d×e2)/det, v = d·(s×e1)/det, t = e2·(s×e1)/det
    const V3 qv = CGAL::cross_product(sv, e1);
    u = (sv * p) / det;
    v = (d * qv) / det;
    t = (e2 * qv) / det;
    const Q w = IsTriangle ? Q(1) - u - v : Q(0);
    if (CGAL::is_negative(u) || CGAL::is_negative(v)) return std::nullopt;
    if (IsTriangle ? CGAL::is_negative(w) : (u > Q(1) || v > Q(1))) return std::nullopt;
    if (!r.in_range(t)) return std::nullopt;
    e.hit.boundary = CGAL::is_zero(u) || CGAL::is_zero(v) ||
                     (IsTriangle ? CGAL::is_zero(w) : (u == Q(1) || v == Q(1)));
  } else {
    // parallel: a hit only if the ray lies in the plane; then the first t of the overlap
    const V3 n = CGAL::cross_product(e1, e2);
    if (!CGAL::is_zero(n * sv)) return std::nullopt;
    // u(t) = ((s + t·d) × e2)·n / n·n, v(t) = (e1 × (s + t·d))·n / n·n, both linear in t
    const Q nn = n * n;
    const Q u0 = (CGAL::cross_product(sv, e2) * n) / nn, du = (CGAL::cross_product(d, e2) * n) / nn;
    const Q v0c = (CGAL::cross_product(e1, sv) * n) / nn, dv = (CGAL::cross_product(e1, d) * n) / nn;
    Interval iv = ray_interval(r);
    iv.clip(u0, du);
    iv.clip(v0c, dv);
    if (IsTriangle) {
      iv.clip(Q(1) - u0 - v0c, -du - dv);
    } else {
      iv.clip(Q(1) - u0, -du);
      iv.clip(Q(1) - v0c, -dv);
    }
    if (iv.empty) return std::nullopt;
    t = iv.lo;
    u = u0 + t * du;
    v = v0c + t * dv;
    e.hit.degenerate = true;
    e.hit.boundary = true;
  }
  fill(r, q, t, e);
  if (q.wants(out::normal)) set_normal(e, CGAL::cross_product(e1, e2));
  if (q.wants(out::uv)) {
    e.hit.u = nearest(u);
    e.hit.v = nearest(v);
    e.hit.has |= out::uv;
  }
  return e;
}

std::optional<ExactHit> plane(const Plane& s, const QRay& r, Query q) {
  const V3 n = vec(s.normal);
  const V3 o = vec(r.o);
  const Q den = n * vec(r.d);
  const Q num = -(n * o + Q(s.d));
  ExactHit e;
  Q t;
  if (CGAL::is_zero(den)) {
    if (!CGAL::is_zero(num)) return std::nullopt;
    t = r.tmin;  // the ray lies in the plane
    e.hit.degenerate = true;
  } else {
    t = num / den;
    if (!r.in_range(t)) return std::nullopt;
  }
  fill(r, q, t, e);
  if (q.wants(out::normal)) set_normal(e, n);
  if (q.wants(out::uv) && s.frame) {
    // the projected 2×2 system (seed §2) solved exactly by Cramer's rule
    const int px = s.proj_x, py = s.proj_y;
    const Q dx = r.o[std::size_t(px)] + t * r.d[std::size_t(px)] - Q(s.frame->origin[px]);
    const Q dy = r.o[std::size_t(py)] + t * r.d[std::size_t(py)] - Q(s.frame->origin[py]);
    const Q ux(s.frame->u[px]), uy(s.frame->u[py]), vx(s.frame->v[px]), vy(s.frame->v[py]);
    const Q det = ux * vy - vx * uy;
    e.hit.u = nearest((dx * vy - dy * vx) / det);
    e.hit.v = nearest((ux * dy - uy * dx) / det);
    e.hit.has |= out::uv;
  }
  return e;
}

}  // namespace

std::optional<ExactHit> intersect_exact_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                                 const ExactRay& r, Query q) {
  return patch<true>(v0, v1, v2, detail::qray(r), q);
}
std::optional<ExactHit> intersect_exact(const Plane& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return plane(s, detail::qray(r), q);
}
std::optional<ExactHit> intersect_exact(const Triangle& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return patch<true>(s.v0, s.v1, s.v2, detail::qray(r), q);
}
std::optional<ExactHit> intersect_exact(const Parallelogram& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return patch<false>(s.v0, s.e1, s.e2, detail::qray(r), q);
}
Crossings crossings(const Plane& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return single_event(intersect_exact(s, r, Query{Mode::first, q.outputs | out::t}), ts, normals);
}
Crossings crossings(const Triangle& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return single_event(intersect_exact(s, r, Query{Mode::first, q.outputs | out::t}), ts, normals);
}
Crossings crossings(const Parallelogram& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return single_event(intersect_exact(s, r, Query{Mode::first, q.outputs | out::t}), ts, normals);
}

bool cgal_ray_meets_triangle(const Triangle& s, const Ray& r) {
  const K::Triangle_3 tri(pt(s.v0), pt(s.v1), pt(s.v2));
  const K::Ray_3 ray(pt(r.origin), vec(r.dir));
  return CGAL::do_intersect(ray, tri);
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_SURFACE(Plane)
RAYCERT_CERTIFIED_SURFACE(Triangle)
RAYCERT_CERTIFIED_SURFACE(Parallelogram)

