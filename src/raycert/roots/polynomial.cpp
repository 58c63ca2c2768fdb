#include "raycert/roots/polynomial.h"

#include <bit>
#include <climits>
#include <cstdint>
#include <tuple>
#include <utility>

#include "raycert/core/dd.h"
#include "raycert/core/fp_constants.h"
#include "raycert/core/ulp.h"
#include "raycert/roots/cubic.h"
#include "raycert/roots/quadratic.h"
#include "raycert/roots/quartic.h"

namespace raycert::roots {
namespace {
constexpr double u = fp::unit_roundoff;
// Covers the rounding of the few operations that compute one bound: each multiplies by at
// most (1 + u), and (1 + u)^16 < 1 + 2^-48.
constexpr double up = 1 + 0x1p-48;
constexpr double gamma(int n) { return n * u / (1 - n * u); }
// Absolute error a Horner step can suffer from underflow: a few roundings of at most
// 2^-1075 each (3 with FMA, up to 8 in Dekker's product), below 2^-1068 (header).
constexpr double ufl_unit = 0x1p-1068;
// Iteration budget of one refinement (each iteration is one certified evaluation). Only the
// tightness depends on it: the bracket stays valid when it runs out.
constexpr int refine_budget = 400;

double from_ordinal(std::int64_t o) {
  return o >= 0 ? std::bit_cast<double>(std::uint64_t(o)) : -std::bit_cast<double>(std::uint64_t(-o));
}

// A point strictly between x0 < x1 when one exists: the midpoint of their ordinals, so that
// a bracket spanning many binades is halved in the exponent (≤ 64 steps from any bracket).
double split_ordinal(double x0, double x1) {
  const std::int64_t o0 = ordinal(x0), o1 = ordinal(x1);
  // halves first: o1 − o0 overflows for brackets across 0 spanning large magnitudes
  std::int64_t m = (o0 >> 1) + (o1 >> 1) + (o0 & o1 & 1);
  if (m <= o0) m = o0 + 1;
  if (m >= o1) m = o1 - 1;
  return from_ordinal(m);
}

// The bisection point: 0 for a bracket across 0; the arithmetic midpoint, or on every
// other step the ordinal one when the ends differ by more than 2^8 in magnitude (a root far
// smaller than the bracket is then found in the exponent, not in 1000 halvings).
double split(double x0, double x1, int step) {
  if (x0 < 0 && x1 > 0) return 0.0;
  const double a = std::abs(x0), b = std::abs(x1);
  if ((step & 1) && std::min(a, b) * 0x1p8 < std::max(a, b)) return split_ordinal(x0, x1);
  const double m = x0 / 2 + x1 / 2;
  return (m > x0 && m < x1) ? m : split_ordinal(x0, x1);
}

// The neighbouring double above (dir > 0) or below, for finite x (std::nextafter is a
// library call); beyond the largest finite, infinity.
double next_double(double x, int dir) {
  if (!std::isfinite(x)) return std::nextafter(x, dir > 0 ? INFINITY : -INFINITY);
  return from_ordinal(ordinal(x) + (dir > 0 ? 1 : -1));
}

// x0 ≤ x1: no double strictly between (the difference of ordinals as unsigned: no overflow)
bool adjacent(double x0, double x1) { return std::uint64_t(ordinal(x1)) - std::uint64_t(ordinal(x0)) <= 1; }

double ulp_of(double x) { return std::max(std::abs(next_double(x, 1) - x), 0x1p-1074); }

struct Site {
  double lo, hi, t;
  int m;     // roots of p' it may hold (0 for the end points)
  int s;     // certified sign of p over it, 0 undecided
  int item;  // the one crit item it is, unclipped (−1: an end point, merged or clipped)
};

// Tuning that affects the speed only (every bracket is certified by signs whatever they are):
// a critical point's bracket is wide enough at this relative width (isolate narrows it when
// the sign of p over it is undecided); the first bracket tried around a critical point's
// start, start·(1 ± coarse_probe); around a root's start in the short way, start·(1 ±
// short_probe), then 256 times wider, up to halfway to the next start.
constexpr double coarse_width = 0x1p-24;
constexpr double coarse_probe = 0x1p-30;
constexpr double short_probe = 0x1p-45;
constexpr double short_probe_growth = 256;
// Absolute floor of those probes (a start at 0): far below any scale that matters.
constexpr double probe_floor = 0x1p-1000;
bool coarse_enough(double x0, double x1) { return x1 - x0 <= coarse_width * std::max(std::abs(x0), std::abs(x1)); }

struct Refiner {
  const Poly& p;
  int budget = refine_budget;
  bool coarse = false;

