// Exact parallel planes, convex polyhedron and box in rationals.
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "raycert/core/error.h"
#include "raycert/exact/certified_impl.h"
#include "raycert/intersect/box.h"
#include "raycert/intersect/convex_polyhedron.h"
#include "raycert/intersect/parallel_planes.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/qray_impl.h"
#include "raycert/exact/rounding.h"

namespace raycert::exact {
namespace {

using detail::Q;
using detail::QRay;
using detail::mpq;
double nearest(const Q& q) { return nearest_double(mpq(q)); }

Q qdot(const Vec3d& a, const std::array<Q, 3>& b) { return Q(a.x) * b[0] + Q(a.y) * b[1] + Q(a.z) * b[2]; }

bool le_tmax(const Q& t, const QRay& r) { return r.le_tmax(t); }

ExactHit make_hit(const Q& t, const QRay& r, Query q, const Vec3d& normal) {
  ExactHit e;
  e.t = t;
  e.hit.t = nearest(t);
  e.hit.has = out::t;
  if (q.wants(out::point)) {
    for (std::size_t i = 0; i < 3; ++i) e.hit.point[int(i)] = nearest(r.o[i] + t * r.d[i]);
    e.hit.has |= out::point;
  }
  if (q.wants(out::normal)) {
    const std::array<mpq_class, 3> n{normal.x, normal.y, normal.z};
    e.hit.normal = unit_vector(n);
    for (std::size_t i = 0; i < 3; ++i) e.normal_exact[i] = n[i];
    e.hit.has |= out::normal;
  }
  return e;
}

// The line's interval [E, X] in the polyhedron, with the faces that set it.
struct Line {
  bool empty = false;
  std::optional<Q> E, X;
  long kin = -1, kout = -1;
  int nin = 0, nout = 0;  // how many faces reach E, X (more than one: an edge or vertex)
  long on_face = -1;      // a face plane the line lies in
};

Line line_interval(const ConvexPolyhedron& s, const QRay& r) {
  Line L;
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    const HalfSpace& h = s.planes[k];
    const Q den = qdot(h.n, r.d);
    const Q num = qdot(h.n, r.o) + Q(h.d);
    if (CGAL::is_zero(den)) {
      if (CGAL::is_positive(num)) { L.empty = true; return L; }
      if (CGAL::is_zero(num) && L.on_face < 0) L.on_face = long(k);
      continue;
    }
    const Q t = -num / den;
    if (CGAL::is_negative(den)) {
      if (!L.E || t > *L.E) { L.E = t; L.kin = long(k); L.nin = 1; }
      else if (t == *L.E) ++L.nin;
    } else {
      if (!L.X || t < *L.X) { L.X = t; L.kout = long(k); L.nout = 1; }
      else if (t == *L.X) ++L.nout;
    }
  }
  if (L.E && L.X && *L.E > *L.X) L.empty = true;
  return L;
}

std::optional<ExactHit> planes_hit(const ParallelPlanes& s, const QRay& r, Query q, long* prim) {
  const Q den = qdot(s.normal, r.d);
  const Q np0 = qdot(s.normal, r.o);
  if (CGAL::is_zero(den)) {
    for (std::size_t i = 0; i < s.d.size(); ++i)
      if (CGAL::is_zero(np0 + Q(s.d[i]))) {  // the ray lies in plane i
        ExactHit e = make_hit(r.tmin, r, q, s.normal);
        e.hit.degenerate = true;
        if (prim) *prim = long(i);
        return e;
      }
    return std::nullopt;
  }
  std::optional<Q> best;
  long bi = -1;
  for (std::size_t i = 0; i < s.d.size(); ++i) {
    const Q t = -(np0 + Q(s.d[i])) / den;
    if (!r.in_range(t)) continue;
    if (!best || t < *best) { best = t; bi = long(i); }
  }
  if (!best) return std::nullopt;
  if (prim) *prim = bi;
  return make_hit(*best, r, q, s.normal);
}

Crossings planes_crossings(const ParallelPlanes& s, const QRay& r, Query q, std::vector<QuadNum>* ts_out = nullptr) {
  Crossings x;
  const Q den = qdot(s.normal, r.d);
  const Q np0 = qdot(s.normal, r.o);
  if (CGAL::is_zero(den)) {
    long p = -1;
    if (auto h = planes_hit(s, r, q, &p)) {
      x.events.push_back({h->hit, EventKind::touch, p});
      if (ts_out) ts_out->push_back(h->t);
    }
    return x;
  }
  std::vector<std::pair<Q, long>> ts;
  for (std::size_t i = 0; i < s.d.size(); ++i) {
    const Q t = -(np0 + Q(s.d[i])) / den;
    if (r.in_range(t)) ts.emplace_back(t, long(i));
  }
  std::stable_sort(ts.begin(), ts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, i] : ts) {
    x.events.push_back({make_hit(t, r, q, s.normal).hit, EventKind::cross, i});
    if (ts_out) ts_out->push_back(mpq(t));
  }
  return x;
}

