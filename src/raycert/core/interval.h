// Closed intervals of doubles with outward rounding: rigorous enclosures, never NaN.
//
// An Interval [lo, hi] stands for the set of reals {x : lo ≤ x ≤ hi}; it is empty when
// lo > hi (or an endpoint is NaN) and its endpoints may be ±∞. Every operation f returns
// an interval holding { f(x) : x in the inputs, f defined at x } (the set-based semantics of
// IEEE 1788-2015, "Standard for Interval Arithmetic"): the parts of an input outside f's
// domain are dropped (sqrt [−1,4] = [0,2], log [−2,−1] = ∅), empty in gives empty out. By
// inclusion isotonicity (the fundamental theorem of interval arithmetic; Moore, Kearfott,
// Cloud, "Introduction to Interval Analysis", SIAM 2009) any expression evaluated in
// Interval then encloses its real range.
// A lower endpoint +∞ (or an upper −∞), as from a point that overflowed, is read as the
// largest finite double: such an interval stands for the reals beyond it that an
// overflowed computation may have meant. Results never have a NaN endpoint.
//
// Guarantees, and why they hold (the FPU stays in round-to-nearest throughout):
//  * + − × ÷ sqrt. IEEE 754 rounds these correctly (IEEE 754-2019 §5.4.1), so the
//    computed endpoint q = RN(v) is within half an ulp of the true v and its neighbour
//    towards the outside (std::nextafter) lies beyond v. Where it is cheap to know on which
//    side of v the rounding fell, the endpoint is stepped only when it fell inside: the
//    error of a sum is exact by TwoSum (Knuth, TAOCP vol. 2, §4.2.2; dd.h), and the signs of
//    the residuals a·b − q, q·b − a and q² − x come out of one std::fma exactly, since a
//    non-zero real rounds to zero only below half the smallest subnormal, and away from
//    underflow (|a·b| resp. |a|, x ≥ 2^-900) these residuals are multiples of 2^-1010 or
//    more (Muller et al., "Handbook of Floating-Point Arithmetic", 2nd ed., 2018, ch. 4).
//    Elsewhere (near underflow or overflow) the endpoint is stepped unconditionally. So
//    exact results stay exact ([1,2]·[2,2] = [2,4], sqrt [4,4] = [2,2]). Overflow rounds the
//    upper side to +∞ and the lower side to ±DBL_MAX, which still encloses.
//    × and ÷ pick endpoints by the signs of the operands (Hickey, Ju, van Emden, "Interval
//    arithmetic: from principles to implementation", J. ACM 48(5), 2001); 0·∞ counts as 0
//    (0 times any real is 0); a divisor with 0 as an endpoint gives the exact one-sided
//    result ([1,2]/[0,1] = [1,∞]), 0 in its interior gives entire(), exactly [0,0] gives
//    empty(), and [0,0] over anything else gives [0,0].
//  * sqr, pow(x, n), abs: tight; even powers and abs of an interval across 0 start at 0
//    exactly. pow(x, n) is repeated directed multiplication of |x| (monotone, all factors
//    ≥ 0); n < 0 is 1/x^|n| with the division above; n = 0 gives [1,1].
//  * exp log sin cos tan pow(x, y) come from the platform's libm, whose results are NOT
//    correctly rounded. Each endpoint is widened outward by kLibmUlps ulps. This is an
//    ASSUMPTION on the libm: the GNU C Library manual, "Errors in Math Functions", table
//    "Known Maximum Errors in Math Functions", lists at most 1–2 ulp for exp, log, sin,
//    cos, tan and pow in double on x86_64; kLibmUlps = 4 leaves a factor of two. Another
//    libm must be checked against its own documentation before these results are trusted.
//    exp is clamped to [0, ∞], sin and cos to [−1, 1]; the special values C defines exactly
//    (Annex F: exp(−∞) = 0, log(+∞) = +∞, pow(+0, y), pow(x, ±∞), ...) are limits and are
//    used as such.
//  * sin, cos: on a monotone piece the range is the hull of the endpoint values, so what
//    needs deciding is whether [lo, hi] holds an extremum (sin: ±1 at π/2 + kπ, cos: at kπ).
//    π is not a double, so the test runs in q = x·2/π, in which the extrema are integers,
//    and answers yes whenever [lo, hi] comes within kTrigMargin·max(1, |x|) (in units of
//    π/2) of one. For |x| ≤ 2^20 the computed q is off by less than 6u·max(1, |x|)
//    (u = 2^-53: the roundings of 2/π, of the product, of subtracting the margin and of
//    q − r), far below the margin, so the test errs only towards yes: a wider result.
//    |x| > 2^20, an infinite endpoint or a width ≥ 2π gives [−1, 1].
//  * tan: increasing between its poles at π/2 + kπ; an interval within the margin of a
//    pole (the same test) gives entire(), otherwise [tan lo, tan hi] widened.
//  * pow(x, y) = exp(y·log x) on the part x > 0 (x ≤ 0 dropped). x^y is monotone in x for
//    fixed y and in y for fixed x, so its infimum and supremum over the box are at the
//    corners, taken as limits at infinite or excluded (x → 0+) ends; C's pow(+0, y),
//    pow(x, ±∞) and pow(+∞, y) are exactly those limits. The corners go through libm.
//  * width() is hi − lo rounded up; mid() is a finite point of the interval where there is
//    one (0 for entire and for empty). On an empty interval contains*, certainly_* are false.
//  * pow(x, double) exists so that pow(x, 2.5) does not pick pow(x, int).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "raycert/core/dd.h"
#include "raycert/core/fp_constants.h"