  // The one root in [x0, x1] (sign s0 at x0, −s0 at x1, exactly one root inside).
  RootItem refine(double x0, double x1, int s0, double hint) {
    RootItem r;
    double best = NAN, bestv = INFINITY;
    double v0 = NAN, v1 = NAN;  // |p| at x0, x1 once evaluated there
    bool acc0 = false, acc1 = false;  // … by the compensated scheme
    double x = (hint > x0 && hint < x1) ? hint : split(x0, x1, 0);
    if (coarse && x == hint) {
      // a bracket hint·(1 ± 2^-30) from the start, usually decided by plain Horner
      const double d = std::max(std::abs(hint) * coarse_probe, probe_floor), y0 = hint - d, y1 = hint + d;
      if (y0 > x0 && y1 < x1) {
        budget -= 2;
        const int a = evaluate(p, y0).sign(), b = evaluate(p, y1).sign();
        if (a == s0) x0 = y0;
        else if (a == -s0) x1 = y0;
        if (b == -s0 && y1 < x1) x1 = y1;
        else if (b == s0 && y1 > x0) x0 = y1;
        if (!(x > x0 && x < x1)) x = split(x0, x1, 0);
      }
    }
    double dx = x1 - x0, dxold = dx;  // the last two step lengths (safeguarded Newton,
    int nsplit = 0;                    // Numerical Recipes' rtsafe)
    while (budget > 0 && !adjacent(x0, x1) && !(coarse && coarse_enough(x0, x1))) {
      if (!(x > x0 && x < x1)) x = split(x0, x1, nsplit++);
      --budget;
      const PolyEval ev = evaluate(p, x);
      const int s = ev.sign();
      if (s == 0) {
        best = x;
        // the compensated residual gives a better estimate than x itself when the step is real
        if (ev.dv != 0 && std::isfinite(ev.dv)) {
          const double xn = x - ev.v / ev.dv;
          if (xn > x0 && xn < x1) best = xn;
        }
        endgame(x, ev, x0, x1, s0);
        v0 = v1 = NAN;
        break;
      }
      if (std::abs(ev.v) < bestv) {
        bestv = std::abs(ev.v);
        best = x;
      }
      if (s == s0) {
        x0 = x;
        v0 = std::abs(ev.v);
        acc0 = ev.compensated;
      } else {
        x1 = x;
        v1 = std::abs(ev.v);
        acc1 = ev.compensated;
      }
      // Newton from x with the (compensated near the root) residual; within an ulp of the
      // root, the neighbour towards it; bisection when Newton leaves the bracket or its
      // step is not below half the one before last
      double xn = (ev.dv != 0) ? x - ev.v / ev.dv : NAN;
      if (std::abs(xn - x) <= ulp_of(x)) xn = next_double(x, s == s0 ? 1 : -1);
      else if (!(xn > x0 && xn < x1) || !(2 * std::abs(xn - x) <= dxold)) xn = split(x0, x1, nsplit++);
      dxold = dx;
      dx = std::abs(xn - x);
      x = xn;
    }
    r.lo = x0;
    r.hi = x1;
    r.t = (best >= x0 && best <= x1) ? best : split(x0, x1, 0);
    if (adjacent(x0, x1)) {
      // both ends certified, the root between two neighbours: the one with the smaller residual
      // (the compensated values: the plain ones may be too coarse to compare)
      if (std::isnan(v0) || !acc0) v0 = std::abs(evaluate_accurate(p, x0).v);
      if (std::isnan(v1) || !acc1) v1 = std::abs(evaluate_accurate(p, x1).v);
      r.t = v0 <= v1 ? x0 : x1;
    }
    r.mult = 1;
    r.cluster = false;
    r.coarse = coarse && !adjacent(x0, x1);
    return r;
  }

