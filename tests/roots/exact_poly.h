// Exact checks for the root solvers: a polynomial with double coefficients taken as
// exact rationals (GMP), its square-free decomposition (Yun) and Sturm sequences, so that
// the number of real roots counted with multiplicity in any closed interval with rational
// ends is exact; exact signs at doubles and at midpoints of doubles; the correctly rounded
// double of a root isolated in an interval.
#pragma once

#include <gmpxx.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "raycert/core/ulp.h"
#include "raycert/roots/polynomial.h"

namespace raycert::test {

using QPoly = std::vector<mpq_class>;  // ascending coefficients, no trailing zeros

inline void trim(QPoly& p) {
  while (!p.empty() && p.back() == 0) p.pop_back();
}
inline int deg(const QPoly& p) { return int(p.size()) - 1; }

inline QPoly derivative(const QPoly& p) {
  QPoly d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * mpq_class(long(i)));
  trim(d);
  return d;
}

inline QPoly sub(QPoly a, const QPoly& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
  trim(a);
  return a;
}

// a = q·b + r
inline void divmod(const QPoly& a, const QPoly& b, QPoly& q, QPoly& r) {
  r = a;
  q.assign(a.size() >= b.size() ? a.size() - b.size() + 1 : 1, 0);
  const mpq_class lead = b.back();
  while (deg(r) >= deg(b) && !r.empty()) {
    const int k = deg(r) - deg(b);
    const mpq_class c = r.back() / lead;
    q[std::size_t(k)] = c;
    for (std::size_t i = 0; i < b.size(); ++i) r[i + std::size_t(k)] -= c * b[i];
    r.pop_back();  // the leading term cancels exactly
    trim(r);
  }
  trim(q);
}

inline QPoly monic(QPoly p) {
  const mpq_class l = p.back();
  for (auto& c : p) c /= l;
  return p;
}

inline QPoly gcd(QPoly a, QPoly b) {
  while (!b.empty()) {
    QPoly q, r;
    divmod(a, b, q, r);
    a = std::move(b);
    b = std::move(r);
  }
  return monic(a);
}

inline QPoly quotient(const QPoly& a, const QPoly& b) {
  QPoly q, r;
  divmod(a, b, q, r);
  return q;
}

inline mpq_class eval(const QPoly& p, const mpq_class& x) {
  mpq_class s = 0;
  for (std::size_t i = p.size(); i-- > 0;) s = s * x + p[i];
  return s;
}
inline int sgn(const mpq_class& x) { return ::sgn(x); }

class ExactPoly {
 public:
  explicit ExactPoly(const std::vector<double>& ascending) {
    for (double c : ascending) p_.push_back(mpq_class(c));
    trim(p_);
    // Yun's square-free decomposition: p = c · Π_k f_k^k
    QPoly dp = derivative(p_);
    if (deg(p_) <= 0) return;
    QPoly a0 = gcd(p_, dp);
    QPoly b = quotient(p_, a0), c = quotient(dp, a0);
    QPoly d = sub(c, derivative(b));
    for (int k = 1; deg(b) > 0; ++k) {
      QPoly a = gcd(b, d);
      if (deg(a) > 0) factors_.push_back({k, sturm(a)});
      b = quotient(b, a);
      c = quotient(d, a);
      d = sub(c, derivative(b));
    }
  }

  [[nodiscard]] int sign_at(const mpq_class& x) const { return sgn(eval(p_, x)); }
  [[nodiscard]] int sign_at(double x) const { return sign_at(mpq_class(x)); }

  // Roots counted with multiplicity in [lo, hi] (lo, hi may be ±∞ as nullopt).
  [[nodiscard]] int count(const std::optional<mpq_class>& lo, const std::optional<mpq_class>& hi) const {
    int n = 0;
    for (const auto& f : factors_) {
      const int vl = lo ? variations(f.seq, *lo) : variations_inf(f.seq, -1);
      const int vh = hi ? variations(f.seq, *hi) : variations_inf(f.seq, +1);
      int m = vl - vh;  // roots in (lo, hi]
      if (lo && sgn(eval(f.seq[0], *lo)) == 0) ++m;
      n += f.k * m;
    }
    return n;
  }
  [[nodiscard]] int count(double lo, double hi) const {
    auto q = [](double x) -> std::optional<mpq_class> {
      if (std::isinf(x)) return std::nullopt;
      return mpq_class(x);
    };
    return count(q(lo), q(hi));
  }
  [[nodiscard]] int degree() const { return deg(p_); }

  // The double nearest the root isolated in [lo, hi] (exactly one root, simple or not),
  // starting from t; nullopt when the search does not settle within `steps` ulps.
  [[nodiscard]] std::optional<double> nearest_root(double lo, [[maybe_unused]] double hi, double t,
                                                  int steps = 4096) const {
    const mpq_class qlo(lo);
    int sl = sign_at(qlo);
    if (sl == 0) return lo;
    // S(x) == sl: x left of the root; −sl: right of it
    for (int i = 0; i < steps; ++i) {
      const double up = std::nextafter(t, INFINITY), dn = std::nextafter(t, -INFINITY);
      const mpq_class mu = (mpq_class(t) + mpq_class(up)) / 2, md = (mpq_class(t) + mpq_class(dn)) / 2;
      const int su = sign_at(mu);
      if (su == sl) {
        t = up;
        continue;
      }
      const int sd = sign_at(md);
      if (sd == -sl) {
        t = dn;
        continue;
      }
      // the root is in [md, mu]: t is nearest; a root exactly at a midpoint rounds to even
      auto even = [](double x) { return (std::bit_cast<std::uint64_t>(x) & 1) == 0; };
      if (su == 0 && !even(t)) return up;
      if (sd == 0 && !even(t)) return dn;
      return t;
    }
    return std::nullopt;
  }

