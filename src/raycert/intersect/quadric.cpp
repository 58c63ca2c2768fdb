// robust tiers of the quadric and the sphere.
#include "raycert/intersect/quadric.h"

#include <algorithm>

#include "raycert/core/dd.h"
#include "raycert/roots/quadratic.h"

namespace raycert {
namespace {

constexpr double u = 0x1p-53;

// The first root in [tmin, tmax], conservatively against tmin (t − err ≥ tmin) as every
// robust tier; returns the index or −1.
int first_root(const roots::QuadraticRoots& rr, const Ray& r) {
  for (int k = 0; k < rr.n; ++k) {
    if (!std::isfinite(rr.err[k])) return -1;
    if (rr.t[k] - rr.err[k] >= r.tmin && rr.t[k] <= r.tmax) return k;
    if (rr.t[k] > r.tmax) return -1;
  }
  return -1;
}

Hit make_hit(double t, double err, const Ray& r, Query q) {
  Hit h;
  h.t = t;
  h.t_err = err;
  h.has = out::t;
  if (q.wants(out::point) || q.wants(out::normal)) {
    double e = 0;
    for (int i = 0; i < 3; ++i) {
      const double td = t * r.dir[i];
      h.point[i] = r.origin[i] + td;
      e = std::max(e, std::abs(r.dir[i]) * err + u * (std::abs(td) + std::abs(h.point[i])));
    }
    h.point_err = e * (1 + 8 * u);
    if (q.wants(out::point)) h.has |= out::point;
  }
  return h;
}

}  // namespace

namespace robust {

// A, B, C as compensated dot products over exact products: Q_ij·x_i = ph + pl exactly
// (TwoProduct), then ph·x_j and pl·x_j are Dot2's terms, so its bound covers the sums.
std::optional<Hit> intersect(const Quadric& s, const Ray& r, Query q) {
  const double o[4] = {r.origin.x, r.origin.y, r.origin.z, 1};
  const double d[4] = {r.dir.x, r.dir.y, r.dir.z, 0};
  CompensatedDot A, B, C;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double qij = s.at(i, j);
      if (qij == 0) continue;
      const DD pd = two_prod(qij, d[i]), po = two_prod(qij, o[i]);
      if (i < 3 && j < 3) {
        A.add(pd.hi, d[j]);
        A.add(pd.lo, d[j]);
      }
      if (i < 3) {
        B.add(pd.hi, o[j]);
        B.add(pd.lo, o[j]);
      }
      C.add(po.hi, o[j]);
      C.add(po.lo, o[j]);
    }
  const double a = A.value(), b = B.value(), c = C.value();
  const auto rr = roots::solve(a, b, c, A.bound(a), B.bound(b), C.bound(c));
  const int k = first_root(rr, r);
  if (k < 0) return std::nullopt;
  Hit h = make_hit(rr.t[k], rr.err[k], r, q);
  if (q.wants(out::normal)) {
    const double x[4] = {h.point.x, h.point.y, h.point.z, 1};
    Vec3d g;
    for (int i = 0; i < 3; ++i) {
      CompensatedDot gi;
      for (int j = 0; j < 4; ++j) gi.add(s.at(i, j), x[j]);
      g[i] = gi.value();
    }
    h.normal = (1 / std::sqrt(dot(g, g))) * g;
    h.has |= out::normal;
  }
  return h;
}

// f = P0 − centre exactly as fh + fl (TwoSum); A = p1·p1, B = f·p1, C = f·f − R² as
// compensated dot products (fl·fl is dropped and added to the bound); the discriminant
// in the perpendicular-distance form D = A·R² − |f × p1|² (Ray Tracing Gems ch. 7), each
// component of f × p1 a compensated dot product of four exact terms.
std::optional<Hit> intersect(const Sphere& s, const Ray& r, Query q) {
  Vec3d fh, fl;
  for (int i = 0; i < 3; ++i) {
    const DD f = two_sum(r.origin[i], -s.center[i]);
    fh[i] = f.hi;
    fl[i] = f.lo;
  }
  CompensatedDot A, B, C;
  double dropped = 0;
  for (int i = 0; i < 3; ++i) {
    A.add(r.dir[i], r.dir[i]);
    B.add(fh[i], r.dir[i]);
    B.add(fl[i], r.dir[i]);
    C.add(fh[i], fh[i]);
    C.add(2 * fh[i], fl[i]);
    dropped += fl[i] * fl[i];
  }
  C.add(-s.radius, s.radius);
  const double a = A.value(), b = B.value(), c = C.value();
  const double ea = A.bound(a), eb = B.bound(b), ec = C.bound(c) + dropped * (1 + 4 * u);
  // w = f × p1 and |w|²
  double w2 = 0, ew2 = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    CompensatedDot w;
    w.add(fh[j], r.dir[k]);
    w.add(-fh[k], r.dir[j]);
    w.add(fl[j], r.dir[k]);
    w.add(-fl[k], r.dir[j]);
    const double wv = w.value(), ew = w.bound(wv);
    w2 += wv * wv;
    ew2 += 2 * std::abs(wv) * ew + ew * ew;
  }
  ew2 = (ew2 + 4 * u * w2) * (1 + 8 * u);  // the three squares and two sums: γ(3)·w2 < 4u·w2
  const double R2 = s.radius * s.radius;
  const double aR2 = a * R2;
  const double D = aR2 - w2;
  // |A·R² − Â·R̂²| ≤ R²·ea + Â·u·R² (R² rounded) + u·|aR2| (the product), then the subtraction
  const double eD = (R2 * ea * (1 + u) + 2 * u * std::abs(aR2) + ew2 + u * std::abs(D)) * (1 + 8 * u);
  const auto rr = roots::solve_with_discriminant(a, b, c, D, ea, eb, ec, eD);
  const int k = first_root(rr, r);
  if (k < 0) return std::nullopt;
  Hit h = make_hit(rr.t[k], rr.err[k], r, q);
  if (q.wants(out::normal)) {
    h.normal = (1 / s.radius) * (h.point - s.center);
    h.has |= out::normal;
  }
  return h;
}

}  // namespace robust
}  // namespace raycert
