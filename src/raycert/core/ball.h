// Balls of reals with a double-double centre: Ball {c, ρ} stands for every real x with
// |x − c| ≤ ρ. Certified's implicit tier narrows a root with them (interval Newton at about
// 100 bits, at a few times the cost of double intervals), before it would go to MPFI.
//
// The arithmetic is Bounded's (dd.h): each operation on balls returns a ball holding the
// result for every choice of reals in its inputs (Bounded's bounds hold for any exact value
// within err, so they are ball arithmetic). A ball whose |c| + ρ exceeds 2^900, or whose
// bound is not finite, becomes whole() (the reals), inside the range where dd.h's bounds hold.
//
// The functions (ball.cpp) evaluate f at the centre c in double-double, tracking every
// rounding in Bounded, and add two things by hand:
//  * the error of the method: the Taylor remainder (Lagrange's form), the error of the
//    double-double constants (ln 2 and π/2 carried as three doubles, each sum within 2^-163),
//    and for log the error of one Newton step, |log1p(w) − w| ≤ 2w² for |w| ≤ 1/2;
//  * the ball's radius ρ, through a Lipschitz bound on [c − ρ, c + ρ]: sin and cos move by at
//    most ρ, exp by at most e^c·(e^ρ − 1) ≤ e^c·ρ·(1 + ρ) (ρ ≤ 1/2), log by at most ρ/ℓ (ℓ a
//    lower bound of the ball, > 0).
// No libm result is trusted: std::log only picks a starting point whose error the Newton
// step's bound measures. Where a function cannot be bounded cheaply (|x| > 2^20 for sin and
// cos, an exp that overflows, a log or sqrt not certainly on positive reals, a radius past
// 1/2) the result is whole() or, for sin and cos, the ball [−1, 1]: wider, never wrong.
#pragma once

#include <cmath>
#include <limits>

#include "raycert/core/dd.h"
#include "raycert/core/dual.h"

namespace raycert {

struct Ball {
  Bounded b;  // centre b.v, radius b.err

  Ball() = default;                                  // exactly 0
  Ball(double x) : b(Bounded::exact(x)) {}           // NOLINT(google-explicit-constructor): a constant
  explicit Ball(const Bounded& x) : b(x) { guard(); }
  [[nodiscard]] static Ball whole() {
    Ball r;
    r.b.err = std::numeric_limits<double>::infinity();
    return r;
  }
  [[nodiscard]] bool is_whole() const { return !std::isfinite(b.err); }
  // the sign of every point (1 or −1), or 0 when the ball may hold 0 (or is whole)
  [[nodiscard]] int sign() const { return is_whole() ? 0 : b.sign(); }

 private:
  void guard() {
    if (!(b.mag() + b.err <= 0x1p900) || !std::isfinite(b.v.lo)) *this = whole();
  }
};

[[nodiscard]] inline Ball operator+(const Ball& a, const Ball& b) { return Ball(a.b + b.b); }
[[nodiscard]] inline Ball operator-(const Ball& a, const Ball& b) { return Ball(a.b - b.b); }
[[nodiscard]] inline Ball operator-(const Ball& a) { return Ball(-a.b); }
[[nodiscard]] inline Ball operator*(const Ball& a, const Ball& b) { return Ball(a.b * b.b); }
[[nodiscard]] inline Ball operator/(const Ball& a, const Ball& b) {
  if (b.sign() == 0) return Ball::whole();
  return Ball(a.b / b.b);
}

[[nodiscard]] Ball sin(const Ball& x);
[[nodiscard]] Ball cos(const Ball& x);
[[nodiscard]] Ball tan(const Ball& x);
[[nodiscard]] Ball exp(const Ball& x);
[[nodiscard]] Ball log(const Ball& x);
[[nodiscard]] Ball sqrt(const Ball& x);
[[nodiscard]] Ball abs(const Ball& x);
[[nodiscard]] Ball pow(const Ball& x, const Ball& y);  // exp(y·log x), x > 0
[[nodiscard]] inline Ball ipow(const Ball& x, int n) { return n == 0 ? Ball(1.0) : ipow_by_squaring(x, n); }
// sign(x) for |x|' (dual.h): ±1, or the ball [−1, 1] where x may be 0
[[nodiscard]] Ball sign_of(const Ball& x);

// Double-double bounds of a ball: lower(x) ≤ c − ρ and upper(x) ≥ c + ρ (not for whole()).
[[nodiscard]] DD lower(const Ball& x);
[[nodiscard]] DD upper(const Ball& x);
// The double nearest a double-double: hi + lo, rounded once (a DD from fast_two_sum).
[[nodiscard]] inline double nearest(DD x) { return x.hi + x.lo; }
// The ball [lo, hi] (lo ≤ hi), its centre near (lo + hi)/2.
[[nodiscard]] Ball ball_between(DD lo, DD hi);
// x ∩ y as a ball, or whole() with `empty` set when they are disjoint.
[[nodiscard]] Ball meet(const Ball& x, const Ball& y, bool& empty);
// The centre, as an exact ball (radius 0).
[[nodiscard]] inline Ball centre(const Ball& x) { return Ball(Bounded::exact(x.b.v)); }

}  // namespace raycert
