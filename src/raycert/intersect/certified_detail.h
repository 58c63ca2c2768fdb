// Shared pieces of the certified filter: double-double vectors with bounds, tri-state
// conditions, range checks and correct rounding of the outputs. Internal (namespace detail).
#pragma once

#include <cmath>

#include "raycert/core/dd.h"
#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/verdict.h"

namespace raycert::detail {

// ---------------------------------------------------------------------------------
// certified: every decision is a sign of a polynomial in the inputs, evaluated in
// double-double (Bounded) with a rigorous error bound; t = Nt/det is rounded when the
// bound decides it.
using B = Bounded;

struct BV {
  B x, y, z;
  B& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

inline BV bv(const Vec3d& a) { return {B::exact(a.x), B::exact(a.y), B::exact(a.z)}; }
inline BV bv_diff(const Vec3d& a, const Vec3d& b) {  // a − b, exact
  return {B::exact(two_sum(a.x, -b.x)), B::exact(two_sum(a.y, -b.y)), B::exact(two_sum(a.z, -b.z))};
}
inline B bdot(const BV& a, const BV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline BV bcross(const BV& a, const BV& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline bool ray_in_range(const Ray& r) {
  for (int i = 0; i < 3; ++i)
    if (!certified::in_certified_range(r.origin[i]) || !certified::in_certified_range(r.dir[i])) return false;
  return certified::in_certified_range(r.tmin) && (std::isinf(r.tmax) || certified::in_certified_range(r.tmax));
}

inline bool vec_in_range(const Vec3d& v) {
  return certified::in_certified_range(v.x) && certified::in_certified_range(v.y) &&
         certified::in_certified_range(v.z);
}

// Tri-state accumulation of the conditions "sign ≥ 0": false beats undecided beats true.
struct Conditions {
  bool failed = false, undecided = false;
  void require_nonneg(int sign_times_orientation, bool decided) {
    if (!decided) undecided = true;
    else if (sign_times_orientation < 0) failed = true;
  }
  void nonneg(const B& x, int orientation) {
    const int s = x.sign();
    require_nonneg(s * orientation, s != 0);
  }
};

// Range test of t: tmin ≤ t ≤ tmax from the signs of t − tmin and tmax − t.
inline void check_range(const B& t, const Ray& r, Conditions& c) {
  c.nonneg(t - B::exact(r.tmin), 1);
  if (!std::isinf(r.tmax)) c.nonneg(B::exact(r.tmax) - t, 1);
}

inline bool round_outputs(const B& t, const Ray& r, Query q, Hit& h) {
  if (!certified::decide_rounding(t, h.t)) return false;
  h.has = out::t;
  if (q.wants(out::point)) {
    // each coordinate P0_i + t·p1_i rounded to nearest, when the bound decides it
    for (int i = 0; i < 3; ++i)
      if (!certified::decide_rounding(B::exact(r.origin[i]) + t * r.dir[i], h.point[i])) return false;
    h.has |= out::point;
  }
  return true;
}

}  // namespace raycert::detail
