#include "raycert/exact/qfield.h"

#include <mpfr.h>

#include "raycert/exact/algebraic.h"
#include "raycert/exact/rounding.h"

namespace raycert::exact {
namespace {

// sign(a + b·√d) for rationals, d ≥ 0: the two terms' signs when they agree; else the
// larger magnitude, compared as squares (a² against b²·d).
int sign_ab(const mpq_class& a, const mpq_class& b, const mpq_class& d) {
  const int sa = sgn(a);
  const int sb = sgn(d) == 0 ? 0 : sgn(b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  const int c = cmp(a * a, b * b * d);  // |a| against |b|·√d
  return c > 0 ? sa : (c < 0 ? sb : 0);
}

}  // namespace

int sign(const QuadNum& x) { return x.root ? sign_algebraic(x) : sign_ab(x.p, x.q, x.d); }

int compare(const QuadNum& a, const QuadNum& b) {
  if (a.root || b.root) return compare_algebraic(a, b);
  const mpq_class u = a.p - b.p;
  if (b.is_rational()) return sign_ab(u, a.q, a.d);
  if (a.is_rational()) return -sign_ab(-u, b.q, b.d);
  if (a.d == b.d) return sign_ab(u, a.q - b.q, a.d);
  // sign(X − Y) with X = u + a.q·√a.d and Y = b.q·√b.d
  const int sx = sign_ab(u, a.q, a.d);
  const int sy = sgn(b.q);
  if (sx != sy) return sx > sy ? 1 : -1;
  if (sx == 0) return 0;
  // same sign: compare the squares, X² − Y² = (u² + a.q²·a.d − b.q²·b.d) + 2·u·a.q·√a.d
  const int s2 = sign_ab(u * u + a.q * a.q * a.d - b.q * b.q * b.d, 2 * u * a.q, a.d);
  return sx > 0 ? s2 : -s2;
}

int compare(const QuadNum& a, const mpq_class& b) { return compare(a, QuadNum::rational(b)); }

QuadNum affine(const mpq_class& a, const mpq_class& b, const QuadNum& x) {
  if (x.root) {
    QPoly c = scale(x.c, b);
    if (c.empty()) c.resize(1);
    c[0] += a;
    return on_root(x.root, std::move(c));
  }
  return {a + b * x.p, b * x.q, x.d};
}

double nearest_double(const QuadNum& x) {
  if (x.root) return nearest_double_algebraic(x);
  if (x.is_rational()) return nearest_double(x.p);
  const Enclose enclose = [&](long bits, mpq_class& lo, mpq_class& hi) {
    mpfr_t s_lo, s_hi, a, b;
    const mpfr_prec_t prec = bits + 64;
    mpfr_inits2(prec, s_lo, s_hi, a, b, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_q(s_lo, x.d.get_mpq_t(), MPFR_RNDD);
    mpfr_sqrt(s_lo, s_lo, MPFR_RNDD);
    mpfr_set_q(s_hi, x.d.get_mpq_t(), MPFR_RNDU);
    mpfr_sqrt(s_hi, s_hi, MPFR_RNDU);
    // q·√d: q > 0 keeps the order of the ends, q < 0 swaps them
    mpfr_t qq;
    mpfr_init2(qq, prec);
    const bool neg = sgn(x.q) < 0;
    // lower end: p + q·(neg ? s_hi : s_lo), rounded down; upper: the other, rounded up
    mpfr_set_q(qq, x.q.get_mpq_t(), MPFR_RNDD);
    mpfr_mul(a, neg ? s_hi : s_lo, qq, MPFR_RNDD);
    mpfr_set_q(qq, x.q.get_mpq_t(), MPFR_RNDU);
    mpfr_mul(b, neg ? s_lo : s_hi, qq, MPFR_RNDU);
    mpfr_t pp;
    mpfr_init2(pp, prec);
    mpfr_set_q(pp, x.p.get_mpq_t(), MPFR_RNDD);
    mpfr_add(a, a, pp, MPFR_RNDD);
    mpfr_set_q(pp, x.p.get_mpq_t(), MPFR_RNDU);
    mpfr_add(b, b, pp, MPFR_RNDU);
    mpfr_get_q(lo.get_mpq_t(), a);
    mpfr_get_q(hi.get_mpq_t(), b);
    mpfr_clears(s_lo, s_hi, a, b, qq, pp, static_cast<mpfr_ptr>(nullptr));
  };
  const CompareTo compare_to = [&](const mpq_class& m) { return compare(x, m); };
  return nearest_double(enclose, compare_to);
}

}  // namespace raycert::exact
