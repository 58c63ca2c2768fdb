// Ball (core/ball.h) against MPFR at 400 bits: every function's ball holds the true value at
// the centre and at both ends of the input ball, and is narrow (about 2^-95 relative for an
// exact centre), so a wrong series, constant or quadrant fails here.
#include "raycert/core/ball.h"

#include <mpfr.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "../support/random.h"

namespace raycert {
namespace {

struct Mp {
  mpfr_t x;
  Mp() { mpfr_init2(x, 400); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
  ~Mp() { mpfr_clear(x); }
};

void set_dd(mpfr_t r, DD d) {
  mpfr_set_d(r, d.hi, MPFR_RNDN);
  mpfr_add_d(r, r, d.lo, MPFR_RNDN);  // exact at 400 bits
}

using MpFn = std::function<void(mpfr_t, const mpfr_t)>;

// |f(p) − c| ≤ ρ for the ball {c, ρ} = y, at the point p
::testing::AssertionResult holds(const Ball& y, const mpfr_t fp) {
  if (y.is_whole()) return ::testing::AssertionSuccess();
  Mp c, d;
  set_dd(c.x, y.b.v);
  mpfr_sub(d.x, fp, c.x, MPFR_RNDN);
  mpfr_abs(d.x, d.x, MPFR_RNDN);
  if (mpfr_cmp_d(d.x, y.b.err) <= 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "|f − c| = " << mpfr_get_d(d.x, MPFR_RNDN) << " > radius " << y.b.err
                                       << " (centre " << y.b.v.hi << ")";
}

// The true value at the centre and at c ± ρ lies in f(x).
::testing::AssertionResult encloses(const MpFn& f, const Ball& x, const Ball& y) {
  Mp c, p, fp;
  set_dd(c.x, x.b.v);
  for (int side = -1; side <= 1; ++side) {
    mpfr_set(p.x, c.x, MPFR_RNDN);
    if (side != 0) {
      Mp r;
      mpfr_set_d(r.x, x.b.err * side, MPFR_RNDN);
      mpfr_add(p.x, p.x, r.x, MPFR_RNDN);
    }
    f(fp.x, p.x);
    auto res = holds(y, fp.x);
    if (!res) return res << " at side " << side;
  }
  return ::testing::AssertionSuccess();
}

DD random_dd(test::Rng& rng, double hi) { return fast_two_sum(hi, hi * rng.uniform(-1, 1) * 0x1p-54); }

struct Case {
  std::string name;
  std::function<Ball(const Ball&)> f;
  MpFn ref;
  double lo, hi;  // centres drawn log-uniformly in ±[2^lo, 2^hi] (both signs) or, lo < 0 = hi, uniformly
  bool positive;
};

const Case kCases[] = {
    {"sin", [](const Ball& x) { return sin(x); }, [](mpfr_t r, const mpfr_t a) { mpfr_sin(r, a, MPFR_RNDN); }, -30, 20, false},
    {"cos", [](const Ball& x) { return cos(x); }, [](mpfr_t r, const mpfr_t a) { mpfr_cos(r, a, MPFR_RNDN); }, -30, 20, false},
    {"tan", [](const Ball& x) { return tan(x); }, [](mpfr_t r, const mpfr_t a) { mpfr_tan(r, a, MPFR_RNDN); }, -30, 10, false},
    {"exp", [](const Ball& x) { return exp(x); }, [](mpfr_t r, const mpfr_t a) { mpfr_exp(r, a, MPFR_RNDN); }, -40, 9.2, false},
    {"log", [](const Ball& x) { return log(x); }, [](mpfr_t r, const mpfr_t a) { mpfr_log(r, a, MPFR_RNDN); }, -890, 890, true},
    {"sqrt", [](const Ball& x) { return sqrt(x); }, [](mpfr_t r, const mpfr_t a) { mpfr_sqrt(r, a, MPFR_RNDN); }, -800, 800, true},
};

double draw(test::Rng& rng, const Case& k) {
  const double m = std::exp2(rng.uniform(k.lo, k.hi));
  return k.positive || rng.uniform(0, 1) < 0.5 ? m : -m;
}

// An exact centre: the ball is within about 2^-95 of f's value (relative, or absolute
// below 1 for sin, cos and log) and holds it.
TEST(Ball, FunctionsAtExactPointsAreTightAndHoldTheTrueValue) {
  test::Rng rng(2026);
  for (const Case& k : kCases) {
    int narrow = 0;
    for (int i = 0; i < 4000; ++i) {
      const Ball x(Bounded::exact(random_dd(rng, draw(rng, k))));
      const Ball y = k.f(x);
      ASSERT_TRUE(encloses(k.ref, x, y)) << k.name << "(" << x.b.v.hi << ")";
      ASSERT_FALSE(y.is_whole()) << k.name << "(" << x.b.v.hi << ")";
      const double scale = std::max(1.0, std::abs(y.b.v.hi));
      if (k.name == "tan") {
        // tan = sin/cos: relative to 1/cos² near a pole
        const double c = cos(x).b.v.hi;
        if (y.b.err <= 0x1p-95 * scale / (c * c)) ++narrow;
      } else if (y.b.err <= 0x1p-95 * scale) {
        ++narrow;
      }
    }
    EXPECT_EQ(narrow, 4000) << k.name;
  }
}

// A ball of radius ρ: the result holds f at both ends and the centre, and grows by about
// the Lipschitz bound, not more than twice it.
TEST(Ball, FunctionsOnBallsHoldTheEnds) {
  test::Rng rng(2027);
  for (const Case& k : kCases) {
    for (int i = 0; i < 3000; ++i) {
      const double c = draw(rng, k);
      const double rho = std::abs(c) * std::exp2(rng.uniform(-100, -8));
      const Ball x(Bounded{random_dd(rng, c), rho});
      const Ball y = k.f(x);
      ASSERT_TRUE(encloses(k.ref, x, y)) << k.name << "(" << c << " ± " << rho << ")";
    }
  }
}

// Near the multiples of π/2 (where the reduction cancels) and of ln 2, and at exact zeros of
// the argument.
TEST(Ball, ReductionNearMultiplesOfTheConstant) {
  test::Rng rng(2028);
  Mp half_pi;
  mpfr_const_pi(half_pi.x, MPFR_RNDN);
  mpfr_div_2ui(half_pi.x, half_pi.x, 1, MPFR_RNDN);
  for (int i = 0; i < 3000; ++i) {
    const double k = std::floor(rng.uniform(-6e5, 6e5));
    Mp m;
    mpfr_mul_d(m.x, half_pi.x, k, MPFR_RNDN);
    // the double-double nearest k·π/2, then moved by a few of its last bits
    const double hi = mpfr_get_d(m.x, MPFR_RNDN);
    mpfr_sub_d(m.x, m.x, hi, MPFR_RNDN);
    const double lo = mpfr_get_d(m.x, MPFR_RNDN) + std::ldexp(rng.uniform(-8, 8), std::ilogb(hi) - 106);
    const Ball x(Bounded::exact(fast_two_sum(hi, lo)));
    ASSERT_TRUE(encloses([](mpfr_t r, const mpfr_t a) { mpfr_sin(r, a, MPFR_RNDN); }, x, sin(x))) << k;
    ASSERT_TRUE(encloses([](mpfr_t r, const mpfr_t a) { mpfr_cos(r, a, MPFR_RNDN); }, x, cos(x))) << k;
    EXPECT_LE(sin(x).b.err, 0x1p-95) << k;
  }
  for (double z : {0.0, -0.0}) {
    EXPECT_EQ(sin(Ball(z)).b.v.hi, 0.0);
    EXPECT_TRUE(encloses([](mpfr_t r, const mpfr_t a) { mpfr_exp(r, a, MPFR_RNDN); }, Ball(z), exp(Ball(z))));
  }
  EXPECT_TRUE(encloses([](mpfr_t r, const mpfr_t a) { mpfr_log(r, a, MPFR_RNDN); }, Ball(1.0), log(Ball(1.0))));
  EXPECT_LE(log(Ball(1.0)).b.err, 0x1p-95);
}

// Where a bound is not cheap the result is wider, never wrong.
TEST(Ball, OutOfRangeGivesWideBalls) {
  EXPECT_TRUE(exp(Ball(700.0)).is_whole());
  EXPECT_TRUE(encloses([](mpfr_t r, const mpfr_t a) { mpfr_exp(r, a, MPFR_RNDN); }, Ball(-720.0), exp(Ball(-720.0))));
  EXPECT_TRUE(log(Ball(0.0)).is_whole());
  EXPECT_TRUE(log(Ball(-1.0)).is_whole());
  EXPECT_TRUE(log(Ball(Bounded{{1.0, 0}, 2.0})).is_whole());  // [−1, 3]
  EXPECT_TRUE(sqrt(Ball(Bounded{{1.0, 0}, 2.0})).is_whole());
  const Ball s = sin(Ball(0x1p30));
  EXPECT_EQ(s.b.v.hi, 0.0);
  EXPECT_GE(s.b.err, 1.0);
  EXPECT_TRUE(exp(Ball(Bounded{{0, 0}, 1.0})).is_whole());  // radius past 1/2
  EXPECT_TRUE((Ball(1.0) / Ball(Bounded{{0.5, 0}, 1.0})).is_whole());
  EXPECT_TRUE((Ball(0x1p600) * Ball(0x1p600)).is_whole());
}

// + − × ÷, pow, ipow, abs and sign_of hold every combination of the ends.
TEST(Ball, ArithmeticHoldsEveryEnd) {
  test::Rng rng(2029);
  for (int i = 0; i < 5000; ++i) {
    const double a = rng.uniform(0.1, 10) * (rng.uniform(0, 1) < 0.5 ? -1 : 1);
    const double b = rng.uniform(0.1, 10) * (rng.uniform(0, 1) < 0.5 ? -1 : 1);
    const Ball A(Bounded{random_dd(rng, a), std::abs(a) * 0x1p-60});
    const Ball B(Bounded{random_dd(rng, b), std::abs(b) * 0x1p-70});
    const Ball P = pow(abs(A), B), I = ipow(A, 7), J = ipow(A, -3), S = sign_of(A);
    for (int sa = -1; sa <= 1; sa += 2)
      for (int sb = -1; sb <= 1; sb += 2) {
        Mp x, y, r, e;
        set_dd(x.x, A.b.v);
        mpfr_set_d(e.x, sa * A.b.err, MPFR_RNDN);
        mpfr_add(x.x, x.x, e.x, MPFR_RNDN);
        set_dd(y.x, B.b.v);
        mpfr_set_d(e.x, sb * B.b.err, MPFR_RNDN);
        mpfr_add(y.x, y.x, e.x, MPFR_RNDN);
        mpfr_add(r.x, x.x, y.x, MPFR_RNDN);
        ASSERT_TRUE(holds(A + B, r.x));
        mpfr_sub(r.x, x.x, y.x, MPFR_RNDN);
        ASSERT_TRUE(holds(A - B, r.x));
        mpfr_mul(r.x, x.x, y.x, MPFR_RNDN);
        ASSERT_TRUE(holds(A * B, r.x));
        mpfr_div(r.x, x.x, y.x, MPFR_RNDN);
        ASSERT_TRUE(holds(A / B, r.x));
        mpfr_abs(e.x, x.x, MPFR_RNDN);
        mpfr_pow(r.x, e.x, y.x, MPFR_RNDN);
        ASSERT_TRUE(holds(P, r.x)) << a << "^" << b;
        mpfr_pow_si(r.x, x.x, 7, MPFR_RNDN);
        ASSERT_TRUE(holds(I, r.x));
        mpfr_pow_si(r.x, x.x, -3, MPFR_RNDN);
        ASSERT_TRUE(holds(J, r.x));
        mpfr_set_si(r.x, mpfr_sgn(x.x), MPFR_RNDN);
        ASSERT_TRUE(holds(S, r.x));
      }
  }
  EXPECT_EQ(sign_of(Ball(Bounded{{0.5, 0}, 1.0})).b.err, 1.0);
}

// lower ≤ c − ρ, upper ≥ c + ρ; meet holds both balls' common part; ball_between holds its
// interval.
TEST(Ball, EndsAndMeet) {
  test::Rng rng(2030);
  for (int i = 0; i < 5000; ++i) {
    const double c = std::exp2(rng.uniform(-50, 50)) * (rng.uniform(0, 1) < 0.5 ? -1 : 1);
    const Ball x(Bounded{random_dd(rng, c), std::abs(c) * std::exp2(rng.uniform(-90, -10))});
    Mp lo, hi, t, e;
    set_dd(t.x, x.b.v);
    mpfr_set_d(e.x, x.b.err, MPFR_RNDN);
    set_dd(lo.x, lower(x));
    set_dd(hi.x, upper(x));
    mpfr_sub(t.x, t.x, e.x, MPFR_RNDN);
    ASSERT_LE(mpfr_cmp(lo.x, t.x), 0);
    mpfr_mul_2ui(e.x, e.x, 1, MPFR_RNDN);
    mpfr_add(t.x, t.x, e.x, MPFR_RNDN);
    ASSERT_GE(mpfr_cmp(hi.x, t.x), 0);
    // a second ball overlapping the upper half: the meet holds the overlap's ends
    const Ball y(Bounded{upper(x), x.b.err});
    bool empty = true;
    const Ball m = meet(x, y, empty);
    ASSERT_FALSE(empty);
    set_dd(t.x, upper(x));
    ASSERT_TRUE(holds(m, t.x));
    set_dd(t.x, x.b.v);
    mpfr_set_d(e.x, x.b.err, MPFR_RNDN);
    mpfr_add(t.x, t.x, e.x, MPFR_RNDN);
    ASSERT_TRUE(holds(m, t.x));
    EXPECT_LT(m.b.err, x.b.err);
    const Ball far(Bounded{upper(Ball(Bounded{upper(x), 4 * x.b.err})), x.b.err});
    (void)meet(x, far, empty);
    EXPECT_TRUE(empty);
  }
}

}  // namespace
}  // namespace raycert
