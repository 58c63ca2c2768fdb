// Double-double ("double-word") arithmetic with error-free transformations.
//
// two_sum (Knuth) and two_prod (via std::fma, which is correctly rounded whether it is
// one instruction or a library call; -ffp-contract=off keeps the compiler from fusing
// anything else) are exact: a ∘ b = s + e exactly, barring overflow.
// The double-word operations follow Joldes, Muller, Popescu, "Tight and rigorous error
// bounds for basic building blocks of double-word arithmetic", ACM TOMS 44(2), 2017:
//   add  (their Algorithm 6, AccurateDWPlusDW)  relative error ≤ 3u²/(1−4u)
//   mul  (Algorithm 12, DWTimesDW3, uses FMA)   relative error ≤ 4u²
//   mulf (Algorithm 9,  DWTimesFP3)             relative error ≤ 2u²
//   div  (Algorithm 17, DWDivDW2)               relative error ≤ 15u² + 56u³
// with u = 2^-53. Bounded (below) carries a rigorous absolute error bound through
// these operations; it uses slightly larger constants than the paper's so that the
// bound arithmetic itself, done in double, stays an upper bound.
#pragma once

#include <cmath>
#include <limits>

#include "raycert/core/fp_constants.h"

namespace raycert {

struct DD {
  double hi = 0, lo = 0;
  [[nodiscard]] double value() const { return hi + lo; }
};

[[nodiscard]] inline DD two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  const double e = (a - (s - bb)) + (b - bb);
  return {s, e};
}

// Requires |a| ≥ |b| (or a = 0).
[[nodiscard]] inline DD fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

