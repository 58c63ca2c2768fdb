// The certified mesh walk's first look at a triangle: on which side of each edge the ray's
// line passes, in the ray's sheared frame (Woop, Benthin, Wald, JCGT 2(1), 2013, §3),
// in plain double with a static bound. Internal (namespace detail).
//
// Exact statement. With the exact frame — kz the axis of the largest |p1_i|, sx = p1_kx/p1_kz,
// sy = p1_ky/p1_kz — a point V maps to X = a_kx − sx·a_kz, Y = a_ky − sy·a_kz, a = V − P0:
// the projection along p1, so the line meets the closed triangle (A, B, C) iff the origin
// (0, 0) lies in the projected triangle. Its edge functions E_AB = X_A·Y_B − Y_A·X_B,
// E_BC, E_CA (each the signed volume p1·((A − P0) × (B − P0)) times the same 1/|p1_kz|,
// the swap of kx and ky for p1_kz < 0 taking the sign) are
// then never of strictly opposite signs; all three strictly of one sign means the line
// crosses the triangle's interior (the projection is then not degenerate). So two exact
// edge functions of opposite signs prove a miss whatever t, and three of one sign a
// crossing strictly inside.
//
// Bound. In double (no contraction: the build has -ffp-contract=off), â = fl(V − P0),
// ŝx = fl(p1_kx/p1_kz), X̂ = fl(â_kx − fl(ŝx·â_kz)) and m_X = fl(|â_kx| + fl(|ŝx|·|â_kz|));
// with the model fl(x ∘ y) = (x ∘ y)(1 + δ) + η, |δ| ≤ u, η = 0 for ± and |η| ≤ 2^-1075
// for × and / (Higham, Accuracy and Stability of Numerical Algorithms, §2.1):
//   |X̂ − X| ≤ γ6·m_X + 2^-1073 (ŝx exact to a relative u: the ray in the certified range
//   makes p1_kx/p1_kz 0 or above 2^-500, so the division does not underflow; |ŝx| ≤ 1);
//   Ê = fl(fl(X̂_A·Ŷ_B) − fl(Ŷ_A·X̂_B)) then lies within
//   (2γ6 + γ2)(1 + γ6)²·(m_XA·m_YB + m_YA·m_XB) + 2^-1071·(1 + m_XA + m_YA + m_XB + m_YB)
//   of E_AB, which 2^-48·M̂ + 2^-1070·(1 + s_A + s_B) covers: M̂ = fl(m_XA·m_YB + m_YA·m_XB)
//   ≥ (1 − γ3)·M − 2^-1074 and 2^-48 = 32u > 14u(1 + γ7)/(1 − γ3) with room; s = fl(m_X + m_Y).
// An overflow or a NaN makes the bound infinite or the comparison false: undecided.
#pragma once

#include <cmath>

#include "raycert/core/ray.h"
#include "raycert/core/vec3.h"
#include "raycert/intersect/robust_detail.h"

namespace raycert::detail {

enum class LineVerdict { miss, inside, undecided };

// The ray's frame, once per ray; `usable` false (every triangle undecided here) for a ray
// outside the certified range, where the division above may underflow.
struct LineFrame {
  Shear sh;
  Vec3d o;
  double asx, asy;  // |ŝx|, |ŝy|
  bool usable;
  LineFrame(const Ray& r, bool in_range) : sh(r.dir), o(r.origin), asx(std::abs(sh.sx)), asy(std::abs(sh.sy)),
                                           usable(in_range && r.dir[sh.kz] != 0) {}
};

struct LinePoint {
  double x, y, mx, my, s;
};

[[gnu::always_inline]] inline LinePoint line_point(const LineFrame& f, const Vec3d& v) {
  // Shear::point's operations, on the three components read by axis: through Shear::point
  // on a = v − P0 the certified walk ran 6,208 instructions a ray against about 4,900
  // (callgrind, the bumpy 97,200-triangle mesh from inside)
  const double ax = v[f.sh.kx] - f.o[f.sh.kx], ay = v[f.sh.ky] - f.o[f.sh.ky], az = v[f.sh.kz] - f.o[f.sh.kz];
  LinePoint p;
  p.x = ax - f.sh.sx * az;
  p.y = ay - f.sh.sy * az;
  p.mx = std::abs(ax) + f.asx * std::abs(az);
  p.my = std::abs(ay) + f.asy * std::abs(az);
  p.s = p.mx + p.my;
  return p;
}

// +1 or −1 when the bound decides the sign of E_AB, 0 when it does not.
[[gnu::always_inline]] inline int line_edge_sign(const LinePoint& a, const LinePoint& b) {
  const double e = a.x * b.y - a.y * b.x;
  const double bound = 0x1p-48 * (a.mx * b.my + a.my * b.mx) + 0x1p-1070 * (1 + a.s + b.s);
  return e > bound ? 1 : e < -bound ? -1 : 0;
}

[[gnu::always_inline]] inline LineVerdict line_verdict(const LineFrame& f, const Vec3d& v0, const Vec3d& v1,
                                                       const Vec3d& v2) {
  if (!f.usable) return LineVerdict::undecided;
  const LinePoint a = line_point(f, v0), b = line_point(f, v1), c = line_point(f, v2);
  const int s0 = line_edge_sign(b, c), s1 = line_edge_sign(c, a);
  if (s0 * s1 < 0) return LineVerdict::miss;  // most misses end here
  const int s2 = line_edge_sign(a, b);
  if (s0 * s2 < 0 || s1 * s2 < 0) return LineVerdict::miss;
  return s0 != 0 && s0 == s1 && s1 == s2 ? LineVerdict::inside : LineVerdict::undecided;
}

}  // namespace raycert::detail