  // x undecided inside (x0, x1): certified points on each side, at doubling distances.
  void endgame(double x, const PolyEval& ev, double& x0, double& x1, int s0) {
    double d0 = ulp_of(x);
    if (ev.dv != 0 && std::isfinite(ev.dv)) d0 = std::max(d0, (std::abs(ev.v) + ev.b) / std::abs(ev.dv));
    for (double dl = d0; budget > 0; dl *= 2) {
      const double y = x - dl;
      if (!(y > x0)) break;
      --budget;
      const int s = evaluate(p, y).sign();
      if (s == s0) {
        x0 = y;
        break;
      }
      if (s == -s0) {  // the root is left of y after all
        x1 = y;
        const RootItem in = refine(x0, x1, s0, NAN);
        x0 = in.lo;
        x1 = in.hi;
        return;
      }
    }
    for (double dr = d0; budget > 0; dr *= 2) {
      const double y = x + dr;
      if (!(y < x1)) break;
      --budget;
      const int s = evaluate(p, y).sign();
      if (s == -s0) {
        x1 = y;
        break;
      }
      if (s == s0) {  // the root is right of y
        x0 = y;
        const RootItem in = refine(x0, x1, s0, NAN);
        x0 = in.lo;
        x1 = in.hi;
        return;
      }
    }
  }
};

// From `from` towards `stop` (dir = ±1) at doubling distances, the first point with a
// certified sign; `stop` itself (whose sign is known, maybe 0) when none is found before.
std::pair<double, int> search(const Poly& p, double from, double stop, int dir, int stop_sign, double width) {
  double d = std::max(width, ulp_of(from));
  for (;;) {
    const double y = from + dir * d;
    if (!std::isfinite(y) || (dir < 0 ? y <= stop : y >= stop)) return {stop, stop_sign};
    const int s = evaluate(p, y).sign();
    if (s != 0) return {y, s};
    d *= 2;
  }
}

double hint_in(const double* h, int nh, double a, double b) {
  for (int k = 0; k < nh; ++k)
    if (h[k] > a && h[k] < b) return h[k];
  return NAN;
}

}  // namespace

namespace {
// Per degree d: γ_{2d}²/(1 − γ_{2d}), γ_{2d}/(1 − γ_{2d}) and 1/(1 − γ_{2d}), rounded up (1/(1 − g) ≤ 1 + 2g for
// g ≤ ½), so that evaluate multiplies instead of dividing.
// For the plain scheme, one Horner sum P = Σ c_i·|x|^i with c_i = |a_i| + ke·e_i + κ carries
// all three terms: gp·P ≥ γ_{2d}·p̃ + Σ e_i|x|^i + 2^-1068·Σ max(1,|x|)^i when gp ≥ γ_{2d}
// (with the rounding of c_i and of P: 1/(1 − γ_{2d+3}) ≤ 1 + 2γ_{2d+3}), gp·ke ≥ 1 and
// gp·κ ≥ (d + 1)·2^-1068 (Σ max(1,|x|)^i ≤ (d + 1)·max(1,|x|^d) ≤ (d + 1)·Σ|x|^i).
// The compensated scheme likewise with g2p ≥ γ_{2d}²·(1 + 2u)·(1 + 2γ_{2d+3}), g2p·ke2 ≥ 1 + 2γ_{2d}
// and g2p·κ2 ≥ (d + 1)·2^-1068.
struct EvalConstants {
  double gp[max_degree + 1], ke[max_degree + 1], kappa[max_degree + 1];
  double g2p[max_degree + 1], ke2[max_degree + 1], kappa2[max_degree + 1];
  constexpr EvalConstants() : gp(), ke(), kappa(), g2p(), ke2(), kappa2() {
    for (int d = 1; d <= max_degree; ++d) {
      const double g = gamma(2 * d), g3 = 1 + 2 * gamma(2 * d + 3);
      gp[d] = g * g3 * (1 + 4 * u);
      ke[d] = (1 + 4 * u) / gp[d];
      kappa[d] = (d + 1) * ufl_unit * (1 + 4 * u) / gp[d];
      g2p[d] = g * g * (1 + 2 * u) * g3 * (1 + 4 * u);
      ke2[d] = (1 + 2 * g) * (1 + 4 * u) / g2p[d];
      kappa2[d] = (d + 1) * ufl_unit * (1 + 4 * u) / g2p[d];
    }
  }
};
constexpr EvalConstants eval_constants;
}  // namespace

namespace {
// TwoProduct: by FMA where it is one instruction, else Dekker's splitting (a library call per
// std::fma costs more than the 17 flops). Both exact barring overflow and underflow (Dekker
// needs |a|, |b| < 2^996: beyond, the result is not finite and the bound infinite). On
// x86-64 built without -march=…fma (RAYCERT_NATIVE_FMA off), a second copy of the scheme is
// compiled for FMA and chosen at run time when the processor has it: the same exact
// products, faster.
struct FmaProduct {
  static DD mul(double a, double b) { return two_prod(a, b); }
};
struct DekkerProduct {
  static DD mul(double a, double b) { return two_prod_dekker(a, b); }
};

// The compensated Horner scheme with its bound (header).
template <class Product>
inline PolyEval compensated_horner(const Poly& p, double x) {
  const int d = p.d;
  PolyEval r;
  r.compensated = true;
  if (d == 0) {  // a constant: exact, but for its bound
    r.v = p.a[0];
    r.b = std::isfinite(r.v) ? (p.e[0] + ufl_unit) * up : INFINITY;
    return r;
  }
  const double ax = std::abs(x), ke = eval_constants.ke2[d], kappa = eval_constants.kappa2[d];
  double s = p.a[d], c = 0, P = std::abs(p.a[d]) + ke * p.e[d] + kappa, ds = 0;
  for (int i = d - 1; i >= 0; --i) {
    ds = ds * x + s;
    const DD pr = Product::mul(s, x);
    const DD sm = two_sum(pr.hi, p.a[i]);
    s = sm.hi;
    c = c * x + (pr.lo + sm.lo);
    P = P * ax + (std::abs(p.a[i]) + ke * p.e[i] + kappa);
  }
  r.v = s + c;
  r.dv = ds;
  // Graillat–Langlois–Louvet (header): |ĉ − p(x)| ≤ (u|ĉ| + γ_{2d}² p̃)/(1 − u), plus the
  // coefficient errors and underflow, the last three in one bounding sum (EvalConstants);
  // 1/(1 − u) ≤ 1 + 2u
  r.b = (u * (1 + 2 * u) * std::abs(r.v) + eval_constants.g2p[d] * P) * up;
  if (!std::isfinite(r.v) || !std::isfinite(x)) r.b = INFINITY;
  return r;
}

#if defined(__FMA__)
PolyEval evaluate_compensated(const Poly& p, double x) { return compensated_horner<FmaProduct>(p, x); }
#elif defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("fma"))) PolyEval compensated_fma(const Poly& p, double x) {
  return compensated_horner<FmaProduct>(p, x);
}
PolyEval evaluate_compensated(const Poly& p, double x) {
  static const bool has_fma = __builtin_cpu_supports("fma");
  return has_fma ? compensated_fma(p, x) : compensated_horner<DekkerProduct>(p, x);
}
#else
PolyEval evaluate_compensated(const Poly& p, double x) { return compensated_horner<DekkerProduct>(p, x); }
#endif
}  // namespace