std::optional<ExactHit> poly_hit(const ConvexPolyhedron& s, const QRay& r, Query q, long* prim) {
  const Line L = line_interval(s, r);
  if (L.empty) return std::nullopt;
  const Q& tmin = r.tmin;
  std::optional<Q> t;
  long k = -1;
  bool boundary = false, degenerate = false;
  if (L.on_face >= 0) {
    // the line lies in a face's plane: every point of [E, X] is on the boundary
    t = L.E && *L.E > tmin ? *L.E : tmin;
    if (L.X && *t > *L.X) return std::nullopt;
    k = L.on_face;
    degenerate = boundary = true;
  } else if (L.E && *L.E >= tmin) {
    t = *L.E;
    k = L.kin;
    boundary = L.nin > 1 || (L.X && *L.X == *L.E);
  } else if (L.X && *L.X >= tmin) {
    t = *L.X;  // from inside: the exit
    k = L.kout;
    boundary = L.nout > 1;
  } else {
    return std::nullopt;
  }
  if (!le_tmax(*t, r)) return std::nullopt;
  if (prim) *prim = k;
  ExactHit e = make_hit(*t, r, q, s.planes[std::size_t(k)].n);
  e.hit.boundary = boundary;
  e.hit.degenerate = degenerate;
  return e;
}

Crossings poly_crossings(const ConvexPolyhedron& s, const QRay& r, Query q, std::vector<QuadNum>* ts_out = nullptr) {
  Crossings x;
  x.solid = true;
  const Line L = line_interval(s, r);
  if (L.empty) return x;
  const Q& tmin = r.tmin;
  x.inside_at_tmin = (!L.E || *L.E <= tmin) && (!L.X || *L.X >= tmin);
  if (L.on_face >= 0) {
    long p = -1;
    if (auto h = poly_hit(s, r, q, &p)) {
      x.events.push_back({h->hit, EventKind::touch, p});
      if (ts_out) ts_out->push_back(h->t);
    }
    return x;
  }
  auto in_range = [&](const Q& t) { return t >= tmin && le_tmax(t, r); };
  // an event on two faces or more is on an edge or a vertex (boundary), as in poly_hit
  if (L.E && L.X && *L.E == *L.X) {
    if (in_range(*L.E)) {
      x.events.push_back({make_hit(*L.E, r, q, s.planes[std::size_t(L.kin)].n).hit, EventKind::touch, L.kin});
      x.events.back().hit.boundary = true;
      if (ts_out) ts_out->push_back(mpq(*L.E));
    }
    return x;
  }
  if (L.E && in_range(*L.E)) {
    x.events.push_back({make_hit(*L.E, r, q, s.planes[std::size_t(L.kin)].n).hit, EventKind::enter, L.kin});
    x.events.back().hit.boundary = L.nin > 1;
    if (ts_out) ts_out->push_back(mpq(*L.E));
  }
  if (L.X && in_range(*L.X)) {
    x.events.push_back({make_hit(*L.X, r, q, s.planes[std::size_t(L.kout)].n).hit, EventKind::leave, L.kout});
    x.events.back().hit.boundary = L.nout > 1;
    if (ts_out) ts_out->push_back(mpq(*L.X));
  }
  return x;
}

}  // namespace

using detail::qray;
std::optional<ExactHit> intersect_exact(const ParallelPlanes& s, const ExactRay& r, Query q, long* prim) {
  return planes_hit(s, qray(r), q, prim);
}
std::optional<ExactHit> intersect_exact(const ConvexPolyhedron& s, const ExactRay& r, Query q, long* prim) {
  return poly_hit(s, qray(r), q, prim);
}
std::optional<ExactHit> intersect_exact(const Box& s, const ExactRay& r, Query q, long* prim) {
  return poly_hit(s.planes, qray(r), q, prim);
}
// each event's normal: the normal of the plane or face it is on
namespace {
void face_normals(const Crossings& x, const std::vector<HalfSpace>* faces, const Vec3d* family_normal,
                  std::vector<std::array<QuadNum, 3>>* normals) {
  if (!normals) return;
  for (const Event& e : x.events) {
    const Vec3d& n = family_normal ? *family_normal : (*faces)[std::size_t(e.prim)].n;
    normals->push_back({mpq_class(n.x), mpq_class(n.y), mpq_class(n.z)});
  }
}
}  // namespace
Crossings crossings(const ParallelPlanes& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x = planes_crossings(s, qray(r), q, ts);
  face_normals(x, nullptr, &s.normal, normals);
  return x;
}
Crossings crossings(const ConvexPolyhedron& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x = poly_crossings(s, qray(r), q, ts);
  face_normals(x, &s.planes, nullptr, normals);
  return x;
}
Crossings crossings(const Box& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x = poly_crossings(s.planes, qray(r), q, ts);
  face_normals(x, &s.planes.planes, nullptr, normals);
  return x;
}

void check_nonempty(const ConvexPolyhedron& s, const std::string& field) {
  // feasibility of {x : n_k·x ≤ −d_k}, variables free
  CGAL::Quadratic_program<Q> lp(CGAL::SMALLER, false, 0, false, 0);
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    for (int i = 0; i < 3; ++i) lp.set_a(i, int(k), Q(s.planes[k].n[i]));
    lp.set_b(int(k), -Q(s.planes[k].d));
  }
  const auto sol = CGAL::solve_linear_program(lp, Q());
  if (sol.is_infeasible()) throw InputError(field + ".planes", "the half-spaces have no common point: empty polyhedron");
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_BY_FILTER(ParallelPlanes)
RAYCERT_CERTIFIED_BY_FILTER(ConvexPolyhedron)
RAYCERT_CERTIFIED_BY_FILTER(Box)

