// Real algebraic numbers: polynomials over the rationals, isolating intervals, exact signs
// and comparisons, correct rounding (algebraic.h). GMP and MPFR only; the roots come from
// algebraic_roots.cpp (CGAL).
#include "raycert/exact/algebraic.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "raycert/exact/rounding.h"

namespace raycert::exact {

void trim(QPoly& p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
}

int degree(const QPoly& p) {
  for (int k = int(p.size()) - 1; k >= 0; --k)
    if (sgn(p[std::size_t(k)]) != 0) return k;
  return -1;
}

mpq_class eval(const QPoly& p, const mpq_class& x) {
  mpq_class v = 0;
  for (std::size_t k = p.size(); k-- > 0;) v = v * x + p[k];
  return v;
}

QuadNum eval(const QPoly& p, const QuadNum& x) {
  if (x.is_rational()) return QuadNum(eval(p, x.p));
  // Horner in Q(√d): (A + B√d)(p + q√d) = (Ap + Bqd) + (Aq + Bp)√d
  mpq_class A = 0, B = 0;
  const mpq_class qd = x.q * x.d;
  for (std::size_t k = p.size(); k-- > 0;) {
    const mpq_class a = A * x.p + B * qd + p[k];
    B = A * x.q + B * x.p;
    A = a;
  }
  return {A, B, x.d};
}

QPoly derivative(const QPoly& p) {
  QPoly d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(p[k] * long(k));
  trim(d);
  return d;
}

QPoly add(const QPoly& a, const QPoly& b) {
  QPoly r(std::max(a.size(), b.size()));
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (k < a.size()) r[k] += a[k];
    if (k < b.size()) r[k] += b[k];
  }
  trim(r);
  return r;
}

QPoly mul(const QPoly& a, const QPoly& b) {
  if (a.empty() || b.empty()) return {};
  QPoly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  trim(r);
  return r;
}

QPoly scale(const QPoly& a, const mpq_class& s) {
  QPoly r = a;
  for (mpq_class& c : r) c *= s;
  trim(r);
  return r;
}

namespace {

// a mod b (b ≠ 0)
QPoly remainder(QPoly a, const QPoly& b) {
  const int db = degree(b);
  trim(a);
  while (degree(a) >= db) {
    const int da = degree(a);
    const mpq_class f = a[std::size_t(da)] / b[std::size_t(db)];
    for (int k = 0; k <= db; ++k) a[std::size_t(da - db + k)] -= f * b[std::size_t(k)];
    trim(a);
  }
  return a;
}

// g(m + s) = Σ b_k s^k: the Taylor coefficients at m (synthetic division, exact)
QPoly taylor_at(QPoly g, const mpq_class& m) {
  const std::size_t n = g.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t k = n - 1; k > i; --k) g[k - 1] += m * g[k];
  return g;
}

// An enclosure [lo, hi] of g over [r.lo, r.hi] from the Taylor expansion at the midpoint.
void range_of(const QPoly& g, const RealRoot& r, mpq_class& lo, mpq_class& hi) {
  const mpq_class m = (r.lo + r.hi) / 2, w = (r.hi - r.lo) / 2;
  const QPoly b = taylor_at(g, m);
  mpq_class bound = 0, wk = 1;
  for (std::size_t k = 1; k < b.size(); ++k) {
    wk *= w;
    bound += abs(b[k]) * wk;
  }
  const mpq_class b0 = b.empty() ? mpq_class(0) : b[0];
  lo = b0 - bound;
  hi = b0 + bound;
}

// One bisection step; a rational root met exactly is returned.
std::optional<mpq_class> bisect(RealRoot& r) {
  const mpq_class m = (r.lo + r.hi) / 2;
  const int s = sgn(eval(r.poly, m));
  if (s == 0) return m;
  if (s == r.sign_lo) r.lo = m;
  else r.hi = m;
  return std::nullopt;
}

bool narrow_enough(const RealRoot& r, long bits) {
  mpq_class w = r.hi - r.lo;
  mpq_class m = std::max(abs(r.lo), abs(r.hi));
  mpq_div_2exp(m.get_mpq_t(), m.get_mpq_t(), static_cast<unsigned long>(bits));
  return w <= m;
}

