// The functions of ball.h: method and bounds in its header comment.
#include "raycert/core/ball.h"

#include <array>
#include <cmath>

namespace raycert {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// ln 2 and π/2 as sums of three doubles, each within 2^-163 of the real constant (the
// digits from MPFR at 400 bits); their products by an integer k are exact by TwoProduct.
constexpr std::array<double, 3> kLn2 = {0x1.62e42fefa39efp-1, 0x1.abc9e3b39803fp-56, 0x1.7b57a079a1934p-111};
constexpr std::array<double, 3> kHalfPi = {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54, -0x1.f1976b7ed8fbcp-110};
constexpr double kConstantErr = 0x1p-163;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;    // near 1/ln 2: only picks k
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;  // near 2/π: only picks k

// |x| ≤ mag(x) (an upper bound of every point of the ball)
double reach(const Bounded& x) { return (x.mag() + x.err) * (1 + 0x1p-50); }

Bounded with_err(Bounded x, double extra) {
  x.err = (x.err + extra) * (1 + 0x1p-50);
  return x;
}

// 1/n! for n = 0 … 30, each a Bounded: c_n = c_{n−1}/n in Bounded arithmetic.
const std::array<Bounded, 31>& inverse_factorials() {
  static const std::array<Bounded, 31> c = [] {
    std::array<Bounded, 31> r;
    r[0] = Bounded::exact(1.0);
    for (int n = 1; n <= 30; ++n) r[std::size_t(n)] = r[std::size_t(n - 1)] / Bounded::exact(double(n));
    return r;
  }();
  return c;
}

// x − k·C for the constant C (three doubles), with C's own error.
Bounded reduce(DD x, double k, const std::array<double, 3>& C) {
  Bounded r = Bounded::exact(x);
  for (double c : C) r = r - Bounded::exact(two_prod(k, c));
  return with_err(r, std::abs(k) * kConstantErr);
}

// e^c at a double-double point.
Bounded exp_at(DD c) {
  if (c.hi < -700) return {{0, 0}, 0x1p-1000};  // 0 < e^c < e^-700 < 2^-1009
  if (!(c.hi < 620)) return {{0, 0}, kInfinity};
  // c = k·ln 2 + r, |r| ≤ 0.35; s = r/256; e^s − 1 by Taylor to s^11; then eight times
  // p ← 2p + p² (e^{2s} − 1 from e^s − 1), which keeps p's relative accuracy
  const double k = std::nearbyint(c.hi * kInvLn2);
  const Bounded s = reduce(c, k, kLn2) * 0x1p-8;
  const double smax = reach(s);
  if (!(smax <= 0x1p-8)) return {{0, 0}, kInfinity};
  const auto& f = inverse_factorials();
  Bounded p = f[11];
  for (int n = 10; n >= 1; --n) p = p * s + f[std::size_t(n)];
  p = p * s;
  // Lagrange: |e^s − 1 − Σ_{n≤11} s^n/n!| ≤ e^|s|·|s|^12/12! ≤ 2·smax^12/12!
  double rem = 2 * f[12].mag();
  for (int n = 0; n < 12; ++n) rem *= smax;
  p = with_err(p, rem * 2);
  for (int i = 0; i < 8; ++i) p = p * 2.0 + p * p;
  return (Bounded::exact(1.0) + p) * std::ldexp(1.0, int(k));
}

// sin and cos at a double-double point, |c| ≤ 2^20.
struct SinCos {
  Bounded s, c;
};
SinCos sincos_at(DD c) {
  const Bounded unit{{0, 0}, 1.0};
  if (!(std::abs(c.hi) <= 0x1p20)) return {unit, unit};
  // c = k·π/2 + r, |r| ≤ π/4 (a little more where k was picked in double)
  const double k = std::nearbyint(c.hi * kTwoOverPi);
  const Bounded r = reduce(c, k, kHalfPi);
  const double rmax = reach(r);
  if (!(rmax <= 0.8)) return {unit, unit};
  const auto& f = inverse_factorials();
  const Bounded z = r * r;
  // sin r = r·Σ_j (−1)^j z^j/(2j+1)!, j ≤ 13 (to r^27); cos r = Σ_j (−1)^j z^j/(2j)!, j ≤ 14
  Bounded sp = f[27];
  // (Horner with a subtraction at each step gives the alternating signs)
  for (int j = 12; j >= 0; --j) sp = f[std::size_t(2 * j + 1)] - z * sp;
  Bounded cp = f[28];
  for (int j = 13; j >= 0; --j) cp = f[std::size_t(2 * j)] - z * cp;
  // Lagrange remainders (|sin⁽ⁿ⁾|, |cos⁽ⁿ⁾| ≤ 1): rmax^29/29! and rmax^30/30!, both < 2^-110
  // for rmax ≤ 0.8
  Bounded S = with_err(r * sp, 0x1p-110), C = with_err(cp, 0x1p-110);
  long q = std::lround(std::fmod(k, 4.0));
  if (q < 0) q += 4;
  switch (q) {
    case 0: return {S, C};
    case 1: return {C, -S};
    case 2: return {-S, -C};
    default: return {-C, S};
  }
}

// log at a double-double point c > 0 (2^-900 ≤ c ≤ 2^900).
Bounded log_at(DD c) {
  if (!(c.hi >= 0x1p-900 && c.hi <= 0x1p900)) return {{0, 0}, kInfinity};
  // c = 2^e·m, m in [√½, √2); log m = y0 + log1p(w) with w = m·e^{−y0} − 1, y0 ≈ log m
  int e = 0;
  const double fr = std::frexp(c.hi, &e);
  if (fr < 0.7071067811865476) --e;
  const Bounded m = Bounded::exact(c) * std::ldexp(1.0, -e);
  const double y0 = std::log(m.v.hi);
  const Bounded w = m * exp_at(DD{-y0, 0}) - Bounded::exact(1.0);
  const double wmax = reach(w);
  if (!(wmax <= 0x1p-20)) return {{0, 0}, kInfinity};
  Bounded y = Bounded::exact(y0) + w;
  y = with_err(y, 2 * wmax * wmax);
  const double de = double(e);
  Bounded ln = Bounded::exact(0.0);
  for (double l : kLn2) ln = ln + Bounded::exact(two_prod(de, l));
  return with_err(ln, std::abs(de) * kConstantErr) + y;
}

}  // namespace