PolyEval evaluate(const Poly& p, double x) {
  // First plain Horner with Higham's bound |fl(p(x)) − p(x)| ≤ γ_{2d}·p̃(|x|) (Accuracy and
  // Stability of Numerical Algorithms, 2nd ed., §5.1), plus the coefficient errors and
  // underflow as above, all in one bounding sum (EvalConstants): it decides the sign away
  // from the roots at a fraction of the cost.
  const int d = p.d;
  if (d == 0) {
    const double b = (p.e[0] + ufl_unit) * up;
    if (std::abs(p.a[0]) > b && std::isfinite(p.a[0])) return {p.a[0], b, 0.0};
    return evaluate_compensated(p, x);
  }
  const double ax = std::abs(x), ke = eval_constants.ke[d], kappa = eval_constants.kappa[d];
  double s = p.a[d], P = std::abs(p.a[d]) + ke * p.e[d] + kappa, ds = 0;
  for (int i = d - 1; i >= 0; --i) {
    ds = ds * x + s;
    s = s * x + p.a[i];
    P = P * ax + (std::abs(p.a[i]) + ke * p.e[i] + kappa);
  }
  const double b = eval_constants.gp[d] * P * up;
  if (std::abs(s) > b && std::isfinite(s) && std::isfinite(b)) return {s, b, ds};
  return evaluate_compensated(p, x);
}

PolyEval evaluate_accurate(const Poly& p, double x) { return evaluate_compensated(p, x); }

int sign_over(const Poly& p, double lo, double hi) {
  if (!(lo <= hi)) return 0;
  if (lo == hi) return evaluate(p, lo).sign();
  const double c = lo / 2 + hi / 2;
  const double w = next_double(std::max(c - lo, hi - c), 1);  // ≥ the true half width
  const PolyEval ev = evaluate(p, c);
  const double ac = std::abs(c), R = next_double(ac + w, 1), mR = std::max(1.0, R);
  // one pass of Horner on non-negative terms: at |c|, Σ i|a_i||c|^(i−1) (a1) and
  // Σ i e_i |c|^(i−1) (e1); at R, Σ i(i−1)(|a_i| + e_i) R^(i−2) / 2 (h2); Σ_i max(1, R)^i (q)
  double a0 = 0, a1 = 0, e0 = 0, e1 = 0, h0 = 0, h1 = 0, h2 = 0, q = 0;
  for (int i = p.d; i >= 0; --i) {
    a1 = a1 * ac + a0;
    a0 = a0 * ac + std::abs(p.a[i]);
    e1 = e1 * ac + e0;
    e0 = e0 * ac + p.e[i];
    h2 = h2 * R + h1;
    h1 = h1 * R + h0;
    h0 = h0 * R + std::abs(p.a[i]) + p.e[i];
    q = q * mR + 1;
  }
  // Horner on non-negative terms: relative error ≤ γ_{3d+2}, 1/(1 − γ) ≤ 1 + 2γ
  const double g = gamma(3 * p.d + 2), cg = (1 + 2 * g) * up;
  // |p'(c)| ≤ |computed| + γ_{3d+2}·a1 + e1 (+ underflow, d·q·2^-1072); max|p''| ≤ 2·h2
  const double dmax = (std::abs(ev.dv) + (g * a1 + e1 + p.d * q * ufl_unit) * cg) * up;
  const double var = (dmax * w + h2 * cg * w * w) * up;  // |p'(c)|·w + ½·max|p''|·w²
  const double m = std::abs(ev.v);
  if (!std::isfinite(var) || !std::isfinite(ev.b) || !(m > (ev.b + var) * up)) return 0;
  return ev.v > 0 ? 1 : -1;
}

