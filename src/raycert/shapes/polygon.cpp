#include "raycert/shapes/polygon.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "raycert/core/fp_constants.h"
#include "raycert/core/dd.h"
#include "raycert/core/error.h"
#include "raycert/shapes/validate_impl.h"
#include "raycert/core/expansion.h"

namespace raycert {
namespace {

// A growing non-overlapping expansion (Shewchuk 1997, Grow-Expansion with zero
// elimination) held in a vector: construction-time sums of many products, where the
// fixed-size buffer of exact_sign_of_sum could overflow. Components in increasing
// magnitude; exact barring overflow and underflow of the products.
struct Expansion {
  std::vector<double> e;
  void add(double b) {
    std::size_t m = 0;
    double q = b;
    for (double c : e) {
      const DD s = two_sum(q, c);
      q = s.hi;
      if (s.lo != 0) e[m++] = s.lo;
    }
    e.resize(m);
    if (q != 0) e.push_back(q);
  }
  bool inexact = false;  // a product left the range where TwoProduct is exact
  void add_product(double a, double b) {
    const DD p = two_prod(a, b);
    if (a != 0 && b != 0 && !fp::two_product_exact(p.hi)) inexact = true;
    add(p.lo);
    add(p.hi);
  }
  void add(const Expansion& o, double scale) {  // += o·scale
    for (double c : o.e) add_product(c, scale);
  }
  [[nodiscard]] int sign() const { return e.empty() ? 0 : (e.back() > 0 ? 1 : -1); }
  [[nodiscard]] Bounded bounded() const {  // double-double value with a rigorous bound
    Bounded acc = Bounded::exact(0.0);
    for (double c : e) acc = acc + Bounded::exact(c);
    return acc;
  }
};

struct P2 {
  double x, y;
};

// Exact sign of the orientation of (a, b, c): ax·by − ax·cy + bx·cy − bx·ay + cx·ay − cx·by.
int orient(P2 a, P2 b, P2 c) {
  const DD p[6] = {two_prod(a.x, b.y), two_prod(a.x, c.y), two_prod(b.x, c.y),
                   two_prod(b.x, a.y), two_prod(c.x, a.y), two_prod(c.x, b.y)};
  double terms[12];
  for (int i = 0; i < 6; ++i) {
    const double s = (i % 2 == 0) ? 1.0 : -1.0;
    terms[2 * i] = s * p[i].lo;
    terms[2 * i + 1] = s * p[i].hi;
  }
  return exact_sign_of_sum(terms, terms + 12);
}

// c, collinear with a and b, lies on the closed segment ab (exact comparisons).
bool on_segment(P2 a, P2 b, P2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

// The closed segments ab and cd have a common point.
bool segments_meet(P2 a, P2 b, P2 c, P2 d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

std::string vname(const std::string& field, std::size_t i) { return field + ".vertices[" + std::to_string(i) + "]"; }

std::string edge_name(std::size_t i, std::size_t m) {
  return "edge " + std::to_string(i) + " (vertices[" + std::to_string(i) + "]–vertices[" +
         std::to_string((i + 1) % m) + "])";
}

}  // namespace

Polygon make_polygon(std::vector<Vec3d> vertices, const std::string& field, double planarity_tolerance) {
  const std::size_t m = vertices.size();
  if (!(planarity_tolerance >= 0) || !std::isfinite(planarity_tolerance))
    throw InputError(field + ".planarity_tolerance", "must be a finite number ≥ 0");
  if (m < 3) throw InputError(field + ".vertices", "needs at least 3 vertices, got " + std::to_string(m));
  for (std::size_t i = 0; i < m; ++i) detail::require_finite(vertices[i], vname(field, i));
  for (std::size_t i = 0; i < m; ++i)
    if (vertices[i] == vertices[(i + 1) % m])
      throw InputError(vname(field, (i + 1) % m),
                       "repeats vertices[" + std::to_string(i) + "] (zero-length " + edge_name(i, m) + ")");

  // The exact Newell normal: n_c = Σ_i (V_i[c+1]·V_{i+1}[c+2] − V_i[c+2]·V_{i+1}[c+1]).
  Expansion n[3];
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3d& a = vertices[i];
    const Vec3d& b = vertices[(i + 1) % m];
    for (int c = 0; c < 3; ++c) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      n[c].add_product(a[c1], b[c2]);
      n[c].add_product(-a[c2], b[c1]);
    }
  }
  if (n[0].inexact || n[1].inexact || n[2].inexact)
    throw InputError(field + ".vertices", "products of the coordinates overflow or underflow (coordinates beyond "
                                          "about 2^500 or below 2^-480 are not supported: scale the scene)");
  if (n[0].sign() == 0 && n[1].sign() == 0 && n[2].sign() == 0)
    throw InputError(field + ".vertices", "zero Newell normal: the vertices are collinear (or enclose no area)");

  Polygon p;
  for (int c = 0; c < 3; ++c) {
    const Bounded b = n[c].bounded();
    p.normal[c] = b.v.hi;
    p.normal_lo[c] = b.v.lo;
    p.normal_err[c] = b.err;
    if (!std::isfinite(b.v.hi) || !std::isfinite(b.err))
      throw InputError(field + ".vertices", "the Newell normal overflows (coordinates too large)");
  }

  // The dominant axis, exactly: |n_i| ≥ |n_j| iff sign(|n_i| − |n_j|) ≥ 0; ties to the lower axis.
  auto abs_ge = [&](int i, int j) {
    Expansion diff;
    diff.add(n[i], n[i].sign() < 0 ? -1.0 : 1.0);
    diff.add(n[j], n[j].sign() < 0 ? 1.0 : -1.0);
    return diff.sign() >= 0;
  };
  p.axis = (abs_ge(0, 1) && abs_ge(0, 2)) ? 0 : (abs_ge(1, 2) ? 1 : 2);
  p.proj_x = (p.axis + 1) % 3;
  p.proj_y = (p.axis + 2) % 3;
  p.orientation = n[p.axis].sign();