Ball sin(const Ball& x) {
  if (x.is_whole()) return Ball(Bounded{{0, 0}, 1.0});
  return Ball(with_err(sincos_at(x.b.v).s, x.b.err));
}

Ball cos(const Ball& x) {
  if (x.is_whole()) return Ball(Bounded{{0, 0}, 1.0});
  return Ball(with_err(sincos_at(x.b.v).c, x.b.err));
}

Ball tan(const Ball& x) {
  if (x.is_whole()) return Ball::whole();
  const SinCos sc = sincos_at(x.b.v);
  return Ball(with_err(sc.s, x.b.err)) / Ball(with_err(sc.c, x.b.err));
}

Ball exp(const Ball& x) {
  const double rho = x.b.err;
  if (x.is_whole() || !(rho <= 0.5)) return Ball::whole();
  const Bounded e = exp_at(x.b.v);
  return Ball(with_err(e, reach(e) * rho * (1 + rho)));
}

Ball log(const Ball& x) {
  if (x.is_whole()) return Ball::whole();
  // ℓ ≤ every point of the ball
  const double l = (x.b.v.hi - std::abs(x.b.v.lo) - x.b.err) * (1 - 0x1p-50);
  if (!(l > 0)) return Ball::whole();
  const Bounded y = log_at(x.b.v);
  return Ball(with_err(y, x.b.err / l * (1 + 0x1p-50)));
}

Ball sqrt(const Ball& x) {
  if (x.is_whole()) return Ball::whole();
  return Ball(raycert::sqrt(x.b));  // whole() unless certainly positive (dd.h)
}

Ball abs(const Ball& x) {
  if (x.b.v.hi < 0) return -x;
  return x;
}

Ball pow(const Ball& x, const Ball& y) { return exp(y * log(x)); }

Ball sign_of(const Ball& x) {
  const int s = x.sign();
  if (s != 0) return Ball(double(s));
  return Ball(Bounded{{0, 0}, 1.0});
}

// c − ρ rounded down: dd_sub(c, E) is within 3u²·(|c| + E) of c − E, which E's margin
// over ρ covers.
DD lower(const Ball& x) {
  const double E = (x.b.err + 8 * detail::u2 * x.b.mag()) * (1 + 0x1p-40) + detail::eta;
  return dd_sub(x.b.v, DD{E, 0});
}

DD upper(const Ball& x) {
  const double E = (x.b.err + 8 * detail::u2 * x.b.mag()) * (1 + 0x1p-40) + detail::eta;
  return dd_add(x.b.v, DD{E, 0});
}

namespace {
// sign of a − b: dd_add's relative error is below 1, so the sign is exact (away from
// underflow; near it a wrong answer only widens meet)
int compare(DD a, DD b) {
  const DD d = dd_sub(a, b);
  return d.hi > 0 ? 1 : d.hi < 0 ? -1 : 0;
}
double reach_of(DD d) { return (std::abs(d.hi) + std::abs(d.lo)) * (1 + 0x1p-50) + detail::eta; }
}  // namespace

Ball ball_between(DD lo, DD hi) {
  DD c = dd_add(lo, hi);
  c = {c.hi * 0.5, c.lo * 0.5};
  const double r = std::max(reach_of(dd_sub(hi, c)), reach_of(dd_sub(c, lo)));
  return Ball(Bounded{c, r});
}

Ball meet(const Ball& x, const Ball& y, bool& empty) {
  empty = false;
  if (x.is_whole()) return y;
  if (y.is_whole()) return x;
  const DD xl = lower(x), xh = upper(x), yl = lower(y), yh = upper(y);
  const DD l = compare(xl, yl) >= 0 ? xl : yl;
  const DD h = compare(xh, yh) <= 0 ? xh : yh;
  if (compare(l, h) > 0) {
    empty = true;
    return Ball::whole();
  }
  return ball_between(l, h);
}

}  // namespace raycert
