// Internal to exact/ (not installed; includes CGAL): a ray with CGAL rational data, built
// from a double Ray or an ExactRay, and the checks every exact intersector shares.
#pragma once

#include <CGAL/Gmpq.h>

#include <array>
#include <cmath>
#include <optional>

#include "raycert/exact/exact.h"

namespace raycert::exact::detail {

using Q = CGAL::Gmpq;

inline Q q_of(const mpq_class& x) { return Q(x.get_mpq_t()); }
inline mpq_class mpq(const Q& q) { return mpq_class(q.mpq()); }

struct QRay {
  std::array<Q, 3> o, d;
  Q tmin;
  std::optional<Q> tmax;  // empty: +∞
  bool le_tmax(const Q& t) const { return !tmax || t <= *tmax; }
  bool in_range(const Q& t) const { return t >= tmin && le_tmax(t); }
};

inline QRay qray(const Ray& r) {
  QRay q;
  for (int i = 0; i < 3; ++i) {
    q.o[std::size_t(i)] = Q(r.origin[i]);
    q.d[std::size_t(i)] = Q(r.dir[i]);
  }
  q.tmin = Q(r.tmin);
  if (!std::isinf(r.tmax)) q.tmax = Q(r.tmax);
  return q;
}

inline QRay qray(const ExactRay& r) {
  QRay q;
  for (std::size_t i = 0; i < 3; ++i) {
    q.o[i] = q_of(r.origin[i]);
    q.d[i] = q_of(r.dir[i]);
  }
  q.tmin = q_of(r.tmin);
  if (r.tmax) q.tmax = q_of(*r.tmax);
  return q;
}

}  // namespace raycert::exact::detail