// Newton's iteration in MPFR from the midpoint, at bits + 32 bits; the result is kept
// when P changes sign across [x − ε, x + ε] ⊂ (lo, hi), ε = 2^-(bits+2)·|x|.
bool newton_step(RealRoot& r, long bits) {
  const mpfr_prec_t prec = bits + 32;
  mpfr_t x, v, dv, tmp, lo, hi;
  mpfr_inits2(prec, x, v, dv, tmp, lo, hi, static_cast<mpfr_ptr>(nullptr));
  std::vector<mpfr_t> a(r.poly.size());  // the coefficients, converted once
  for (std::size_t k = 0; k < a.size(); ++k) {
    mpfr_init2(a[k], prec);
    mpfr_set_q(a[k], r.poly[k].get_mpq_t(), MPFR_RNDN);
  }
  const mpq_class m = (r.lo + r.hi) / 2;
  mpfr_set_q(x, m.get_mpq_t(), MPFR_RNDN);
  mpfr_set_q(lo, r.lo.get_mpq_t(), MPFR_RNDU);
  mpfr_set_q(hi, r.hi.get_mpq_t(), MPFR_RNDD);
  bool ok = true;
  for (int it = 0; it < 64 && ok; ++it) {
    mpfr_set_zero(v, 1);
    mpfr_set_zero(dv, 1);
    for (std::size_t k = a.size(); k-- > 0;) {
      mpfr_mul(dv, dv, x, MPFR_RNDN);
      mpfr_add(dv, dv, v, MPFR_RNDN);
      mpfr_mul(v, v, x, MPFR_RNDN);
      mpfr_add(v, v, a[k], MPFR_RNDN);
    }
    if (mpfr_zero_p(dv)) {
      ok = false;
      break;
    }
    mpfr_div(tmp, v, dv, MPFR_RNDN);
    mpfr_sub(x, x, tmp, MPFR_RNDN);
    if (!mpfr_number_p(x) || mpfr_less_p(x, lo) || mpfr_greater_p(x, hi)) ok = false;
    // converged: the step is below 2^-(bits+8) relative
    if (ok && (mpfr_zero_p(tmp) || mpfr_get_exp(tmp) < mpfr_get_exp(x) - bits - 8)) break;
  }
  for (auto& c : a) mpfr_clear(c);
  bool kept = false;
  if (ok && !mpfr_zero_p(x)) {
    mpq_class c, e;
    mpfr_get_q(c.get_mpq_t(), x);
    e = abs(c);
    mpq_div_2exp(e.get_mpq_t(), e.get_mpq_t(), static_cast<unsigned long>(bits + 2));
    const mpq_class a = c - e, b = c + e;
    if (a > r.lo && b < r.hi) {
      const int sa = sgn(eval(r.poly, a)), sb = sgn(eval(r.poly, b));
      if (sa == r.sign_lo && sb == -r.sign_lo) {
        r.lo = a;
        r.hi = b;
        kept = true;
      }
    }
  }
  mpfr_clears(x, v, dv, tmp, lo, hi, static_cast<mpfr_ptr>(nullptr));
  return kept;
}

bool affine_form(const QuadNum& x) { return x.c.size() == 2; }

// y = c0 + c1·θ as the root of P((y − c0)/c1) in c0 + c1·[lo, hi].
RealRoot affine_root(const QuadNum& x) {
  const RealRoot& r = *x.root;
  const mpq_class& c0 = x.c[0];
  const mpq_class& c1 = x.c[1];
  // (y − c0)/c1 = (1/c1)·y − c0/c1
  const QPoly lin = {-c0 / c1, 1 / c1};
  QPoly q, pw = {1};
  for (const mpq_class& a : r.poly) {
    q = add(q, scale(pw, a));
    pw = mul(pw, lin);
  }
  RealRoot y;
  y.poly = std::move(q);
  const mpq_class a = c0 + c1 * r.lo, b = c0 + c1 * r.hi;
  if (sgn(c1) > 0) {
    y.lo = a;
    y.hi = b;
    y.sign_lo = sgn(eval(y.poly, y.lo));
  } else {
    y.lo = b;
    y.hi = a;
    y.sign_lo = sgn(eval(y.poly, y.lo));
  }
  return y;
}

}  // namespace

