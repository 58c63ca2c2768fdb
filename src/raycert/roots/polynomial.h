// All real roots of a polynomial  p(t) = Σ_{i=0..d} a_i·t^i  (double coefficients, each
// known to within an absolute bound e_i, 0 for exact) in [tmin, tmax], never missing one.
// Used by the torus (seed §9, a quartic), algebraic surfaces (§15, degree d) and
// surfaces of revolution (§16, degree 2·deg K).
//
// Isolation by the derivative's roots (G. E. Collins, R. Loos, "Polynomial real root
// isolation by differentiation", SYMSAC 1976): the real roots of p' split the line into
// pieces on which p is monotone, so each piece holds at most one root of p, and holds one
// exactly when the signs of p at its two ends differ. The roots of p' come from the same
// procedure one degree lower (the quartic's from the cubic, the cubic's from the robust
// quadratic), each as an interval with a count. Those intervals only need to separate:
// a derivative's roots are bracketed to a relative 2^-24, and narrowed to neighbouring
// doubles only where the sign of p over one is undecided.
//
// Signs are certified. First plain Horner, |fl(p(x)) − p(x)| ≤ γ_{2d}·p̃(|x|) (Higham,
// Accuracy and Stability of Numerical Algorithms, 2nd ed., §5.1), p̃(y) = Σ|a_i|·y^i,
// γ_n = n·u/(1 − n·u); where that does not decide, the compensated Horner scheme
// (Graillat, Langlois, Louvet, "Compensated Horner scheme", 2005, Thm. 3; "Algorithms for
// accurate, validated and fast polynomial evaluation", Japan J. Indust. Appl. Math. 26,
// 2009), with TwoProduct by FMA or Dekker's splitting:
//   |ĉ − p(x)| ≤ u·|p(x)| + γ_{2d}²·p̃(|x|),  so |ĉ − p(x)| ≤ (u·|ĉ| + γ_{2d}²·p̃(|x|))/(1 − u).
// p̃ computed by Horner carries a relative error ≤ γ_{2d}; coefficient errors add
// Σ e_i·|x|^i; underflow adds at most a few roundings of 2^-1075 per Horner step
// (< 2^-1068), each later multiplied by |x| ≤ max(1,|x|), i.e. ≤ 2^-1068·Σ_i max(1,|x|)^i.
// A value whose magnitude does not exceed its bound has no sign ("undecided"); non-finite
// values are undecided too. The sign of p over a whole interval [c − w, c + w] (a root
// interval of p') is decided from
//   |p(x) − p(c)| ≤ |p'(c)|·w + ½·max|p''|·w²,  max|p''| ≤ Σ i(i−1)(|a_i| + e_i)(|c| + w)^(i−2).
//
// Refinement (the Newton polishing): in a bracket with certified opposite signs, Newton
// steps with the compensated residual, safeguarded by bisection (Numerical Recipes'
// rtsafe test); within an ulp of the root, the neighbour towards it, so the bracket ends as
// two neighbouring doubles and t is the one with the smaller |p|. Where the evaluation is
// undecided the bracket is closed at doubling distances on both sides. The bracket is the
// bound: derived from certified signs alone, it does not depend on the iteration.
//
// Results. Each reported root k comes as a bracket [lo_k, hi_k] (doubles, lo_k ≤ t_k ≤ hi_k;
// the symmetric [t_k − err_k, t_k + err_k] contains it and is the error bound) that is either
//   * a root (cluster = false): it holds exactly mult roots of p counted with
//     multiplicity — mult = 1, a simple root bracketed by certified opposite signs at lo
//     and hi; mult > 1 only for t = 0 exactly, when t^mult divides p exactly;
//   * a cluster (cluster = true): it holds at most `mult` real roots counted with
//     multiplicity, possibly none (a near-double root may be a complex pair). The count
//     comes from Rolle: k roots of p' (counted with multiplicity) allow at most k + 1 of p;
//     the parity comes from the signs at the cluster's ends when both are certified.
// and every real root of p in [tmin, tmax] lies in one of the brackets (in increasing order,
// disjoint but for a shared end where the sign of p is certified non-zero). A cluster appears where p is within its evaluation bound of zero over
// an interval: near multiple roots, or where the double evaluation over/underflows.
//
// Range. Coefficients are scaled by one power of two (exact) so the largest is in [1, 2)
// (or a_d is 2^-1000 when that would push it lower).
// The guarantees hold for every input with finite coefficients; tightness needs
// p̃(|t|) < 2^1000 and Σ e_i·|t|^i < 2^900 over the searched range (beyond, evaluations are undecided and the
// answer is a wide cluster, still covering every root). Infinite [tmin, tmax] is replaced
// by Fujiwara's bound: every root satisfies |t| < 2·max_i |a_i/a_d|^(1/(d−i)), rounded up to
// a power of two; when that bound overflows (a root may lie beyond the doubles) an infinite
// range is refused (gave_up). Cost: a few certified evaluations per root when the number of
// real roots is known up front (the cubic's and quartic's short way), about 10 per root
// through the critical points; ns per equation in bench/bench_roots.cpp.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace raycert::roots {

