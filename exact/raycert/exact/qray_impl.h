// Internal to exact/ (not installed): the rational ray every exact intersector of the
// rational family reads, and the checks they share. The one rational type of exact/ is
// GMP's mpq_class; CGAL's kernels and solvers run on it through <CGAL/gmpxx.h>.
#pragma once

#include <CGAL/gmpxx.h>

#include <array>
#include <optional>

#include "raycert/exact/exact.h"

namespace raycert::exact::detail {

using Q = mpq_class;

inline const mpq_class& mpq(const Q& q) { return q; }

// An ExactRay seen as the intersectors read it (o, d, tmin, tmax; tmax empty: +∞).
struct QRay {
  const std::array<Q, 3>& o;
  const std::array<Q, 3>& d;
  const Q& tmin;
  const std::optional<Q>& tmax;
  bool le_tmax(const Q& t) const { return !tmax || t <= *tmax; }
  bool in_range(const Q& t) const { return t >= tmin && le_tmax(t); }
};

inline QRay qray(const ExactRay& r) { return {r.origin, r.dir, r.tmin, r.tmax}; }

}  // namespace raycert::exact::detail
