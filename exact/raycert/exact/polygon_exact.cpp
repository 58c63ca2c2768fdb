// Exact general planar polygon in rationals (gmpxx mpq_class only: no CGAL, short compile).
// Plane n·(X − V0) = 0 with the exact Newell normal n = Σ Vi × V(i+1); t = n·(V0 − P0)/(n·p1);
// the closed point-in-polygon test on the projection that drops the stored axis.
// A ray lying in the plane hits at the first t ≥ tmin of the overlap (degenerate).

#include <algorithm>
#include <optional>
#include <vector>

#include "raycert/exact/certified_impl.h"
#include "raycert/intersect/polygon.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/rounding.h"

namespace raycert::exact {
namespace {

using Q = mpq_class;
using Q3 = std::array<Q, 3>;

struct Q2 {
  Q x, y;
};

Q qdot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// (x − a) × (y − a) in 2D
Q orient(const Q2& a, const Q2& b, const Q2& c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

struct Where {
  bool inside = false, boundary = false;
};

// The closed polygon: on an edge (orientation zero within the edge's box) is inside and
// boundary; else the crossing number of the half-line towards +x, an edge counting when
// exactly one end lies strictly above the point and the crossing is to its right.
Where locate(const std::vector<Q2>& poly, const Q2& p) {
  Where w;
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Q2& a = poly[i];
    const Q2& b = poly[(i + 1) % m];
    const Q o = orient(a, b, p);
    const int so = sgn(o);
    if (so == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
        p.y <= std::max(a.y, b.y)) {
      w.inside = w.boundary = true;
      return w;
    }
    const bool above_a = a.y > p.y, above_b = b.y > p.y;
    if (above_a != above_b && (above_b ? so > 0 : so < 0)) w.inside = !w.inside;
  }
  return w;
}

bool le_tmax(const Q& t, const ExactRay& r) { return !r.tmax || t <= *r.tmax; }

// A ray lying in the plane: the first t ≥ tmin at which its projection o + t·d meets the
// closed projected polygon (at tmin if it starts inside, else where it first reaches an
// edge), or nothing.
std::optional<Q> first_in_plane(const std::vector<Q2>& poly, const Q2& o, const Q2& d, const Q& tmin, bool& boundary) {
  const Q2 start{o.x + tmin * d.x, o.y + tmin * d.y};
  const Where w = locate(poly, start);
  if (w.inside) {
    boundary = w.boundary;
    return tmin;
  }
  boundary = true;
  std::optional<Q> best;
  auto offer = [&](const Q& t) {
    if (t >= tmin && (!best || t < *best)) best = t;
  };
  const std::size_t m = poly.size();
  const Q dd = d.x * d.x + d.y * d.y;
  for (std::size_t i = 0; i < m; ++i) {
    const Q2& a = poly[i];
    const Q2& b = poly[(i + 1) % m];
    const Q2 e{b.x - a.x, b.y - a.y}, ao{a.x - o.x, a.y - o.y};
    const Q de = d.x * e.y - d.y * e.x;
    if (sgn(de) != 0) {
      // o + t·d = a + u·e: t = (a − o) × e / (d × e), u = (a − o) × d / (d × e), 0 ≤ u ≤ 1
      const Q u = (ao.x * d.y - ao.y * d.x) / de;
      if (sgn(u) >= 0 && u <= 1) offer((ao.x * e.y - ao.y * e.x) / de);
    } else if (sgn(ao.x * d.y - ao.y * d.x) == 0) {
      // along the edge's line: both ends are reached, the nearer one first
      offer((ao.x * d.x + ao.y * d.y) / dd);
      offer(((b.x - o.x) * d.x + (b.y - o.y) * d.y) / dd);
    }
  }
  return best;
}

}  // namespace

std::optional<ExactHit> intersect_exact(const Polygon& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  const std::size_t m = s.vertices.size();
  std::vector<Q3> v(m);
  for (std::size_t i = 0; i < m; ++i)
    for (int c = 0; c < 3; ++c) v[i][std::size_t(c)] = to_rational(s.vertices[i][c]);
  // the exact Newell normal
  Q3 n{Q(0), Q(0), Q(0)};
  for (std::size_t i = 0; i < m; ++i) {
    const Q3& a = v[i];
    const Q3& b = v[(i + 1) % m];
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      n[c] += a[c1] * b[c2] - a[c2] * b[c1];
    }
  }
  const std::size_t pa = std::size_t(s.proj_x), pb = std::size_t(s.proj_y);
  std::vector<Q2> poly(m);
  for (std::size_t i = 0; i < m; ++i) poly[i] = {v[i][pa], v[i][pb]};

  const Q den = qdot(n, r.dir);
  Q3 s0;
  for (std::size_t c = 0; c < 3; ++c) s0[c] = v[0][c] - r.origin[c];
  const Q num = qdot(n, s0);
  ExactHit e;
  Q t;
  if (sgn(den) != 0) {
    t = num / den;
    if (t < r.tmin || !le_tmax(t, r)) return std::nullopt;
    const Where w = locate(poly, {r.origin[pa] + t * r.dir[pa], r.origin[pb] + t * r.dir[pb]});
    if (!w.inside) return std::nullopt;
    e.hit.boundary = w.boundary;
  } else {
    if (sgn(num) != 0) return std::nullopt;  // parallel, off the plane
    bool boundary = false;
    const auto first = first_in_plane(poly, {r.origin[pa], r.origin[pb]}, {r.dir[pa], r.dir[pb]}, r.tmin, boundary);
    if (!first || !le_tmax(*first, r)) return std::nullopt;
    t = *first;
    e.hit.degenerate = true;
    e.hit.boundary = boundary;
  }
  e.t = t;
  e.hit.t = nearest_double(t);
  e.hit.has = out::t;
  if (q.wants(out::point)) {
    for (std::size_t c = 0; c < 3; ++c) e.hit.point[int(c)] = nearest_double(r.origin[c] + t * r.dir[c]);
    e.hit.has |= out::point;
  }
  if (q.wants(out::normal)) {
    e.hit.normal = unit_vector(n);
    for (std::size_t c = 0; c < 3; ++c) e.normal_exact[c] = n[c];
    e.hit.has |= out::normal;
  }
  return e;
}

Crossings crossings(const Polygon& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return single_event(intersect_exact(s, r, Query{Mode::first, q.outputs | out::t}), ts, normals);
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_SURFACE(Polygon)