inline constexpr int max_degree = 16;

namespace detail {
// 2^e exactly for a normal exponent e ∈ [−1022, 1023] (multiplying by it scales exactly
// unless the product leaves the normal range), without a call to ldexp.
[[nodiscard]] inline double exp2i(int e) { return std::bit_cast<double>(std::uint64_t(1023 + e) << 52); }
// x·2^e, exact barring overflow and underflow: one multiplication when 2^e is normal.
[[nodiscard]] inline double scale2(double x, int e) {
  return (e >= -1022 && e <= 1023) ? x * exp2i(e) : std::ldexp(x, e);
}
// ⌊log2 |x|⌋ for normal x (a subnormal reads as −1023; only used to choose scales).
[[nodiscard]] inline int exponent(double x) { return int((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff) - 1023; }
}  // namespace detail

// Σ a[i]·t^i, |true a_i − a[i]| ≤ e[i].
struct Poly {
  int d = 0;
  double a[max_degree + 1] = {};
  double e[max_degree + 1] = {};
};

// Roots in increasing order; N ≥ 2·degree (the number of reported intervals is at most
// the number of monotone pieces plus the number of clusters).
template <int N>
struct PolyRoots {
  int n = 0;
  double t[N] = {};
  double err[N] = {};         // [t − err, t + err] ⊇ [lo, hi]
  double lo[N] = {}, hi[N] = {};  // the bracket the count is about
  int mult[N] = {};
  bool cluster[N] = {};
  bool uncertain = false;  // some cluster was reported (the count is not decided) or gave_up
  bool gave_up = false;    // non-finite input, or p ≡ 0 within its bounds: nothing reported
};

// A result interval in the form the algorithms exchange: [lo, hi] ∋ the root(s), t the
// best estimate inside.
struct RootItem {  // trivial: arrays of it are not zeroed
  double lo, hi, t;
  int mult;
  bool cluster;
  bool coarse;  // a simple root whose bracket was left wide (a critical point); may be narrowed
};
struct RootItems {
  static constexpr int capacity = 2 * max_degree + 2;
  int n = 0;
  RootItem it[capacity];
  bool gave_up = false;
  void push(const RootItem& r) {
    if (n < capacity) it[n++] = r;
    else {  // cannot happen (see PolyRoots); keep the guarantee by widening the last item
      RootItem& l = it[n - 1];
      l.hi = r.hi;
      l.mult += r.mult;
      l.cluster = true;
    }
  }
};

// A certified evaluation: |v − p(x)| ≤ b for every p within the coefficient bounds; dv ≈
// p'(x) (plain Horner, an estimate for Newton steps only).
struct PolyEval {
  double v = 0, b = 0, dv = 0;
  bool compensated = false;  // v from the compensated scheme (else plain Horner, decided)
  [[nodiscard]] int sign() const {
    if (!(std::abs(v) > b) || !std::isfinite(b)) return 0;
    return v > 0 ? 1 : -1;
  }
};
// Plain Horner first (Higham's bound γ_{2d}·p̃(|x|)); the compensated scheme when that does
// not decide the sign.
[[nodiscard]] PolyEval evaluate(const Poly& p, double x);
// Always the compensated scheme (an accurate residual).
[[nodiscard]] PolyEval evaluate_accurate(const Poly& p, double x);

// The certified sign of p over [lo, hi] (0: undecided, p may vanish there).
[[nodiscard]] int sign_over(const Poly& p, double lo, double hi);

// The derivative, with its coefficient bounds (i·a_i rounded: u·|i·a_i| + i·e_i).
[[nodiscard]] Poly derivative(const Poly& p);

// Scales p by a power of two so that max|a_i| ∈ [1, 2), drops exact-zero leading
// coefficients; false if a coefficient or bound is not finite or p is 0 within its bounds.
[[nodiscard]] bool normalize(Poly& p);

// The isolation step: p's roots in [lo, hi] given `crit`, intervals holding every root of
// p' in [lo, hi] (at most mult each); `hints` (any order, may be NaN) are starting points
// for the refinement, e.g. the roots from a closed-form solver. coarse: the roots are only
// wanted as splitting points (roots of a derivative), so a bracket of relative width 2^-24
// is enough — isolate narrows such a bracket further when the sign over it is undecided.
[[nodiscard]] RootItems isolate(const Poly& p, const RootItems& crit, double lo, double hi, const double* hints = nullptr,
                                int nhints = 0, bool coarse = false);

// The short way when the number of real roots is known (n = degree, or a discriminant
// says n): brackets with certified opposite signs at h ± δ around the n hints (sorted,
// distinct), disjoint — each then holds exactly one root and there are no others — refined
// and kept where they meet [lo, hi]. False (out untouched) when a hint cannot be bracketed.
[[nodiscard]] bool bracket_all_roots(const Poly& p, const double* hints, int n, double lo, double hi, bool coarse,
                                     RootItems& out);

// The certified sign of a sum of n ≤ 17 terms, each a product of at most 7 doubles (small
// integer constants included), as computed in double: |Σ̂ − Σ| ≤ γ_40·Σ|t̂_k| (γ_7 per
// product, γ_16 for the recursive sum, with room). Valid when no product under- or
// overflows: the caller keeps every factor 0 or in [2^-120, 2^8] (in_sum_range). 0 when
// undecided or not finite.
[[nodiscard]] int certified_sum_sign(const double* t, int n);
[[nodiscard]] inline bool in_sum_range(double x) {
  const double a = std::abs(x);
  return a == 0 || (a >= 0x1p-120 && a <= 0x1p8);
}

// The recursion: p's roots in [lo, hi] (finite), p normalized. Degrees 3 and 4 use the
// cubic and quartic solvers.
[[nodiscard]] RootItems real_root_items(const Poly& p, double lo, double hi, bool coarse = false);

// The front every solver shares: normalizes p, takes out exact zero roots (t^z | p),
// replaces an infinite range by root_bound, then real_root_items.
[[nodiscard]] RootItems solve_front(Poly p, double tmin, double tmax);

// The real roots of a quadratic p (degree 2) from the robust quadratic solver, as
// intervals (used for the critical points of a cubic; may extend beyond [lo, hi]).
[[nodiscard]] RootItems quadratic_items(const Poly& p, double lo, double hi);

// Fujiwara's bound for the roots of p (normalized, a_d ≠ 0 beyond its bound e_d), rounded up;
// infinite when a_d may vanish.
[[nodiscard]] double root_bound(const Poly& p);

// Converts items to the public result, the same for every solver.
template <int N>
[[nodiscard]] PolyRoots<N> to_poly_roots(const RootItems& items);

// All real roots of Σ_{i=0..degree} a[i]·t^i in [tmin, tmax] (ascending coefficients;
// degree ≤ max_degree). e (optional) gives the coefficients' absolute error bounds.
[[nodiscard]] PolyRoots<2 * max_degree> real_roots(const double* a, int degree,
                                                   double tmin = -std::numeric_limits<double>::infinity(),
                                                   double tmax = std::numeric_limits<double>::infinity(),
                                                   const double* e = nullptr);

// ---------------------------------------------------------------------------------------
template <int N>
PolyRoots<N> to_poly_roots(const RootItems& items) {
  PolyRoots<N> r;
  r.gave_up = items.gave_up;
  r.uncertain = items.gave_up;
  for (int k = 0; k < items.n; ++k) {
    RootItem it = items.it[k];
    if (r.n == N) {  // cannot happen (N ≥ 2·degree); keep every root covered regardless
      it.lo = r.lo[N - 1];
      it.mult += r.mult[N - 1];
      it.cluster = true;
      it.t = it.lo / 2 + it.hi / 2;
      --r.n;
    }
    double t = it.t;
    if (!(t >= it.lo && t <= it.hi)) t = it.lo / 2 + it.hi / 2;
    // err ≥ max(t − lo, hi − t): each difference rounded to nearest is within half an
    // ulp of the true one, so the next double up is an upper bound
    const double e = std::max(t - it.lo, it.hi - t);
    r.t[r.n] = t;
    r.err[r.n] = e > 0 ? std::nextafter(e, INFINITY) : 0.0;
    r.lo[r.n] = it.lo;
    r.hi[r.n] = it.hi;
    r.mult[r.n] = it.mult;
    r.cluster[r.n] = it.cluster;
    r.uncertain |= it.cluster;
    ++r.n;
  }
  return r;
}

}  // namespace raycert::roots