Poly derivative(const Poly& p) {
  Poly q;
  q.d = std::max(p.d - 1, 0);
  if (p.d == 0) return q;
  for (int i = 0; i < p.d; ++i) {
    const double k = i + 1;
    q.a[i] = k * p.a[i + 1];
    // k·a rounded: u·|k·a|, exact when k is a power of two (barring underflow, 2^-1074)
    const bool pow2 = ((i + 1) & i) == 0;
    q.e[i] = (k * p.e[i + 1] + (pow2 ? 0.0 : u * std::abs(q.a[i])) + (q.a[i] != 0 && std::abs(q.a[i]) < 0x1p-1020 ? 0x1p-1074 : 0.0)) * up;
  }
  return q;
}

bool normalize(Poly& p) {
  for (int i = 0; i <= p.d; ++i)
    if (!std::isfinite(p.a[i]) || !std::isfinite(p.e[i]) || p.e[i] < 0) return false;
  while (p.d > 0 && p.a[p.d] == 0 && p.e[p.d] == 0) --p.d;
  double m = 0;
  for (int i = 0; i <= p.d; ++i) m = std::max(m, std::abs(p.a[i]));
  bool all_may_vanish = true;
  for (int i = 0; i <= p.d; ++i) all_may_vanish &= !(std::abs(p.a[i]) > p.e[i]);
  if (!(m > 0) || all_may_vanish) return false;  // within its bounds p may be ≡ 0
  // the largest coefficient to [1, 2) — unless that pushes a_d below 2^-1000: then a_d to
  // 2^-1000 as long as the largest stays below 2^1021 (a spread beyond 2^2020 loses a_d)
  int k = std::ilogb(m);
  if (p.a[p.d] != 0 && std::ilogb(p.a[p.d]) - k < -1000) k = std::max(std::ilogb(p.a[p.d]) + 1000, std::ilogb(m) - 1020);
  for (int i = 0; i <= p.d; ++i) {
    const double y = detail::scale2(p.a[i], -k);
    // a coefficient pushed into the subnormal range is rounded there, or flushed to 0: 2^-1074
    // (a flushed one is no exact zero: t = 0 is then no exact root)
    p.e[i] = detail::scale2(p.e[i], -k) + (p.a[i] != 0 && std::abs(y) < 0x1p-1022 ? 0x1p-1074 : 0.0);
    p.a[i] = y;
  }
  if (p.d == 0 && !(std::abs(p.a[0]) > p.e[0])) return false;
  return true;
}

double root_bound(const Poly& p) {
  const int d = p.d;
  if (d == 0) return 0;
  const double ad = (std::abs(p.a[d]) - p.e[d]) * (1 - 2 * u);  // ≤ |a_d| − e_d: (1 + u)²(1 − 2u) < 1
  if (!(ad > 0)) return INFINITY;
  // r_i = (|a_i| + e_i)/|a_d| < 2^E, E = ⌊log2(|a_i| + e_i)⌋ + 1 − ⌊log2(|a_d| − e_d)⌋ (in
  // exponents: no quotient to overflow), so r_i^(1/(d−i)) < 2^⌈E/(d−i)⌉ and the bound,
  // twice the largest, is a power of two: no pow and no rounding to account for
  const int ed = std::ilogb(ad);
  int e = INT_MIN;
  for (int i = 0; i < d; ++i) {
    // ≥ |a_i| + e_i: the sum and this product each round by at most u, (1 − u)²(1 + 4u) > 1
    const double num = (std::abs(p.a[i]) + p.e[i]) * (1 + 4 * u);
    if (!(num > 0)) continue;
    if (!std::isfinite(num)) return INFINITY;
    const int E = std::ilogb(num) + 1 - ed, k = d - i;
    e = std::max(e, E >= 0 ? (E + k - 1) / k : -((-E) / k));
  }
  if (e == INT_MIN) return 0x1p-1000;  // p = a_d·t^d (handled as zero roots before)
  return e + 1 > 1023 ? INFINITY : std::ldexp(1.0, e + 1);
}