 private:
  struct Factor {
    int k;
    std::vector<QPoly> seq;
  };
  static std::vector<QPoly> sturm(const QPoly& f) {
    std::vector<QPoly> s{f, derivative(f)};
    while (deg(s.back()) > 0) {
      QPoly q, r;
      divmod(s[s.size() - 2], s.back(), q, r);
      for (auto& c : r) c = -c;
      if (r.empty()) break;
      s.push_back(r);
    }
    return s;
  }
  static int variations(const std::vector<QPoly>& s, const mpq_class& x) {
    int v = 0, last = 0;
    for (const auto& q : s) {
      const int g = sgn(eval(q, x));
      if (g == 0) continue;
      if (last != 0 && g != last) ++v;
      last = g;
    }
    return v;
  }
  static int variations_inf(const std::vector<QPoly>& s, int side) {
    int v = 0, last = 0;
    for (const auto& q : s) {
      if (q.empty()) continue;
      int g = sgn(q.back());
      if (side < 0 && deg(q) % 2 == 1) g = -g;
      if (last != 0 && g != last) ++v;
      last = g;
    }
    return v;
  }

  QPoly p_;
  std::vector<Factor> factors_;
};

// Checks a solver's answer against the exact polynomial: each root's bracket [lo, hi] holds
// exactly its multiplicity, each cluster's at most its count, brackets in order and inside
// [t − err, t + err], and every root in [tmin, tmax] inside their union. Returns a
// description of the first failure.
struct CheckResult {
  bool ok = true;
  std::string why;
  int simple = 0, clusters = 0;
};

template <int N>
CheckResult check_roots(const ExactPoly& ex, const roots::PolyRoots<N>& r, double tmin, double tmax) {
  CheckResult c;
  auto fail = [&](std::string w) {
    if (c.ok) c.why = std::move(w);
    c.ok = false;
  };
  if (r.gave_up) {
    fail("gave up");
    return c;
  }
  std::vector<std::pair<mpq_class, mpq_class>> iv;
  for (int k = 0; k < r.n; ++k) {
    const std::string K = std::to_string(k);
    if (!std::isfinite(r.err[k]) || !std::isfinite(r.t[k]) || !std::isfinite(r.lo[k]) || !std::isfinite(r.hi[k])) {
      fail("non-finite root, bracket or bound " + K);
      continue;
    }
    const mpq_class lo(r.lo[k]), hi(r.hi[k]);
    if (!(r.lo[k] <= r.t[k] && r.t[k] <= r.hi[k])) fail("t outside its bracket at " + K);
    if (mpq_class(r.t[k]) - mpq_class(r.err[k]) > lo || mpq_class(r.t[k]) + mpq_class(r.err[k]) < hi)
      fail("err does not cover the bracket at " + K);
    const int n = ex.count(lo, hi);
    if (!r.cluster[k]) {
      ++c.simple;
      if (n != r.mult[k])
        fail("root " + K + ": bracket holds " + std::to_string(n) + " roots, reported " + std::to_string(r.mult[k]));
      if (r.mult[k] > 1 && !(r.t[k] == 0 && r.err[k] == 0)) fail("a multiple root other than an exact 0 at " + K);
    } else {
      ++c.clusters;
      if (n > r.mult[k]) fail("cluster " + K + ": holds " + std::to_string(n) + " > " + std::to_string(r.mult[k]));
    }
    if (k > 0 && !(r.hi[k - 1] <= r.lo[k])) fail("brackets overlap or are out of order at " + K);
    iv.push_back({lo, hi});
  }
  // merge touching brackets and count the union within [tmin, tmax]
  std::optional<mpq_class> qlo, qhi;
  if (!std::isinf(tmin)) qlo = mpq_class(tmin);
  if (!std::isinf(tmax)) qhi = mpq_class(tmax);
  int covered = 0;
  for (std::size_t i = 0; i < iv.size();) {
    mpq_class lo = iv[i].first, hi = iv[i].second;
    std::size_t j = i + 1;
    while (j < iv.size() && iv[j].first <= hi) {
      if (iv[j].second > hi) hi = iv[j].second;
      ++j;
    }
    if (qlo && lo < *qlo) lo = *qlo;
    if (qhi && hi > *qhi) hi = *qhi;
    if (lo <= hi) covered += ex.count(lo, hi);
    i = j;
  }
  const int total = ex.count(qlo, qhi);
  if (covered != total)
    fail("brackets cover " + std::to_string(covered) + " of the " + std::to_string(total) + " roots in range");
  return c;
}

}  // namespace raycert::test