QPoly gcd(QPoly a, QPoly b) {
  trim(a);
  trim(b);
  while (!b.empty()) {
    QPoly r = remainder(std::move(a), b);
    a = std::move(b);
    b = std::move(r);
  }
  if (a.empty()) return a;
  const mpq_class lead = a.back();
  for (mpq_class& c : a) c /= lead;
  return a;
}

std::shared_ptr<const RealRoot> make_root(QPoly poly, mpq_class lo, mpq_class hi) {
  auto r = std::make_shared<RealRoot>();
  trim(poly);
  r->poly = std::move(poly);
  r->lo = std::move(lo);
  r->hi = std::move(hi);
  r->sign_lo = sgn(eval(r->poly, r->lo));
  if (r->sign_lo == 0 || sgn(eval(r->poly, r->hi)) != -r->sign_lo || !(r->lo < r->hi))
    throw std::logic_error("make_root: the interval does not isolate a simple root");
  return r;
}

void refine(RealRoot& r, long bits, std::optional<mpq_class>* exact) {
  for (int round = 0; !narrow_enough(r, bits); ++round) {
    if (round < 8 && newton_step(r, bits)) continue;
    for (int k = 0; k < 4; ++k)
      if (auto m = bisect(r)) {
        if (exact) *exact = *m;
        r.lo = *m;
        r.hi = *m;
        return;
      }
  }
}

int sign_at(const QPoly& g, const RealRoot& root) {
  const int dg = degree(g);
  if (dg < 0) return 0;
  if (dg == 0) return sgn(g[0]);
  RealRoot r = root;
  bool zero_tested = false;
  for (int it = 0;; ++it) {
    mpq_class lo, hi;
    range_of(g, r, lo, hi);
    if (sgn(lo) > 0) return 1;
    if (sgn(hi) < 0) return -1;
    if (!zero_tested && it >= 2) {
      zero_tested = true;
      const QPoly G = gcd(r.poly, g);
      if (degree(G) >= 1 && sgn(eval(G, r.lo)) * sgn(eval(G, r.hi)) < 0) return 0;
    }
    if (auto m = bisect(r)) return sgn(eval(g, *m));
  }
}

int compare_root(const RealRoot& r, const QuadNum& x) {
  if (compare(x, QuadNum(r.lo)) <= 0) return 1;
  if (compare(x, QuadNum(r.hi)) >= 0) return -1;
  const int s = sign(eval(r.poly, x));
  if (s == 0) return 0;
  return s == r.sign_lo ? 1 : -1;
}

int compare_roots(const RealRoot& a0, const RealRoot& b0) {
  RealRoot a = a0, b = b0;
  bool zero_tested = false;
  for (int it = 0;; ++it) {
    if (a.hi <= b.lo) return -1;
    if (b.hi <= a.lo) return 1;
    if (!zero_tested && it >= 2) {
      zero_tested = true;
      const QPoly G = gcd(a.poly, b.poly);
      if (degree(G) >= 1) {
        const mpq_class lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
        // G divides both; its values at the ends (ends of a.poly's or b.poly's interval) are not 0
        if (sgn(eval(G, lo)) * sgn(eval(G, hi)) < 0) return 0;
      }
    }
    if (auto m = bisect(a)) return -compare_root(b, QuadNum(*m));
    if (auto m = bisect(b)) return compare_root(a, QuadNum(*m));
  }
}

QuadNum on_root(const std::shared_ptr<const RealRoot>& r, QPoly g) {
  trim(g);
  if (degree(g) <= 0) return QuadNum(g.empty() ? mpq_class(0) : g[0]);
  QuadNum x;
  x.root = r;
  x.c = std::move(g);
  return x;
}