[[nodiscard]] inline DD two_prod(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

// Dekker's product by Veltkamp splitting: exact without any FMA (|a|,|b| < 2^996).
[[nodiscard]] inline DD two_prod_dekker(double a, double b) {
  constexpr double split = 134217729.0;  // 2^27 + 1
  auto halves = [](double x, double& h, double& l) {
    const double c = split * x;
    h = c - (c - x);
    l = x - h;
  };
  double ah, al, bh, bl;
  halves(a, ah, al);
  halves(b, bh, bl);
  const double p = a * b;
  const double e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
  return {p, e};
}

[[nodiscard]] inline DD dd_add(DD x, DD y) {
  DD s = two_sum(x.hi, y.hi);
  DD t = two_sum(x.lo, y.lo);
  double c = s.lo + t.hi;
  DD v = fast_two_sum(s.hi, c);
  double w = t.lo + v.lo;
  return fast_two_sum(v.hi, w);
}

[[nodiscard]] inline DD dd_neg(DD x) { return {-x.hi, -x.lo}; }
[[nodiscard]] inline DD dd_sub(DD x, DD y) { return dd_add(x, dd_neg(y)); }

[[nodiscard]] inline DD dd_mul(DD x, DD y) {
  DD c = two_prod(x.hi, y.hi);
  double tl0 = x.lo * y.lo;
  double tl1 = std::fma(x.hi, y.lo, tl0);
  double cl2 = std::fma(x.lo, y.hi, tl1);
  double cl3 = c.lo + cl2;
  return fast_two_sum(c.hi, cl3);
}

[[nodiscard]] inline DD dd_mul(DD x, double y) {
  DD c = two_prod(x.hi, y);
  double cl3 = std::fma(x.lo, y, c.lo);
  return fast_two_sum(c.hi, cl3);
}

[[nodiscard]] inline DD dd_div(DD x, DD y) {
  double th = x.hi / y.hi;
  DD r = dd_mul(y, th);
  double pih = x.hi - r.hi;
  double dl = x.lo - r.lo;
  double d = pih + dl;
  double tl = d / y.hi;
  return fast_two_sum(th, tl);
}

// √x for x > 0: one Newton step from the rounded √x.hi (x.hi − s² is exact by Sterbenz),
// relative error about u²/2 + u² from the step's rounding; we use 4u².
[[nodiscard]] inline DD dd_sqrt(DD x) {
  const double s = std::sqrt(x.hi);
  const DD s2 = two_prod(s, s);
  const double r = ((x.hi - s2.hi) - s2.lo + x.lo) / (2 * s);
  return fast_two_sum(s, r);
}

// Compensated dot product, Dot2 of Ogita, Rump, Oishi, "Accurate sum and dot product",
// SIAM J. Sci. Comput. 26(6), 2005: the result is as accurate as if computed in twice
// the working precision and then rounded,
//   |value() − Σ a_k·b_k| ≤ u·|Σ a_k·b_k| + γ_n²·Σ|a_k·b_k|   (n terms).
struct CompensatedDot {
  double p = 0, s = 0, mag = 0;
  int n = 0;
  void add(double a, double b) {
    const DD h = two_prod(a, b);
    const DD q = two_sum(p, h.hi);
    p = q.hi;
    s += q.lo + h.lo;
    mag += std::abs(h.hi);
    ++n;
  }
  void add(double a) {  // an exact term
    const DD q = two_sum(p, a);
    p = q.hi;
    s += q.lo;
    mag += std::abs(a);
    ++n;
  }
  [[nodiscard]] double value() const { return p + s; }
  // the bound above for the returned value r; mag·(1 + u) covers the rounding of |a_k·b_k|
  [[nodiscard]] double bound(double r) const {
    constexpr double u = fp::unit_roundoff;
    const double g = n * u / (1 - n * u);
    return (u * std::abs(r) * (1 + 4 * u) + g * g * mag * (1 + 4 * u)) * (1 + 8 * u);
  }
};

// A double-double value with a rigorous bound: |exact − (v.hi + v.lo)| ≤ err.
// Valid while every magnitude stays within [2^-900, 2^900] or is zero; each operation
// adds an absolute 2^-1000 that covers any underflow in the low parts. Callers keep
// inputs in the range they document and treat a non-finite result as undecided.
struct Bounded {
  DD v;
  double err = 0;

  static Bounded exact(double x) { return {{x, 0.0}, 0.0}; }
  static Bounded exact(DD x) { return {x, 0.0}; }

  // |v.hi + v.lo| ≤ |v.hi|·(1 + 2^-52)
  [[nodiscard]] double mag() const { return std::abs(v.hi) * (1.0 + 0x1p-52); }
  [[nodiscard]] bool is_exact_zero() const { return v.hi == 0 && v.lo == 0 && err == 0; }
  // Sign if decided by the bound, else 0 (also for NaN/Inf).
  [[nodiscard]] int sign() const {
    const double m = std::abs(v.hi) * (1.0 - 0x1p-52);
    if (!(m > err) || !std::isfinite(err)) return 0;
    return v.hi > 0 ? 1 : -1;
  }
};

namespace detail {
inline constexpr double u2 = 0x1p-106;
inline constexpr double eta = 0x1p-1000;
inline constexpr double up = 1.0 + 0x1p-50;  // covers the rounding of a few bound operations
}  // namespace detail

// Exact zeros stay exact, so that a ray exactly parallel to a face (n·p1 = 0 with
// axis-aligned data) is decided without the exact tier:
//  * x + 0 = x, 0·x = 0 and 0/x = 0 (x ≠ 0) exactly; a/b of exact doubles when
//    fma(a/b, b, −a) = 0 (the quotient is a double);
//  * dd_add's error is at most 3u²·|a + b| relative to the true sum (Joldes, Muller,
//    Popescu, above, Algorithm 6), so an exact zero result of exact
//    operands is the true sum;
//  * the sum of two exact doubles is exact in double-double (TwoSum), and so is the
//    product of two exact doubles (TwoProduct) unless it comes near underflow.
[[nodiscard]] inline Bounded operator+(const Bounded& a, const Bounded& b) {
  if (a.is_exact_zero()) return b;
  if (b.is_exact_zero()) return a;
  Bounded r;
  r.v = dd_add(a.v, b.v);
  if (a.err == 0 && b.err == 0 && ((r.v.hi == 0 && r.v.lo == 0) || (a.v.lo == 0 && b.v.lo == 0))) return r;
  r.err = (a.err + b.err + 4 * detail::u2 * r.mag() + detail::eta) * detail::up;
  return r;
}
[[nodiscard]] inline Bounded operator-(const Bounded& a) { return {dd_neg(a.v), a.err}; }
[[nodiscard]] inline Bounded operator-(const Bounded& a, const Bounded& b) { return a + (-b); }
[[nodiscard]] inline Bounded operator*(const Bounded& a, const Bounded& b) {
  if (a.is_exact_zero() || b.is_exact_zero()) return Bounded::exact(0.0);
  Bounded r;
  r.v = dd_mul(a.v, b.v);
  if (a.err == 0 && b.err == 0 && a.v.lo == 0 && b.v.lo == 0 && std::abs(r.v.hi) >= fp::two_product_min &&
      std::abs(r.v.hi) < fp::exact_shortcut_max)
    return r;
  r.err = (a.mag() * b.err + b.mag() * a.err + a.err * b.err + 5 * detail::u2 * r.mag() + detail::eta) *
          detail::up;
  return r;
}
[[nodiscard]] inline Bounded operator*(const Bounded& a, double b) {
  if (a.is_exact_zero() || b == 0) return Bounded::exact(0.0);
  Bounded r;
  r.v = dd_mul(a.v, b);
  if (a.err == 0 && a.v.lo == 0 && std::abs(r.v.hi) >= fp::two_product_min && std::abs(r.v.hi) < fp::exact_shortcut_max)
    return r;
  r.err = (std::abs(b) * a.err + 3 * detail::u2 * r.mag() + detail::eta) * detail::up;
  return r;
}
// |a/b − A/B| ≤ (|a|·eB + |b|·eA) / (|b|·(|b| − eB)) for |b| > eB, plus the rounding.
[[nodiscard]] inline Bounded operator/(const Bounded& a, const Bounded& b) {
  if (a.is_exact_zero() && b.sign() != 0) return Bounded::exact(0.0);  // 0/b, b ≠ 0
  if (a.err == 0 && b.err == 0 && a.v.lo == 0 && b.v.lo == 0 && b.v.hi != 0) {
    // a quotient of two exact doubles that is itself a double: q·b − a = 0 exactly
    const double q = a.v.hi / b.v.hi;
    if (std::isfinite(q) && std::abs(q) >= fp::two_product_min && std::abs(a.v.hi) >= fp::two_product_min && std::fma(q, b.v.hi, -a.v.hi) == 0)
      return Bounded::exact(q);
  }
  Bounded r;
  r.v = dd_div(a.v, b.v);
  const double bl = std::abs(b.v.hi) * (1.0 - 0x1p-52) - b.err;  // lower bound of |B|
  if (!(bl > 0)) {
    r.err = std::numeric_limits<double>::infinity();
    return r;
  }
  const double bm = std::abs(b.v.hi) * (1.0 - 0x1p-52);
  // (|a|·eb + |b|·ea)/(|b|·bl), as two quotients: the product bm·bl overflows for |b| near
  // 2^512 and above, which made the bound 0 (found by the libFuzzer planar target)
  const double prop = (a.mag() / bm) * (b.err / bl) + a.err * (b.mag() / bm) / bl;
  r.err = (prop + 16 * detail::u2 * r.mag() + detail::eta) * (1.0 + 0x1p-48);
  return r;
}

// √a when a is certainly positive: |√x − √y| = |x − y|/(√x + √y), so the bound carries
// over as err/(√lower + √upper), plus dd_sqrt's own 4u². Undecided (infinite bound) when
// a may be ≤ 0.
[[nodiscard]] inline Bounded sqrt(const Bounded& a) {
  Bounded r;
  const double lower = (a.v.hi - std::abs(a.v.lo) - a.err) * (1 - 0x1p-50);
  if (!(lower > 0) || !std::isfinite(a.err)) {
    r.err = std::numeric_limits<double>::infinity();
    return r;
  }
  r.v = dd_sqrt(a.v);
  const double prop = a.err / (std::sqrt(lower) * (1 - 0x1p-52) + std::sqrt(a.v.hi) * (1 - 0x1p-52));
  r.err = (prop + 4 * detail::u2 * r.mag() + detail::eta) * (1.0 + 0x1p-48);
  return r;
}

}  // namespace raycert