RootItems isolate(const Poly& p, const RootItems& crit, double lo, double hi, const double* hints, int nhints,
                  bool coarse) {
  RootItems out;
  Site sites[RootItems::capacity + 2];
  int ns = 0;
  for (int k = 0; k < crit.n; ++k) {
    const RootItem& c = crit.it[k];
    const double a = std::max(c.lo, lo), b = std::min(c.hi, hi);
    if (!(a <= b)) continue;
    if (ns > 0 && a <= sites[ns - 1].hi) {  // touching intervals: one site
      sites[ns - 1].hi = std::max(sites[ns - 1].hi, b);
      sites[ns - 1].m += c.mult;
      sites[ns - 1].item = -1;
      continue;
    }
    sites[ns++] = {a, b, std::clamp(c.t, a, b), c.mult, 0, (a == c.lo && b == c.hi) ? k : -1};
  }
  // the end points as sites when no root interval of p' covers them
  if (ns == 0 || sites[0].lo > lo) {
    for (int k = ns; k > 0; --k) sites[k] = sites[k - 1];
    sites[0] = {lo, lo, lo, 0, 0, -1};
    ++ns;
  }
  if (sites[ns - 1].hi < hi) sites[ns++] = {hi, hi, hi, 0, 0, -1};
  Poly dp;
  bool have_dp = false;
  for (int k = 0; k < ns; ++k) {
    Site& st = sites[k];
    st.s = sign_over(p, st.lo, st.hi);
    if (st.s != 0 || st.item < 0 || !crit.it[st.item].coarse) continue;
    // a critical point's bracket left wide: narrow it to adjacent doubles and try again
    if (!have_dp) {
      dp = derivative(p);
      have_dp = true;
    }
    const int s0 = evaluate(dp, st.lo).sign();
    if (s0 == 0 || evaluate(dp, st.hi).sign() != -s0) continue;
    Refiner full{dp};
    const RootItem f = full.refine(st.lo, st.hi, s0, st.t);
    if (k > 0 && !(f.lo > sites[k - 1].hi)) continue;
    st.lo = f.lo;
    st.hi = f.hi;
    st.t = f.t;
    st.s = sign_over(p, st.lo, st.hi);
  }

  Refiner ref{p};
  ref.coarse = coarse;
  double cx = lo;
  int cs = 0;
  bool have = false;
  for (int j = 0; j < ns;) {
    const Site& sj = sites[j];
    if (sj.s != 0) {
      // a monotone piece between two certified signs: one root exactly when they differ
      if (have && cs != sj.s) {
        ref.budget = refine_budget;
        out.push(ref.refine(cx, sj.lo, cs, hint_in(hints, nhints, cx, sj.lo)));
      }
      cx = sj.hi;
      cs = sj.s;
      have = true;
      ++j;
      continue;
    }
    // a run of undecided sites j..k−1: p may vanish there
    int k = j, msum = 0;
    while (k < ns && sites[k].s == 0) msum += sites[k++].m;
    double xl = sj.lo, xr = sites[k - 1].hi;
    int sl = 0, sr = 0;
    if (have) {
      const double wid = sj.hi - sj.lo;
      std::tie(xl, sl) = search(p, sj.lo, cx, -1, cs, wid);
      if (sl != cs) {  // the monotone piece left of the cluster holds a root
        ref.budget = refine_budget;
        out.push(ref.refine(cx, xl, cs, hint_in(hints, nhints, cx, xl)));
      }
    }
    if (k < ns) std::tie(xr, sr) = search(p, xr, sites[k].lo, +1, sites[k].s, sites[k - 1].hi - sites[k - 1].lo);
    // Rolle: at most msum + 1 roots of p in [xl, xr]; the end signs give the parity
    int mult = msum + 1;
    if (sl != 0 && sr != 0 && ((mult % 2 == 1) != (sl != sr))) --mult;
    if (mult == 1 && sl != 0 && sr != 0) {  // exactly one root: certified bisection finds it
      ref.budget = refine_budget;
      out.push(ref.refine(xl, xr, sl, hint_in(hints, nhints, xl, xr)));
    } else if (mult > 0) {
      RootItem c;
      c.lo = xl;
      c.hi = xr;
      c.t = (msum == 1 && k == j + 1) ? sj.t : xl / 2 + xr / 2;
      c.mult = mult;
      c.cluster = true;
      c.coarse = false;
      out.push(c);
    }
    cx = xr;
    cs = sr;
    have = sr != 0;
    j = k;
  }
  return out;
}

int certified_sum_sign(const double* t, int n) {
  double sum = 0, mag = 0;
  for (int k = 0; k < n; ++k) {
    sum += t[k];
    mag += std::abs(t[k]);
  }
  const double bound = gamma(40) * mag * up;
  if (!std::isfinite(mag) || !(std::abs(sum) > bound)) return 0;
  return sum > 0 ? 1 : -1;
}