QPoly characteristic(const QPoly& g0, const QPoly& P0) {
  QPoly P = P0;
  trim(P);
  const int n = degree(P);
  // M: column j = g·x^j mod P, in the basis 1, x, …, x^(n−1)
  const std::size_t nn = std::size_t(n);
  std::vector<std::vector<mpq_class>> M(nn, std::vector<mpq_class>(nn));
  QPoly col = remainder(g0, P);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) M[std::size_t(i)][std::size_t(j)] = std::size_t(i) < col.size() ? col[std::size_t(i)] : mpq_class(0);
    col = remainder(mul(col, QPoly{0, 1}), P);
  }
  // Faddeev–LeVerrier: M_1 = M, c_{n−1} = −tr M; M_k = M·(M_{k−1} + c_{n−k+1}·I), c_{n−k} = −tr(M_k)/k
  QPoly c(std::size_t(n + 1));
  c[std::size_t(n)] = 1;
  std::vector<std::vector<mpq_class>> A = M;
  for (int k = 1; k <= n; ++k) {
    if (k > 1) {
      std::vector<std::vector<mpq_class>> B = A;
      for (int i = 0; i < n; ++i) B[std::size_t(i)][std::size_t(i)] += c[std::size_t(n - k + 1)];
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          mpq_class v = 0;
          for (int l = 0; l < n; ++l) v += M[std::size_t(i)][std::size_t(l)] * B[std::size_t(l)][std::size_t(j)];
          A[std::size_t(i)][std::size_t(j)] = v;
        }
    }
    mpq_class tr = 0;
    for (int i = 0; i < n; ++i) tr += A[std::size_t(i)][std::size_t(i)];
    c[std::size_t(n - k)] = -tr / k;
  }
  return c;
}

QuadNum as_own_root(const QuadNum& x) {
  if (!x.root) return x;
  QPoly Q = characteristic(x.c, x.root->poly);
  // the square-free part Q / gcd(Q, Q')
  const QPoly G = gcd(Q, derivative(Q));
  if (degree(G) > 0) {
    // exact division by G
    QPoly q, rem = Q;
    const int dg = degree(G);
    q.assign(std::size_t(degree(rem) - dg + 1), 0);
    while (degree(rem) >= dg) {
      const int dr = degree(rem);
      const mpq_class f = rem[std::size_t(dr)] / G[std::size_t(dg)];
      q[std::size_t(dr - dg)] = f;
      for (int k = 0; k <= dg; ++k) rem[std::size_t(dr - dg + k)] -= f * G[std::size_t(k)];
      trim(rem);
    }
    Q = q;
  }
  const std::vector<IsolatedRoot> iso = isolate_real_roots(Q);
  RealRoot r = *x.root;
  for (long bits = 16;; bits *= 2) {
    std::optional<mpq_class> exact;
    refine(r, bits, &exact);
    mpq_class lo, hi;
    if (exact) lo = hi = eval(x.c, *exact);
    else range_of(x.c, r, lo, hi);
    const IsolatedRoot* hit = nullptr;
    int meets = 0;
    for (const IsolatedRoot& j : iso)
      if (!(j.hi < lo) && !(hi < j.lo)) {
        ++meets;
        hit = &j;
      }
    if (meets == 1) {
      if (hit->lo == hit->hi) return QuadNum(hit->lo);
      // x's own enclosure inside the open isolating interval, where Q changes sign (x is
      // its only root there, simple): that interval isolates x
      if (lo > hit->lo && hi < hit->hi && sgn(eval(Q, lo)) * sgn(eval(Q, hi)) < 0)
        return on_root(make_root(Q, lo, hi), QPoly{0, 1});
    }
    if (meets == 0 || bits > (1L << 20)) throw std::logic_error("as_own_root: no isolating interval holds the number");
  }
}

int sign_algebraic(const QuadNum& x) { return sign_at(x.c, *x.root); }

int compare_algebraic(const QuadNum& a, const QuadNum& b) {
  if (a.root && b.root && a.root == b.root) return sign_at(add(a.c, scale(b.c, -1)), *a.root);
  if (a.root && !b.root) {
    if (b.is_rational()) {
      QPoly g = a.c;
      if (g.empty()) g.resize(1);
      g[0] -= b.p;
      return sign_at(g, *a.root);
    }
    if (!affine_form(a)) return compare_algebraic(as_own_root(a), b);
    // c0 + c1·θ − b = c1·(θ − (b − c0)/c1)
    const mpq_class& c0 = a.c[0];
    const mpq_class& c1 = a.c[1];
    const QuadNum x((b.p - c0) / c1, b.q / c1, b.d);
    return sgn(c1) * compare_root(*a.root, x);
  }
  if (!a.root) return -compare_algebraic(b, a);
  if (!affine_form(a) || !affine_form(b)) {
    // first by enclosures (each polynomial's Taylor range over its root's narrowed
    // interval): distinct values separate after a few rounds; only a tie, or values closer
    // than 2^-200 relative, takes the characteristic polynomial
    RealRoot ra = *a.root, rb = *b.root;
    for (long bits = 32; bits <= 256; bits *= 2) {
      std::optional<mpq_class> ea, eb;
      refine(ra, bits, &ea);
      refine(rb, bits, &eb);
      mpq_class alo, ahi, blo, bhi;
      if (ea) alo = ahi = eval(a.c, *ea);
      else range_of(a.c, ra, alo, ahi);
      if (eb) blo = bhi = eval(b.c, *eb);
      else range_of(b.c, rb, blo, bhi);
      if (ahi < blo) return -1;
      if (bhi < alo) return 1;
      if (ea && eb) return cmp(alo, blo);
    }
  }
  if (!affine_form(a)) return compare_algebraic(as_own_root(a), b);
  if (!affine_form(b)) return compare_algebraic(a, as_own_root(b));
  return compare_roots(affine_root(a), affine_root(b));
}

