// Exact sign of a sum of doubles, by Shewchuk's Grow-Expansion with zero elimination
// (J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", Discrete Comput. Geom. 18, 1997, Theorem 10). The expansion
// stays non-overlapping, so its largest non-zero component carries the sign of the sum.
// Exact barring overflow (|terms| < 2^1020).
#pragma once

#include <cassert>
#include <initializer_list>

#include "raycert/core/dd.h"

namespace raycert {

inline constexpr int max_expansion_terms = 64;

template <class It>
[[nodiscard]] int exact_sign_of_sum(It first, It last) {
  double e[max_expansion_terms];
  int n = 0;
  for (; first != last; ++first) {
    double q = *first;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const DD s = two_sum(q, e[i]);
      q = s.hi;
      if (s.lo != 0) e[m++] = s.lo;
    }
    assert(m < max_expansion_terms);
    e[m++] = q;
    n = m;
  }
  for (int i = n - 1; i >= 0; --i)
    if (e[i] != 0) return e[i] > 0 ? 1 : -1;
  return 0;
}

[[nodiscard]] inline int exact_sign_of_sum(std::initializer_list<double> terms) {
  return exact_sign_of_sum(terms.begin(), terms.end());
}

// Exact sign of a·b − c·d.
[[nodiscard]] inline int exact_sign_det2(double a, double b, double c, double d) {
  const DD p = two_prod(a, b), q = two_prod(c, d);
  return exact_sign_of_sum({p.lo, -q.lo, p.hi, -q.hi});
}

}  // namespace raycert