bool bracket_all_roots(const Poly& p, const double* hints, int n, double lo, double hi, bool coarse, RootItems& out) {
  double h[max_degree];
  if (n > max_degree) return false;
  for (int k = 0; k < n; ++k) {
    h[k] = hints[k];
    if (!std::isfinite(h[k])) return false;
  }
  std::sort(h, h + n);
  double a[max_degree], b[max_degree];
  int sa[max_degree];
  for (int k = 0; k < n; ++k) {
    if (k > 0 && !(h[k] > h[k - 1])) return false;
    // no further than halfway to the neighbouring hints: the brackets stay disjoint
    const double L = k > 0 ? h[k - 1] / 2 + h[k] / 2 : -INFINITY, R = k + 1 < n ? h[k] / 2 + h[k + 1] / 2 : INFINITY;
    bool found = false;
    for (double d = std::abs(h[k]) * short_probe + probe_floor; d < INFINITY && !found; d *= short_probe_growth) {
      const double y0 = h[k] - d, y1 = h[k] + d;
      if (!(y0 > L && y1 < R)) break;
      const int s0 = evaluate(p, y0).sign(), s1 = evaluate(p, y1).sign();
      if (s0 != 0 && s1 == -s0) {
        a[k] = y0;
        b[k] = y1;
        sa[k] = s0;
        found = true;
      } else if (s0 != 0 && s1 == s0) {
        break;  // no sign change near this hint: not the root it stands for
      }
    }
    if (!found) return false;
  }
  // n disjoint sign changes: one root in each, no other (the caller knows there are n)
  Refiner ref{p};
  ref.coarse = coarse;
  for (int k = 0; k < n; ++k) {
    if (b[k] < lo || a[k] > hi) continue;
    ref.budget = refine_budget;
    RootItem r = ref.refine(a[k], b[k], sa[k], h[k]);
    // a bracket across an end of the range: the sign there says which side holds the root
    // (r.lo keeps the sign sa[k]); undecided, the bracket is kept whole
    bool keep = true;
    if (r.lo < lo && lo < r.hi) {
      const int se = evaluate(p, lo).sign();
      if (se != 0 && se != sa[k]) keep = false;  // the sign changes left of lo
      else if (se != 0) r.lo = lo;
    }
    if (keep && r.lo < hi && hi < r.hi) {
      const int se = evaluate(p, hi).sign();
      if (se != 0 && se == sa[k]) keep = false;  // the sign changes right of hi
      else if (se != 0) r.hi = hi;
    }
    if (!keep || r.hi < lo || r.lo > hi) continue;
    r.t = std::clamp(r.t, r.lo, r.hi);
    out.push(r);
  }
  return true;
}

RootItems quadratic_items(const Poly& p, double lo, double hi) {
  // A·t² + 2B·t + C with A = a2, B = a1/2 (exact barring underflow), C = a0
  const double B = p.a[1] / 2, eB = p.e[1] / 2 + (B != 0 && std::abs(B) < 0x1p-1021 ? 0x1p-1074 : 0.0);
  const QuadraticRoots q = solve(p.a[2], B, p.a[0], p.e[2], eB, p.e[0]);
  // (A far below B, C would be scaled into the subnormal range, where the solver may find
  // no bound: the generic recursion takes that case)
  const double mc = std::max({std::abs(p.a[0]), std::abs(B), std::abs(p.a[2])});
  const bool decided = std::abs(p.a[2]) > p.e[2] && std::abs(p.a[2]) >= 0x1p-1000 * mc && (q.n > 0 || !q.near_tangent);
  bool finite = true;
  for (int k = 0; k < q.n; ++k) finite &= std::isfinite(q.err[k]) && std::isfinite(q.t[k]);
  auto generic = [&] {  // the generic recursion instead
    const RootItems c = real_root_items(derivative(p), lo, hi, true);
    return isolate(p, c, lo, hi, nullptr, 0, true);
  };
  if (!decided || !finite || q.linear) return generic();
  RootItems r;
  auto item = [&](double t, double e, int m, bool cl) {
    RootItem it;
    it.lo = next_double(t - e, -1);
    it.hi = next_double(t + e, 1);
    it.t = t;
    it.mult = m;
    it.cluster = cl;
    it.coarse = false;
    return it;
  };
  // The answer is checked by certified signs, so that it does not rest on the solver's
  // first-order bound: two roots, each interval with opposite signs at its ends; a cluster
  // or no root, the vertex (the root of the linear p') certified inside an interval at
  // whose ends p has the sign of A — then p is monotone away from it and has no root there.
  const int sA = p.a[2] > 0 ? 1 : -1;
  const Poly dq = derivative(p);
  auto vertex_inside = [&](double l, double h) {
    return evaluate(dq, l).sign() == -sA && evaluate(dq, h).sign() == sA;
  };
  if (q.n == 1) {
    const RootItem c = item(q.t[0], q.err[0], 2, true);
    if (!vertex_inside(c.lo, c.hi) || evaluate(p, c.lo).sign() != sA || evaluate(p, c.hi).sign() != sA)
      return generic();
    r.push(c);
  } else if (q.n == 2) {
    RootItem a = item(q.t[0], q.err[0], 1, false), b = item(q.t[1], q.err[1], 1, false);
    if (a.hi >= b.lo) {  // the two bounds overlap: one cluster of two
      a.hi = b.hi;
      a.t = a.lo / 2 + a.hi / 2;
      a.mult = 2;
      a.cluster = true;
      if (!vertex_inside(a.lo, a.hi) || evaluate(p, a.lo).sign() != sA || evaluate(p, a.hi).sign() != sA)
        return generic();
      r.push(a);
    } else {
      for (const RootItem& c : {a, b}) {
        const int sl = evaluate(p, c.lo).sign();
        if (sl == 0 || evaluate(p, c.hi).sign() != -sl) return generic();
      }
      r.push(a);
      r.push(b);
    }
  } else {
    // no real root: p has the sign of A over an interval around −B/A that holds the vertex
    const double v = -B / p.a[2];
    const double w = std::abs(v) * 0x1p-40 + probe_floor;
    if (!std::isfinite(v) || !vertex_inside(v - w, v + w) || sign_over(p, v - w, v + w) != sA) return generic();
  }
  // keep only what meets [lo, hi]
  RootItems out;
  for (int k = 0; k < r.n; ++k)
    if (r.it[k].hi >= lo && r.it[k].lo <= hi) out.push(r.it[k]);
  return out;
}