double nearest_double_algebraic(const QuadNum& x) {
  if (sign_algebraic(x) == 0) return 0.0;
  RealRoot r = *x.root;
  const Enclose enclose = [&](long bits, mpq_class& lo, mpq_class& hi) {
    for (long extra = 8;; extra *= 2) {
      std::optional<mpq_class> exact;
      refine(r, bits + extra, &exact);
      if (exact) {
        lo = hi = eval(x.c, *exact);
        return;
      }
      range_of(x.c, r, lo, hi);
      mpq_class m = std::max(abs(lo), abs(hi));
      mpq_div_2exp(m.get_mpq_t(), m.get_mpq_t(), static_cast<unsigned long>(bits));
      if (hi - lo <= m && sgn(lo) == sgn(hi)) return;
    }
  };
  // against the interval enclose has narrowed: an affine c0 + c1·θ (t itself, a point's
  // coordinate) by one sign of P at (m − c0)/c1, anything else by sign_at from there
  const CompareTo compare_to = [&](const mpq_class& m) {
    if (x.c.size() == 2) return sgn(x.c[1]) * compare_root(r, QuadNum((m - x.c[0]) / x.c[1]));
    QPoly g = x.c;
    g[0] -= m;
    return sign_at(g, r);
  };
  return nearest_double(enclose, compare_to);
}

void approximate(mpfr_t out, const QuadNum& x) {
  // exactly 0 (sign_at decides it), else Horner at a working precision p raised until the
  // cancellation it suffers (the sum of the terms' magnitudes against the value) leaves the
  // output's precision intact: coefficients far larger than the value (a far-away origin's
  // 2^3000 cancelling to a unit normal's components) need p well above 256
  if (sign_at(x.c, *x.root) == 0) {
    mpfr_set_zero(out, 1);
    return;
  }
  const mpfr_prec_t target = mpfr_get_prec(out);
  RealRoot r = *x.root;
  for (mpfr_prec_t p = target + 64;; p *= 2) {
    std::optional<mpq_class> exact;
    refine(r, long(p) + 16, &exact);
    const mpq_class m = exact ? *exact : (r.lo + r.hi) / 2;
    mpfr_t t, c, v, mag, am;
    mpfr_inits2(p, t, c, v, mag, am, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_q(t, m.get_mpq_t(), MPFR_RNDN);
    mpfr_abs(am, t, MPFR_RNDN);
    mpfr_set_zero(v, 1);
    mpfr_set_zero(mag, 1);
    for (std::size_t k = x.c.size(); k-- > 0;) {
      mpfr_mul(v, v, t, MPFR_RNDN);
      mpfr_set_q(c, x.c[k].get_mpq_t(), MPFR_RNDN);
      mpfr_add(v, v, c, MPFR_RNDN);
      mpfr_mul(mag, mag, am, MPFR_RNDN);
      mpfr_abs(c, c, MPFR_RNDN);
      mpfr_add(mag, mag, c, MPFR_RNDN);
    }
    const bool enough = !mpfr_zero_p(v) && mpfr_get_exp(mag) - mpfr_get_exp(v) < long(p) - long(target) - 16;
    if (enough || p > (mpfr_prec_t(1) << 22)) mpfr_set(out, v, MPFR_RNDN);
    mpfr_clears(t, c, v, mag, am, static_cast<mpfr_ptr>(nullptr));
    if (enough || p > (mpfr_prec_t(1) << 22)) return;
  }
}

}  // namespace raycert::exact