namespace raycert {

// Ulps by which every libm result is widened (the assumption above).
inline constexpr int kLibmUlps = 4;
// Safety margin of the sin/cos/tan extremum and pole tests, relative to max(1, |x|), in
// units of π/2 (so at least 1e-9·max(1, |x|) in x).
inline constexpr double kTrigMargin = 1e-9;

struct Interval {
  double lo = 0, hi = 0;  // the closed set [lo, hi]; empty when lo > hi; may be infinite
  constexpr Interval() = default;
  constexpr Interval(double x) : lo(x), hi(x) {}  // NOLINT(google-explicit-constructor): a point
  constexpr Interval(double l, double h) : lo(l), hi(h) {}
  static constexpr Interval empty() {
    return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  }
  static constexpr Interval entire() {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
  [[nodiscard]] bool is_empty() const { return !(lo <= hi); }
  [[nodiscard]] double width() const;  // hi − lo rounded up; 0 for empty
  [[nodiscard]] double mid() const;    // a double inside, finite where there is one
  [[nodiscard]] bool contains(double x) const { return lo <= x && x <= hi; }
  [[nodiscard]] bool contains_zero() const { return contains(0.0); }
  [[nodiscard]] bool certainly_positive() const { return !is_empty() && lo > 0; }
  [[nodiscard]] bool certainly_negative() const { return !is_empty() && hi < 0; }
};

namespace interval_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMax = std::numeric_limits<double>::max();
// Above it a residual's sign is exact (header comment); below TwoSum's range, no overflow.
inline constexpr double kResidualMin = fp::pow2(-900);
inline constexpr double kTwoSumMax = fp::pow2(1021);
inline constexpr double kTrigMax = fp::pow2(20);
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;  // RN(2/π)
inline constexpr double kTwoPi = 0x1.921fb54442d18p+2;      // RN(2π), below 2π

[[nodiscard]] inline double next_down(double x) { return std::nextafter(x, -kInf); }
[[nodiscard]] inline double next_up(double x) { return std::nextafter(x, kInf); }

// The reals of a non-empty x: lo = +∞ and hi = −∞ become ±DBL_MAX (see header).
[[nodiscard]] inline Interval tame(Interval x) {
  if (x.lo == kInf) x.lo = kMax;
  if (x.hi == -kInf) x.hi = -kMax;
  return x;
}

// Directed sums. A lower endpoint is never +∞ and an upper never −∞ here, so ∞ − ∞
// cannot arise; an infinite sum of finite terms is an overflow.
[[nodiscard]] inline double add_down(double a, double b) {
  const double s = a + b;
  if (std::isinf(s)) return (s > 0 && std::isfinite(a) && std::isfinite(b)) ? kMax : s;
  if (!(std::abs(a) < kTwoSumMax && std::abs(b) < kTwoSumMax)) return next_down(s);
  return two_sum(a, b).lo < 0 ? next_down(s) : s;
}
[[nodiscard]] inline double add_up(double a, double b) {
  const double s = a + b;
  if (std::isinf(s)) return (s < 0 && std::isfinite(a) && std::isfinite(b)) ? -kMax : s;
  if (!(std::abs(a) < kTwoSumMax && std::abs(b) < kTwoSumMax)) return next_up(s);
  return two_sum(a, b).lo > 0 ? next_up(s) : s;
}

// Directed products of endpoints; 0·∞ = 0.
[[nodiscard]] inline double mul_down(double a, double b) {
  if (a == 0 || b == 0) return 0.0;
  const double p = a * b;
  if (std::isinf(p)) return (p > 0 && std::isfinite(a) && std::isfinite(b)) ? kMax : p;
  if (std::abs(p) < kResidualMin) return next_down(p);
  return std::fma(a, b, -p) < 0 ? next_down(p) : p;  // a·b < p: p rounded up
}
[[nodiscard]] inline double mul_up(double a, double b) {
  if (a == 0 || b == 0) return 0.0;
  const double p = a * b;
  if (std::isinf(p)) return (p < 0 && std::isfinite(a) && std::isfinite(b)) ? -kMax : p;
  if (std::abs(p) < kResidualMin) return next_up(p);
  return std::fma(a, b, -p) > 0 ? next_up(p) : p;
}

// Directed quotients, b ≠ 0; x/∞ = 0 (a limit), ∞/∞ (never asked for) the widest.
// q > a/b exactly when q·b − a has the sign of b.
[[nodiscard]] inline double div_down(double a, double b) {
  if (std::isinf(b)) return std::isinf(a) ? -kInf : 0.0;
  if (a == 0) return 0.0;
  const double q = a / b;
  if (std::isinf(q)) return (q > 0 && std::isfinite(a)) ? kMax : q;
  if (std::abs(a) < kResidualMin) return next_down(q);
  const double r = std::fma(q, b, -a);
  return (r != 0 && (r > 0) == (b > 0)) ? next_down(q) : q;
}
[[nodiscard]] inline double div_up(double a, double b) {
  if (std::isinf(b)) return std::isinf(a) ? kInf : 0.0;
  if (a == 0) return 0.0;
  const double q = a / b;
  if (std::isinf(q)) return (q < 0 && std::isfinite(a)) ? -kMax : q;
  if (std::abs(a) < kResidualMin) return next_up(q);
  const double r = std::fma(q, b, -a);
  return (r != 0 && (r > 0) != (b > 0)) ? next_up(q) : q;
}

// Directed square roots, x ≥ 0; s > √x exactly when s² − x > 0.
[[nodiscard]] inline double sqrt_down(double x) {
  const double s = std::sqrt(x);
  if (x == 0 || std::isinf(x)) return s;
  if (x < kResidualMin) return std::max(0.0, next_down(s));
  return std::fma(s, s, -x) > 0 ? next_down(s) : s;
}
[[nodiscard]] inline double sqrt_up(double x) {
  const double s = std::sqrt(x);
  if (x == 0 || std::isinf(x)) return s;
  if (x < kResidualMin) return next_up(s);
  return std::fma(s, s, -x) < 0 ? next_up(s) : s;
}

// t^n, t ≥ 0, n ≥ 1, by squaring with every product rounded the same way: all factors
// stay ≥ 0, where rounded products are monotone, so the bound holds.
[[nodiscard]] inline double pow_down(double t, unsigned n) {
  double r = 0, b = t;
  bool have = false;
  for (;;) {
    if (n & 1u) {
      r = have ? std::max(0.0, mul_down(r, b)) : b;  // kept ≥ 0 (an underflow steps below 0)
      have = true;
    }
    n >>= 1;
    if (n == 0) break;
    b = std::max(0.0, mul_down(b, b));
  }
  return r;
}
[[nodiscard]] inline double pow_up(double t, unsigned n) {
  double r = 0, b = t;
  bool have = false;
  for (;;) {
    if (n & 1u) {
      r = have ? mul_up(r, b) : b;
      have = true;
    }
    n >>= 1;
    if (n == 0) break;
    b = mul_up(b, b);
  }
  return r;
}

// A libm value widened by kLibmUlps (+∞ on the lower side, an overflow, becomes finite).
[[nodiscard]] inline double libm_down(double v) {
  for (int i = 0; i < kLibmUlps; ++i) v = next_down(v);
  return v;
}
[[nodiscard]] inline double libm_up(double v) {
  for (int i = 0; i < kLibmUlps; ++i) v = next_up(v);
  return v;
}

// Does [a, b] (|a|, |b| ≤ 2^20) come within the margin of some x = n·π/2 with
// n ≡ r (mod p)? In q = x·2/π: the least such n at or above the lowered q(a), against
// the raised q(b). Only q(a), q(b) and qa − r round (n, the division by p = 2 or 4 and
// ceil are exact), each by far less than the margin (header comment).
[[nodiscard]] inline bool near_quarter_multiple(double a, double b, double r, double p) {
  const double qa = a * kTwoOverPi - kTrigMargin * std::max(1.0, std::abs(a));
  const double qb = b * kTwoOverPi + kTrigMargin * std::max(1.0, std::abs(b));
  const double n = r + p * std::ceil((qa - r) / p);
  return n <= qb;
}

// sin (maxima at n ≡ 1, minima at n ≡ 3 mod 4) and cos (0 and 2).
template <class F>
[[nodiscard]] inline Interval sin_cos(Interval x, double rmax, double rmin, F f) {
  if (x.is_empty()) return Interval::empty();
  if (!(std::abs(x.lo) <= kTrigMax && std::abs(x.hi) <= kTrigMax) || x.hi - x.lo >= kTwoPi) return {-1.0, 1.0};
  const double fa = f(x.lo), fb = f(x.hi);
  double lo = std::min(libm_down(fa), libm_down(fb)), hi = std::max(libm_up(fa), libm_up(fb));
  if (near_quarter_multiple(x.lo, x.hi, rmax, 4)) hi = 1;
  if (near_quarter_multiple(x.lo, x.hi, rmin, 4)) lo = -1;
  return {std::max(lo, -1.0), std::min(hi, 1.0)};
}

}  // namespace interval_detail

inline double Interval::width() const {
  if (is_empty()) return 0;
  const Interval t = interval_detail::tame(*this);
  return interval_detail::add_up(t.hi, -t.lo);
}

inline double Interval::mid() const {
  using interval_detail::kInf;
  using interval_detail::kMax;
  if (is_empty()) return 0;
  if (lo == -kInf && hi == kInf) return 0;
  if (hi == kInf) return lo < 0 ? 0.0 : std::min(kMax, std::max(1.0, 2 * lo));  // ≥ lo
  if (lo == -kInf) return -Interval(-hi, kInf).mid();
  const double s = lo + hi;
  const double m = std::isfinite(s) ? 0.5 * s : 0.5 * lo + 0.5 * hi;
  return std::clamp(m, lo, hi);
}

[[nodiscard]] inline Interval operator-(Interval a) {
  if (a.is_empty()) return Interval::empty();
  return {-a.hi, -a.lo};
}

[[nodiscard]] inline Interval operator+(Interval a, Interval b) {
  using namespace interval_detail;
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  a = tame(a), b = tame(b);
  return {add_down(a.lo, b.lo), add_up(a.hi, b.hi)};
}

[[nodiscard]] inline Interval operator-(Interval a, Interval b) {
  using namespace interval_detail;
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  a = tame(a), b = tame(b);
  return {add_down(a.lo, -b.hi), add_up(a.hi, -b.lo)};
}

[[nodiscard]] inline Interval operator*(Interval a, Interval b) {
  using namespace interval_detail;
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  if ((a.lo == 0 && a.hi == 0) || (b.lo == 0 && b.hi == 0)) return {0.0, 0.0};
  a = tame(a), b = tame(b);
  // by sign: a ≥ 0, a ≤ 0 or across 0, the same for b
  if (a.lo >= 0) {
    if (b.lo >= 0) return {mul_down(a.lo, b.lo), mul_up(a.hi, b.hi)};
    if (b.hi <= 0) return {mul_down(a.hi, b.lo), mul_up(a.lo, b.hi)};
    return {mul_down(a.hi, b.lo), mul_up(a.hi, b.hi)};
  }
  if (a.hi <= 0) {
    if (b.lo >= 0) return {mul_down(a.lo, b.hi), mul_up(a.hi, b.lo)};
    if (b.hi <= 0) return {mul_down(a.hi, b.hi), mul_up(a.lo, b.lo)};
    return {mul_down(a.lo, b.hi), mul_up(a.lo, b.lo)};
  }
  if (b.lo >= 0) return {mul_down(a.lo, b.hi), mul_up(a.hi, b.hi)};
  if (b.hi <= 0) return {mul_down(a.hi, b.lo), mul_up(a.lo, b.lo)};
  return {std::min(mul_down(a.lo, b.hi), mul_down(a.hi, b.lo)), std::max(mul_up(a.lo, b.lo), mul_up(a.hi, b.hi))};
}

[[nodiscard]] inline Interval operator/(Interval a, Interval b) {
  using namespace interval_detail;
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  if (b.lo == 0 && b.hi == 0) return Interval::empty();  // x/0 is defined nowhere
  if (a.lo == 0 && a.hi == 0) return {0.0, 0.0};
  a = tame(a), b = tame(b);
  if (b.lo > 0) {
    if (a.lo >= 0) return {div_down(a.lo, b.hi), div_up(a.hi, b.lo)};
    if (a.hi <= 0) return {div_down(a.lo, b.lo), div_up(a.hi, b.hi)};
    return {div_down(a.lo, b.lo), div_up(a.hi, b.lo)};
  }
  if (b.hi < 0) {
    if (a.lo >= 0) return {div_down(a.hi, b.hi), div_up(a.lo, b.lo)};
    if (a.hi <= 0) return {div_down(a.hi, b.lo), div_up(a.lo, b.hi)};
    return {div_down(a.hi, b.hi), div_up(a.lo, b.hi)};
  }
  // 0 ∈ b: one-sided when 0 is an endpoint of b and a keeps one sign, else everything
  if (b.lo == 0) {  // y ∈ (0, b.hi]
    if (a.lo >= 0) return {div_down(a.lo, b.hi), kInf};
    if (a.hi <= 0) return {-kInf, div_up(a.hi, b.hi)};
  } else if (b.hi == 0) {  // y ∈ [b.lo, 0)
    if (a.lo >= 0) return {-kInf, div_up(a.lo, b.lo)};
    if (a.hi <= 0) return {div_down(a.hi, b.lo), kInf};
  }
  return Interval::entire();
}

inline Interval& operator+=(Interval& a, Interval b) { return a = a + b; }
inline Interval& operator-=(Interval& a, Interval b) { return a = a - b; }
inline Interval& operator*=(Interval& a, Interval b) { return a = a * b; }
inline Interval& operator/=(Interval& a, Interval b) { return a = a / b; }

[[nodiscard]] inline Interval hull(Interval a, Interval b) {
  if (a.is_empty()) return b.is_empty() ? Interval::empty() : b;
  if (b.is_empty()) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

[[nodiscard]] inline Interval intersect(Interval a, Interval b) {
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  const Interval r{std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
  return r.is_empty() ? Interval::empty() : r;
}

[[nodiscard]] inline Interval abs(Interval x) {
  if (x.is_empty()) return Interval::empty();
  if (x.lo >= 0) return x;
  if (x.hi <= 0) return -x;
  return {0.0, std::max(-x.lo, x.hi)};
}

[[nodiscard]] inline Interval sqr(Interval x) {
  using namespace interval_detail;
  if (x.is_empty()) return Interval::empty();
  const Interval a = abs(tame(x));
  return {std::max(0.0, mul_down(a.lo, a.lo)), mul_up(a.hi, a.hi)};
}

[[nodiscard]] inline Interval pow(Interval x, int n) {
  using namespace interval_detail;
  if (x.is_empty()) return Interval::empty();
  if (n == 0) return {1.0, 1.0};
  const unsigned m = n < 0 ? 0u - static_cast<unsigned>(n) : static_cast<unsigned>(n);
  x = tame(x);
  Interval r;
  if (m % 2 == 0) {
    const Interval a = abs(x);
    r = {pow_down(a.lo, m), pow_up(a.hi, m)};
  } else {  // increasing; x^m = −|x|^m for x < 0
    r = {x.lo >= 0 ? pow_down(x.lo, m) : -pow_up(-x.lo, m), x.hi >= 0 ? pow_up(x.hi, m) : -pow_down(-x.hi, m)};
  }
  return n < 0 ? Interval(1.0) / r : r;
}

[[nodiscard]] inline Interval sqrt(Interval x) {
  using namespace interval_detail;
  if (x.is_empty() || x.hi < 0) return Interval::empty();
  x = tame(x);
  return {x.lo <= 0 ? 0.0 : sqrt_down(x.lo), x.hi <= 0 ? 0.0 : sqrt_up(x.hi)};
}

[[nodiscard]] inline Interval exp(Interval x) {
  using namespace interval_detail;
  if (x.is_empty()) return Interval::empty();
  x = tame(x);
  return {std::max(0.0, libm_down(std::exp(x.lo))), libm_up(std::exp(x.hi))};
}

[[nodiscard]] inline Interval log(Interval x) {
  using namespace interval_detail;
  if (x.is_empty() || x.hi <= 0) return Interval::empty();
  x = tame(x);
  return {x.lo <= 0 ? -kInf : libm_down(std::log(x.lo)), libm_up(std::log(x.hi))};
}

[[nodiscard]] inline Interval sin(Interval x) {
  return interval_detail::sin_cos(x, 1, 3, [](double v) { return std::sin(v); });
}

[[nodiscard]] inline Interval cos(Interval x) {
  return interval_detail::sin_cos(x, 0, 2, [](double v) { return std::cos(v); });
}

[[nodiscard]] inline Interval tan(Interval x) {
  using namespace interval_detail;
  if (x.is_empty()) return Interval::empty();
  // Narrower than π/2 (1.5 < π/2): a pole p inside (lo, hi) puts lo in (p − π/2, p) and hi
  // in (p, p + π/2), so tan(lo) > 0 > tan(hi); with no pole tan is increasing, tan(lo) ≤
  // tan(hi). The libm's signs are right (its error is relative), so the test decides
  // without the margin below, which would make every interval within it of a pole entire.
  if (std::abs(x.lo) <= kTrigMax && std::abs(x.hi) <= kTrigMax && x.hi - x.lo < 1.5) {
    const double a = std::tan(x.lo), b = std::tan(x.hi);
    if (a <= b) return {libm_down(a), libm_up(b)};
    return Interval::entire();  // a pole between (or libm noise on a tiny interval: entire is safe)
  }
  if (!(std::abs(x.lo) <= kTrigMax && std::abs(x.hi) <= kTrigMax) || near_quarter_multiple(x.lo, x.hi, 1, 2))
    return Interval::entire();  // a pole (π/2 + kπ) inside or within the margin
  return {libm_down(std::tan(x.lo)), libm_up(std::tan(x.hi))};
}

// x^y on x > 0: the hull of the four corners (limits at 0+ and ±∞, see header).
[[nodiscard]] inline Interval pow(Interval x, Interval y) {
  using namespace interval_detail;
  if (x.is_empty() || y.is_empty() || x.hi <= 0) return Interval::empty();
  x = tame(x), y = tame(y);
  const double xl = x.lo > 0 ? x.lo : +0.0;  // +0: pow(−0, y) has the sign of odd y
  const double c0 = std::pow(xl, y.lo), c1 = std::pow(xl, y.hi), c2 = std::pow(x.hi, y.lo),
               c3 = std::pow(x.hi, y.hi);
  const double lo = std::min(std::min(c0, c1), std::min(c2, c3)), hi = std::max(std::max(c0, c1), std::max(c2, c3));
  return {std::max(0.0, libm_down(lo)), libm_up(hi)};
}

// pow(x, 2.5) would otherwise convert 2.5 to int (a standard conversion beats Interval's).
[[nodiscard]] inline Interval pow(Interval x, double y) { return pow(x, Interval(y)); }

}  // namespace raycert