RootItems real_root_items(const Poly& p, double lo, double hi, bool coarse) {
  RootItems none;
  if (p.d == 0) return none;  // a constant, certified non-zero by normalize
  if (lo == hi) {
    if (evaluate(p, lo).sign() == 0) none.push({lo, lo, lo, p.d, true, false});
    return none;
  }
  switch (p.d) {
    case 1:
      return isolate(p, none, lo, hi, nullptr, 0, coarse);
    case 3:
      return cubic_items(p, lo, hi, coarse);
    case 4:
      return quartic_items(p, lo, hi, coarse);
    default:
      return isolate(p, real_root_items(derivative(p), lo, hi, true), lo, hi, nullptr, 0, coarse);
  }
}

RootItems solve_front(Poly p, double tmin, double tmax) {
  RootItems out;
  if (!(tmin <= tmax) || !normalize(p)) {
    out.gave_up = true;
    return out;
  }
  // exact zero roots: t^z divides p exactly
  int z = 0;
  while (z < p.d && p.a[z] == 0 && p.e[z] == 0) ++z;
  Poly q;
  q.d = p.d - z;
  for (int i = 0; i <= q.d; ++i) {
    q.a[i] = p.a[i + z];
    q.e[i] = p.e[i + z];
  }
  const double B = root_bound(q);
  if (!std::isfinite(B) && (!std::isfinite(tmin) || !std::isfinite(tmax))) {
    out.gave_up = true;
    return out;
  }
  const double lo = std::max(tmin, -B), hi = std::min(tmax, B);
  const bool zero_in = z > 0 && tmin <= 0 && 0 <= tmax;
  auto append = [&](const RootItems& r) {
    for (int k = 0; k < r.n; ++k) out.push(r.it[k]);
    out.gave_up |= r.gave_up;
  };
  if (!zero_in) {
    if (lo <= hi) append(real_root_items(q, lo, hi));
    return out;
  }
  // split at 0, where q is certified non-zero (q(0) = a_z ≠ 0, exact). A root of q whose
  // bracket ends at 0 (|root| within a few ulps of 2^-1074) joins the zero root in a cluster.
  RootItems neg, pos;
  if (lo < 0) neg = real_root_items(q, lo, 0.0);
  if (hi > 0) pos = real_root_items(q, 0.0, hi);
  RootItem zero{0.0, 0.0, 0.0, z, false, false};
  if (neg.n > 0 && neg.it[neg.n - 1].hi == 0) {
    zero.lo = neg.it[neg.n - 1].lo;
    zero.mult += neg.it[neg.n - 1].mult;
    zero.cluster = true;
    --neg.n;
  }
  if (pos.n > 0 && pos.it[0].lo == 0) {
    zero.hi = pos.it[0].hi;
    zero.mult += pos.it[0].mult;
    zero.cluster = true;
    for (int k = 1; k < pos.n; ++k) pos.it[k - 1] = pos.it[k];
    --pos.n;
  }
  append(neg);
  out.push(zero);
  append(pos);
  return out;
}

PolyRoots<2 * max_degree> real_roots(const double* a, int degree, double tmin, double tmax, const double* e) {
  Poly p;
  if (degree < 0 || degree > max_degree) {
    PolyRoots<2 * max_degree> r;
    r.gave_up = r.uncertain = true;
    return r;
  }
  p.d = degree;
  for (int i = 0; i <= degree; ++i) {
    p.a[i] = a[i];
    p.e[i] = e ? e[i] : 0.0;
  }
  return to_poly_roots<2 * max_degree>(solve_front(p, tmin, tmax));
}

}  // namespace raycert::roots