  std::vector<P2> q(m);
  for (std::size_t i = 0; i < m; ++i) q[i] = {vertices[i][p.proj_x], vertices[i][p.proj_y]};
  for (std::size_t i = 0; i < m; ++i)
    if (q[i].x == q[(i + 1) % m].x && q[i].y == q[(i + 1) % m].y)
      throw InputError(vname(field, (i + 1) % m), "projects onto vertices[" + std::to_string(i) + "] (zero-length " +
                                                      edge_name(i, m) + " in the projection)");

  // Size: the largest extent of the bounding box.
  for (int c = 0; c < 3; ++c) {
    double lo = vertices[0][c], hi = lo;
    for (const Vec3d& v : vertices) {
      lo = std::min(lo, v[c]);
      hi = std::max(hi, v[c]);
    }
    p.size = std::max(p.size, hi - lo);
  }

  // Planarity: the exact residual r_i = n·(V_i − V0) = Σ_c n_c·V_i[c] − n_c·V0[c];
  // distance |r_i|/|n| against planarity_tolerance × size (exactly zero for tolerance 0).
  const double nlen = std::hypot(p.normal.x, p.normal.y, p.normal.z);
  const double allowed = planarity_tolerance * p.size;
  std::size_t worst = 0;
  double worst_dist = -1;
  for (std::size_t i = 1; i < m; ++i) {
    Expansion r;
    for (int c = 0; c < 3; ++c) {
      r.add(n[c], vertices[i][c]);
      r.add(n[c], -vertices[0][c]);
    }
    if (r.sign() == 0) continue;
    const double dist = std::abs(r.bounded().v.hi) / nlen;
    if ((planarity_tolerance == 0 || !(dist <= allowed)) && !(dist <= worst_dist)) {
      worst = i;
      worst_dist = dist;
    }
  }
  if (worst != 0) {  // name the farthest vertex
    std::ostringstream os;
    os << "lies " << worst_dist << " from the plane through vertices[0] with the Newell normal, more than "
       << "planarity_tolerance × size = " << planarity_tolerance << " × " << p.size << ": not planar";
    throw InputError(vname(field, worst), os.str());
  }

  // Simplicity of the projected polygon: adjacent edges may meet only at their common
  // vertex (no fold back along a line), non-adjacent edges not at all.
  for (std::size_t i = 0; i < m; ++i) {
    const P2 a = q[i], b = q[(i + 1) % m], c = q[(i + 2) % m];
    if (orient(a, b, c) == 0 && (on_segment(a, b, c) || on_segment(b, c, a)))
      throw InputError(field + ".vertices", edge_name(i, m) + " and " + edge_name((i + 1) % m, m) +
                                                " overlap in the projection: self-intersecting polygon");
  }
  // Non-adjacent edges, by sort and sweep on x: only edges whose x ranges overlap are
  // compared, and of those only the ones whose y ranges overlap get the exact test. That
  // is O(m log m + k) for the k pairs overlapping in x — linear-ish for any polygon that
  // is not a comb of long edges stacked over one another. Such pathological inputs are
  // refused with a message rather than checked for minutes.
  auto lo_x = [&](std::size_t e) { return std::min(q[e].x, q[(e + 1) % m].x); };
  auto hi_x = [&](std::size_t e) { return std::max(q[e].x, q[(e + 1) % m].x); };
  auto lo_y = [&](std::size_t e) { return std::min(q[e].y, q[(e + 1) % m].y); };
  auto hi_y = [&](std::size_t e) { return std::max(q[e].y, q[(e + 1) % m].y); };
  std::vector<std::size_t> by_x(m);
  for (std::size_t e = 0; e < m; ++e) by_x[e] = e;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return lo_x(a) < lo_x(b) || (lo_x(a) == lo_x(b) && a < b); });
  std::uint64_t candidates = 0, tested = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t a = by_x[k];
    for (std::size_t l = k + 1; l < m && lo_x(by_x[l]) <= hi_x(a); ++l) {
      const std::size_t b = by_x[l];
      const std::size_t i = std::min(a, b), j = std::max(a, b);
      if (j == i + 1 || (i == 0 && j == m - 1)) continue;  // adjacent: checked above
      if (++candidates > polygon_max_sweep_candidates || tested > polygon_max_exact_tests)
        throw InputError(field + ".vertices",
                         "too many edges overlap one another (more than " +
                             std::to_string(polygon_max_sweep_candidates) + " pairs overlapping in x, or " +
                             std::to_string(polygon_max_exact_tests) +
                             " in x and y) for the self-intersection check to finish in seconds: split the "
                             "polygon, or give it as a mesh");
      if (hi_y(a) < lo_y(b) || hi_y(b) < lo_y(a)) continue;
      ++tested;
      if (segments_meet(q[i], q[(i + 1) % m], q[j], q[(j + 1) % m]))
        throw InputError(field + ".vertices", edge_name(i, m) + " and " + edge_name(j, m) +
                                                  " intersect in the projection: self-intersecting polygon");
    }
  }

  p.unit_normal = detail::unit(p.normal);
  p.d = -dot(p.normal, vertices[0]);
  // the certified filter evaluates polynomials of degree 5: |x| ∈ [2^-150, 2^150] or 0
  for (const Vec3d& v : vertices)
    for (int c = 0; c < 3; ++c) {
      if (!fp::in_certified_range<5>(v[c])) p.filter_range = false;
    }
  p.vertices = std::move(vertices);
  return p;
}

}  // namespace raycert
