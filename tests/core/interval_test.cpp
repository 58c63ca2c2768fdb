// Interval arithmetic (core/interval.h). Every result encloses the true values: checked at
// the endpoints and at random points of random intervals against MPFR at 200 bits, on
// log-uniform magnitudes 10^±8 and on small intervals at the hard points (kπ/2 for sin,
// cos and tan, 0 for sqrt and log, the pole of 1/x). Results are as tight as the header
// promises, and no input, however hostile, yields a NaN endpoint.
#include "raycert/core/interval.h"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace raycert {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr double kNormMin = std::numeric_limits<double>::min();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint64_t kSeed = 20240611;

// A 200-bit MPFR number. The exponent range is widened once to the largest MPFR allows,
// so that no value of a double function overflows or underflows the reference.
class Mp {
 public:
  Mp() {
    static const bool widened = [] {
      mpfr_set_emin(mpfr_get_emin_min());
      mpfr_set_emax(mpfr_get_emax_max());
      return true;
    }();
    (void)widened;
    mpfr_init2(v_, 200);
  }
  ~Mp() { mpfr_clear(v_); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
  mpfr_ptr get() { return v_; }

 private:
  mpfr_t v_;
};

std::string show(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
std::string show(Interval x) { return "[" + show(x.lo) + ", " + show(x.hi) + "]"; }
std::string show(mpfr_srcptr v) {
  char b[80];
  mpfr_snprintf(b, sizeof b, "%.25Rg", v);
  return b;
}
std::string seed_note(std::uint64_t seed) { return "mt19937_64 seed " + std::to_string(seed); }

bool has_nan(Interval r) { return std::isnan(r.lo) || std::isnan(r.hi); }
// v ∈ [r.lo, r.hi], compared exactly in MPFR
bool inside(Interval r, mpfr_srcptr v) {
  return !has_nan(r) && !mpfr_nan_p(v) && mpfr_cmp_d(v, r.lo) >= 0 && mpfr_cmp_d(v, r.hi) <= 0;
}

Interval ordered(double a, double b) { return {std::min(a, b), std::max(a, b)}; }

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  double sign() { return integer(0, 1) ? 1.0 : -1.0; }
  double magnitude(double e0, double e1) { return std::pow(10.0, uniform(e0, e1)); }  // log-uniform
  double signed_magnitude(double e0, double e1) { return sign() * magnitude(e0, e1); }

  // endpoints of magnitude 10^[e0, e1]: a point, a narrow or a wide interval, or two
  // independent endpoints (often of opposite signs)
  Interval general(double e0 = -8, double e1 = 8) {
    const double c = signed_magnitude(e0, e1);
    switch (integer(0, 3)) {
      case 0: return {c, c};
      case 1: return ordered(c, c + sign() * std::abs(c) * magnitude(-16, -2));
      case 2: return ordered(c, signed_magnitude(e0, e1));
      default: return ordered(c, c + sign() * std::abs(c) * magnitude(-2, 1));
    }
  }
  // a small interval at c: offsets of relative size 10^[-16, -2] on either side
  Interval near(double c) {
    const double s = std::max(1.0, std::abs(c));
    const double a = c + sign() * s * magnitude(-16, -2);
    return integer(0, 3) == 0 ? Interval(a) : ordered(a, c + sign() * s * magnitude(-16, -2));
  }
  // at 0, down to subnormals: positive, negative, across, or with 0 as an endpoint
  Interval near_zero() {
    const double a = magnitude(-323, 0), b = magnitude(-323, 0);
    switch (integer(0, 5)) {
      case 0: return ordered(a, b);
      case 1: return ordered(-a, -b);
      case 2: return {-a, b};
      case 3: return {0.0, b};
      case 4: return {-a, 0.0};
      default: return {a, a};
    }
  }
  // finite endpoints, the midpoint and two random points of x
  std::vector<double> points(Interval x) {
    std::vector<double> p;
    if (x.is_empty()) return p;
    if (std::isfinite(x.lo)) p.push_back(x.lo);
    if (std::isfinite(x.hi)) p.push_back(x.hi);
    if (std::isfinite(x.mid())) p.push_back(x.mid());
    const double l = std::max(x.lo, -kMax), h = std::min(x.hi, kMax);
    for (int k = 0; k < 2; ++k) {
      const double t = uniform(0, 1), v = l * (1 - t) + h * t;
      if (std::isfinite(v)) p.push_back(std::clamp(v, l, h));
    }
    return p;
  }

 private:
  std::mt19937_64 rng_;
};

// f's reference at a 200-bit point; false where f is undefined.
using Ref1 = std::function<bool(mpfr_ptr, mpfr_srcptr)>;
using Ref2 = std::function<bool(mpfr_ptr, mpfr_srcptr, mpfr_srcptr)>;

// r = f(x) holds f(p) for every point p (doubles, or 200-bit values for the hard points).
testing::AssertionResult holds1(const char* name, const Ref1& ref, Interval x, Interval r,
                                const std::vector<double>& pts, mpfr_srcptr exact_point = nullptr) {
  if (has_nan(r)) return testing::AssertionFailure() << name << show(x) << " = " << show(r) << " has NaN";
  Mp a, v;
  for (std::size_t k = 0; k <= pts.size(); ++k) {
    if (k < pts.size()) {
      mpfr_set_d(a.get(), pts[k], MPFR_RNDN);
    } else if (exact_point) {
      mpfr_set(a.get(), exact_point, MPFR_RNDN);
    } else {
      break;
    }
    if (!ref(v.get(), a.get())) continue;
    if (!inside(r, v.get()))
      return testing::AssertionFailure() << name << show(x) << " = " << show(r) << " misses " << name << "("
                                         << show(a.get()) << ") = " << show(v.get());
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult holds2(const char* name, const Ref2& ref, Interval x, Interval y, Interval r,
                                const std::vector<double>& px, const std::vector<double>& py) {
  if (has_nan(r))
    return testing::AssertionFailure() << show(x) << name << show(y) << " = " << show(r) << " has NaN";
  Mp a, b, v;
  for (std::size_t i = 0; i < px.size(); ++i) {
    for (std::size_t j = 0; j < py.size(); ++j) {
      if (i != j && i >= 2 && j >= 2) continue;  // the corners, and random points in pairs
      mpfr_set_d(a.get(), px[i], MPFR_RNDN);
      mpfr_set_d(b.get(), py[j], MPFR_RNDN);
      if (!ref(v.get(), a.get(), b.get())) continue;
      if (!inside(r, v.get()))
        return testing::AssertionFailure() << show(x) << name << show(y) << " = " << show(r) << " misses "
                                           << show(px[i]) << name << show(py[j]) << " = " << show(v.get());
    }
  }
  return testing::AssertionSuccess();
}

constexpr mpfr_rnd_t N = MPFR_RNDN;
const Ref2 ref_add = [](mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b) { return mpfr_add(r, a, b, N), true; };
const Ref2 ref_sub = [](mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b) { return mpfr_sub(r, a, b, N), true; };
const Ref2 ref_mul = [](mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b) { return mpfr_mul(r, a, b, N), true; };
const Ref2 ref_div = [](mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b) {
  return !mpfr_zero_p(b) && (mpfr_div(r, a, b, N), true);
};
const Ref2 ref_pow = [](mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b) {
  return mpfr_sgn(a) > 0 && (mpfr_pow(r, a, b, N), true);
};
const Ref1 ref_neg = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_neg(r, a, N), true; };
const Ref1 ref_abs = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_abs(r, a, N), true; };
const Ref1 ref_sqr = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_sqr(r, a, N), true; };
const Ref1 ref_sqrt = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_sgn(a) >= 0 && (mpfr_sqrt(r, a, N), true); };
const Ref1 ref_exp = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_exp(r, a, N), true; };
const Ref1 ref_log = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_sgn(a) > 0 && (mpfr_log(r, a, N), true); };
const Ref1 ref_sin = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_sin(r, a, N), true; };
const Ref1 ref_cos = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_cos(r, a, N), true; };
const Ref1 ref_tan = [](mpfr_ptr r, mpfr_srcptr a) { return mpfr_tan(r, a, N), true; };
Ref1 ref_pown(int n) {
  return [n](mpfr_ptr r, mpfr_srcptr a) { return !(n < 0 && mpfr_zero_p(a)) && (mpfr_pow_si(r, a, n, N), true); };
}

struct Binary {
  const char* name;
  Interval (*f)(Interval, Interval);
  const Ref2* ref;
};
const Binary kBinary[] = {
    {" + ", [](Interval a, Interval b) { return a + b; }, &ref_add},
    {" - ", [](Interval a, Interval b) { return a - b; }, &ref_sub},
    {" * ", [](Interval a, Interval b) { return a * b; }, &ref_mul},
    {" / ", [](Interval a, Interval b) { return a / b; }, &ref_div},
    {" pow ", [](Interval a, Interval b) { return pow(a, b); }, &ref_pow},
};
struct Unary {
  const char* name;
  Interval (*f)(Interval);
  const Ref1* ref;
};
const Unary kUnary[] = {
    {"neg", [](Interval a) { return -a; }, &ref_neg},      {"abs", [](Interval a) { return abs(a); }, &ref_abs},
    {"sqr", [](Interval a) { return sqr(a); }, &ref_sqr},  {"sqrt", [](Interval a) { return sqrt(a); }, &ref_sqrt},
    {"exp", [](Interval a) { return exp(a); }, &ref_exp},  {"log", [](Interval a) { return log(a); }, &ref_log},
    {"sin", [](Interval a) { return sin(a); }, &ref_sin},  {"cos", [](Interval a) { return cos(a); }, &ref_cos},
    {"tan", [](Interval a) { return tan(a); }, &ref_tan},
};

// --- enclosure at random points -------------------------------------------------------

TEST(IntervalEnclosure, ArithmeticOnLogUniformMagnitudes) {
  const std::uint64_t seed = kSeed + 1;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (int op = 0; op < 4; ++op) {
    const Binary& b = kBinary[op];
    for (int k = 0; k < 4000; ++k) {
      const Interval x = g.general(), y = g.general();
      ASSERT_TRUE(holds2(b.name, *b.ref, x, y, b.f(x, y), g.points(x), g.points(y))) << "case " << k;
    }
  }
}

TEST(IntervalEnclosure, DivisionNearThePoleOfOneOverX) {
  const std::uint64_t seed = kSeed + 2;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (int k = 0; k < 4000; ++k) {
    const Interval x = k % 2 ? Interval(1.0) : g.general(), y = g.near_zero();
    const Interval r = x / y;
    ASSERT_TRUE(holds2(" / ", ref_div, x, y, r, g.points(x), g.points(y))) << "case " << k;
    if (y.lo == 0 && y.hi == 0) {
      ASSERT_TRUE(r.is_empty());
    }
  }
}

TEST(IntervalEnclosure, UnaryOnLogUniformMagnitudes) {
  const std::uint64_t seed = kSeed + 3;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (const Unary& u : kUnary) {
    for (int k = 0; k < 3000; ++k) {
      const std::string name = u.name;
      Interval x = g.general();
      if (k % 3 == 0 && name == "exp") x = ordered(g.uniform(-750, 710), g.uniform(-750, 710));
      if (k % 3 == 0 && (name == "sin" || name == "cos" || name == "tan")) x = g.general(-2, 1);  // below 2^20
      ASSERT_TRUE(holds1(u.name, *u.ref, x, u.f(x), g.points(x))) << "case " << k;
    }
  }
}

TEST(IntervalEnclosure, SqrtAndLogNearZeroAndOne) {
  const std::uint64_t seed = kSeed + 4;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (int k = 0; k < 4000; ++k) {
    const Interval x = k % 4 == 3 ? g.near(1.0) : g.near_zero();
    ASSERT_TRUE(holds1("sqrt", ref_sqrt, x, sqrt(x), g.points(x))) << "case " << k;
    ASSERT_TRUE(holds1("log", ref_log, x, log(x), g.points(x))) << "case " << k;
    if (x.hi < 0) {
      ASSERT_TRUE(sqrt(x).is_empty() && log(x).is_empty());
    }
    if (x.lo <= 0 && x.hi > 0) {
      ASSERT_EQ(log(x).lo, -kInf);
    }
  }
}

// Small intervals at x = kπ/2: where the true kπ/2 lies inside, its value (an extremum of
// sin or cos: ±1; a pole of tan) must be enclosed too; tan across a pole is entire.
TEST(IntervalEnclosure, TrigNearMultiplesOfHalfPi) {
  const std::uint64_t seed = kSeed + 5;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  Mp t;
  int straddled = 0;
  for (int k = 0; k < 2000; ++k) {
    const int n = k % 3 == 0 ? g.integer(-660000, 660000) : g.integer(-64, 64);  // |nπ/2| up to ≈ 2^20
    mpfr_const_pi(t.get(), N);
    mpfr_mul_si(t.get(), t.get(), n, N);
    mpfr_div_2ui(t.get(), t.get(), 1, N);
    const Interval x = g.near(mpfr_get_d(t.get(), N));
    const bool in = mpfr_cmp_d(t.get(), x.lo) >= 0 && mpfr_cmp_d(t.get(), x.hi) <= 0;
    straddled += in;
    const std::vector<double> p = g.points(x);
    ASSERT_TRUE(holds1("sin", ref_sin, x, sin(x), p, in ? t.get() : nullptr)) << "n = " << n;
    ASSERT_TRUE(holds1("cos", ref_cos, x, cos(x), p, in ? t.get() : nullptr)) << "n = " << n;
    ASSERT_TRUE(holds1("tan", ref_tan, x, tan(x), p)) << "n = " << n;
    if (in && n % 2 != 0) {
      ASSERT_TRUE(tan(x).lo == -kInf && tan(x).hi == kInf) << show(x);
    }
  }
  EXPECT_GT(straddled, 200);  // the hard case is exercised
}

// The narrowest intervals around nπ/2, [RD(nπ/2), RU(nπ/2)], up to |x| ≈ 2^20: where the
// rounding of x·2/π could put the extremum or the pole just outside, the margin keeps it in.
TEST(IntervalEnclosure, TrigOnTheTightestIntervalsAroundMultiplesOfHalfPi) {
  const std::uint64_t seed = kSeed + 9;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  Mp t, v;
  for (int k = 0; k < 3000; ++k) {
    const int n = k % 2 ? g.integer(-667000, 667000) : g.integer(-2000, 2000);
    mpfr_const_pi(t.get(), N);
    mpfr_mul_si(t.get(), t.get(), n, N);
    mpfr_div_2ui(t.get(), t.get(), 1, N);
    const Interval x(mpfr_get_d(t.get(), MPFR_RNDD), mpfr_get_d(t.get(), MPFR_RNDU));
    ASSERT_TRUE(holds1("sin", ref_sin, x, sin(x), {x.lo, x.hi}, t.get())) << "n = " << n;
    ASSERT_TRUE(holds1("cos", ref_cos, x, cos(x), {x.lo, x.hi}, t.get())) << "n = " << n;
    const int r = ((n % 4) + 4) % 4;  // the extremum reached exactly: sin at r = 1, 3; cos at 0, 2
    const bool reached = r == 0   ? cos(x).hi == 1
                         : r == 1 ? sin(x).hi == 1
                         : r == 2 ? cos(x).lo == -1
                                  : sin(x).lo == -1;
    ASSERT_TRUE(reached) << "n = " << n << " " << show(x);
    if (n % 2 != 0) {
      ASSERT_TRUE(tan(x).lo == -kInf && tan(x).hi == kInf) << "n = " << n << " " << show(x);
    } else {
      ASSERT_TRUE(holds1("tan", ref_tan, x, tan(x), {x.lo, x.hi})) << "n = " << n;
    }
  }
}

TEST(IntervalEnclosure, IntegerPowers) {
  const std::uint64_t seed = kSeed + 6;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (int k = 0; k < 5000; ++k) {
    const int n = g.integer(-7, 9);
    const Interval x = k % 4 == 0 ? g.near_zero() : g.general(-8, 8);
    ASSERT_TRUE(holds1("pow_n", ref_pown(n), x, pow(x, n), g.points(x))) << "n = " << n << ", case " << k;
  }
}

TEST(IntervalEnclosure, RealPowers) {
  const std::uint64_t seed = kSeed + 7;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (int k = 0; k < 1500; ++k) {
    Interval x = ordered(g.magnitude(-8, 8), g.magnitude(-8, 8));
    if (k % 5 == 0) x = g.near_zero();
    if (k % 5 == 1) x = g.near(1.0);
    if (k % 5 == 2) x = Interval(x.lo);
    const Interval y = k % 4 == 0 ? g.general(-8, 2) : ordered(g.uniform(-20, 20), g.uniform(-20, 20));
    ASSERT_TRUE(holds2(" pow ", ref_pow, x, y, pow(x, y), g.points(x), g.points(y))) << "case " << k;
  }
}

TEST(IntervalEnclosure, HullIntersectAndCompoundAssignment) {
  const std::uint64_t seed = kSeed + 8;
  SCOPED_TRACE(seed_note(seed));
  Gen g(seed);
  for (int k = 0; k < 4000; ++k) {
    const Interval x = g.general(), y = g.general();
    const Interval h = hull(x, y), i = intersect(x, y);
    for (const double p : g.points(x)) ASSERT_TRUE(h.contains(p));
    for (const double p : g.points(y)) ASSERT_TRUE(h.contains(p));
    EXPECT_TRUE(h.lo == std::min(x.lo, y.lo) && h.hi == std::max(x.hi, y.hi));  // tight
    for (const double p : g.points(x)) ASSERT_EQ(i.contains(p), y.contains(p)) << show(x) << show(y) << p;
    for (const double p : g.points(i)) ASSERT_TRUE(x.contains(p) && y.contains(p));
    Interval a = x, s = x, m = x, d = x;
    a += y;
    s -= y;
    m *= y;
    d /= y;
    ASSERT_TRUE(a.lo == (x + y).lo && a.hi == (x + y).hi);
    ASSERT_TRUE(s.lo == (x - y).lo && s.hi == (x - y).hi);
    ASSERT_TRUE(m.lo == (x * y).lo && m.hi == (x * y).hi);
    ASSERT_TRUE(d.lo == (x / y).lo && d.hi == (x / y).hi);
    const double c = g.signed_magnitude(-8, 8);  // a double converts to a point
    ASSERT_TRUE(holds2(" + ", ref_add, x, c, x + c, g.points(x), {c}));
    ASSERT_TRUE(holds2(" * ", ref_mul, Interval(c), x, c * x, {c}, g.points(x)));
  }
}

// --- tightness -------------------------------------------------------------------------

std::uint64_t ulps(double a, double b) {  // doubles from a to b, both finite, a ≤ b
  std::uint64_t n = 0;
  for (; a < b && n < 1000; ++n) a = std::nextafter(a, kInf);
  return n;
}

TEST(IntervalTightness, SquaresPowersAndAbs) {
  const Interval s = sqr({-1, 2});
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_TRUE(s.contains(4.0) && ulps(4.0, s.hi) <= 2);
  const Interval p2 = pow(Interval(-1, 2), 2);
  EXPECT_EQ(p2.lo, 0.0);
  EXPECT_TRUE(p2.contains(4.0) && ulps(4.0, p2.hi) <= 2);
  const Interval p4 = pow(Interval(-3, 2), 4);
  EXPECT_EQ(p4.lo, 0.0);
  EXPECT_TRUE(p4.contains(81.0) && ulps(81.0, p4.hi) <= 4);
  const Interval p3 = pow(Interval(-3, -2), 3);  // odd: monotone, signs kept
  EXPECT_TRUE(p3.contains(-27.0) && p3.contains(-8.0) && ulps(p3.lo, -27.0) <= 4 && ulps(-8.0, p3.hi) <= 4);
  const Interval pm = pow(Interval(-2, 3), -2);  // 1/x² across 0: [1/9, ∞]
  EXPECT_TRUE(pm.lo <= 1.0 / 9 && pm.lo > 0.11 && pm.hi == kInf);
  EXPECT_TRUE(pow(Interval(-2, 3), -1).lo == -kInf && pow(Interval(-2, 3), -1).hi == kInf);
  EXPECT_TRUE(pow(Interval(0.0), -3).is_empty());
  EXPECT_TRUE(pow(Interval(-5, 7), 0).lo == 1 && pow(Interval(-5, 7), 0).hi == 1);
  const Interval half = pow(Interval(4.0), 0.5);  // the double overload, not pow(x, 0)
  EXPECT_TRUE(half.contains(2.0) && half.width() < 1e-14);
  const Interval a = abs(Interval(-3, 2)), b = abs(Interval(-3, -2));
  EXPECT_TRUE(a.lo == 0 && a.hi == 3 && b.lo == 2 && b.hi == 3);
}

TEST(IntervalTightness, ArithmeticKeepsExactResultsAndWidensOthersByOneUlp) {
  const Interval z = Interval(0, 1) * Interval(2, 3), zn = Interval(-1, 0) * Interval(2, 3);
  EXPECT_TRUE(z.lo == 0 && z.hi == 3 && zn.lo == -3 && zn.hi == 0);  // zero endpoints stay exact
  const Interval s = Interval(1, 2) + Interval(3, 4), p = Interval(1, 2) * Interval(2, 3);
  EXPECT_TRUE(s.lo == 4 && s.hi == 6 && p.lo == 2 && p.hi == 6);
  const Interval q = Interval(1.0) / Interval(4.0), r = sqrt(Interval(4.0));
  EXPECT_TRUE(q.lo == 0.25 && q.hi == 0.25 && r.lo == 2 && r.hi == 2);
  const Interval t = Interval(0.1) + Interval(0.2);  // inexact: the real 0.1 + 0.2 between two doubles
  EXPECT_EQ(ulps(t.lo, t.hi), 1u);
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_TRUE(third.lo < third.hi && ulps(third.lo, third.hi) == 1);
  const Interval big = Interval(kMax) + Interval(kMax);  // overflow: still encloses
  EXPECT_TRUE(big.lo == kMax && big.hi == kInf);
  const Interval tiny = Interval(kDenorm) * Interval(0.5);  // underflow
  EXPECT_TRUE(tiny.lo <= 0 && tiny.hi >= kDenorm / 2 && tiny.hi <= kDenorm);
}

TEST(IntervalTightness, DivisionByIntervalsHoldingZero) {
  EXPECT_TRUE((Interval(1.0) / Interval(0.0)).is_empty());
  EXPECT_TRUE((Interval(0.0) / Interval(0.0)).is_empty());
  const Interval e = Interval(1, 2) / Interval(-1, 1);
  EXPECT_TRUE(e.lo == -kInf && e.hi == kInf);
  const Interval z = Interval(0.0) / Interval(-1, 1);
  EXPECT_TRUE(z.lo == 0 && z.hi == 0);
  const Interval up = Interval(1, 2) / Interval(0, 1), down = Interval(1, 2) / Interval(-1, 0);
  EXPECT_TRUE(up.lo == 1 && up.hi == kInf && down.lo == -kInf && down.hi == -1);
  const Interval zm = Interval(0.0) * Interval::entire(), mz = Interval::entire() * Interval(0.0);
  EXPECT_TRUE(zm.lo == 0 && zm.hi == 0 && mz.lo == 0 && mz.hi == 0);
  const Interval ie = Interval(1, kInf) * Interval(-kInf, -1);
  EXPECT_TRUE(ie.lo == -kInf && ie.hi == -1);
}

TEST(IntervalTightness, SqrtLogExp) {
  const Interval s = sqrt(Interval(-1, 4));
  EXPECT_TRUE(s.lo == 0 && s.contains(2.0) && ulps(2.0, s.hi) <= 1);
  EXPECT_TRUE(sqrt(Interval(-2, -1)).is_empty());
  EXPECT_TRUE(log(Interval(-2, -1)).is_empty());
  EXPECT_TRUE(log(Interval(-1, 0)).is_empty());
  const Interval l = log(Interval(-1, 2));
  EXPECT_TRUE(l.lo == -kInf && l.contains(std::log(2.0)) && ulps(std::log(2.0), l.hi) <= kLibmUlps + 1);
  const Interval e = exp(Interval(1.0));
  EXPECT_TRUE(e.contains(std::exp(1.0)) && ulps(e.lo, e.hi) <= 2 * kLibmUlps + 2);
  const Interval e0 = exp(Interval(-kInf, 0));
  EXPECT_TRUE(e0.lo == 0 && e0.contains(1.0) && e0.hi < 1 + 1e-15);
  EXPECT_EQ(exp(Interval(-1000, -999)).lo, 0.0);  // clamped at 0, not below
}

TEST(IntervalTightness, SinCosTan) {
  const Interval a = sin(Interval(0.1, 0.2));
  EXPECT_FALSE(a.contains(1.0));
  EXPECT_TRUE(a.lo > 0.0998 && a.hi < 0.19867);  // sin 0.1 = 0.09983…, sin 0.2 = 0.19866…
  const Interval b = sin(Interval(1.5, 1.6));
  EXPECT_TRUE(b.hi == 1 && b.lo > 0.997 && b.lo < std::sin(1.5));
  const Interval c = cos(Interval(3, 3.3));
  EXPECT_TRUE(c.lo == -1 && c.hi < -0.9874 && c.hi > std::cos(3.3));  // cos 3 = −0.98999, cos 3.3 = −0.98748
  const Interval d = cos(Interval(-0.5, 0.5));
  EXPECT_TRUE(d.hi == 1 && d.lo > 0.877 && d.lo < std::cos(0.5));
  EXPECT_TRUE(sin(Interval(-4, 3)).lo == -1 && sin(Interval(-4, 3)).hi == 1);
  EXPECT_TRUE(sin(Interval(0, 7)).lo == -1 && cos(Interval(1e5, 1e5 + 7)).hi == 1);  // width ≥ 2π
  EXPECT_TRUE(sin(Interval(1e5)).width() < 1e-14 && cos(Interval(1e6, 1e6 + 1e-6)).width() < 1e-5);
  EXPECT_TRUE(sin(Interval(3e6)).lo == -1 && sin(Interval(3e6)).hi == 1);  // beyond 2^20
  const Interval t = tan(Interval(1.5, 1.6));
  EXPECT_TRUE(t.lo == -kInf && t.hi == kInf);
  const Interval u = tan(Interval(0.1, 0.2));
  EXPECT_TRUE(u.lo < std::tan(0.1) && u.lo > 0.1003 && u.hi > std::tan(0.2) && u.hi < 0.20272);
  const Interval p = sin(Interval(0.5)), q = cos(Interval(0.5));
  EXPECT_TRUE(ulps(p.lo, p.hi) <= 2 * kLibmUlps && ulps(q.lo, q.hi) <= 2 * kLibmUlps);
}

TEST(IntervalTightness, QueriesWidthAndMid) {
  EXPECT_TRUE(Interval::empty().is_empty() && !Interval::entire().is_empty() && !Interval(1.0).is_empty());
  EXPECT_TRUE(Interval(2, 1).is_empty() && Interval(kNaN, 1).is_empty());
  EXPECT_EQ(Interval(1, 2).width(), 1.0);
  EXPECT_EQ(Interval::empty().width(), 0.0);
  EXPECT_EQ(Interval::entire().width(), kInf);
  EXPECT_EQ(Interval(-kMax, kMax).width(), kInf);
  EXPECT_EQ(Interval(1, 1 + 0x1p-52).width(), 0x1p-52);
  EXPECT_GE(Interval(0.1, 0.3).width(), 0.19999999999999998);
  EXPECT_EQ(Interval::entire().mid(), 0.0);
  EXPECT_EQ(Interval(-kMax, kMax).mid(), 0.0);
  EXPECT_EQ(Interval(kMax, kMax).mid(), kMax);
  EXPECT_EQ(Interval(kDenorm, kDenorm).mid(), kDenorm);
  EXPECT_EQ(Interval(1, 3).mid(), 2.0);
  const double m1 = Interval(5, kInf).mid(), m2 = Interval(-kInf, -5).mid(), m3 = Interval(-3, kInf).mid();
  EXPECT_TRUE(std::isfinite(m1) && m1 >= 5 && std::isfinite(m2) && m2 <= -5 && std::isfinite(m3) && m3 >= -3);
  EXPECT_TRUE(std::isfinite(Interval(kMax, kInf).mid()) && Interval(kMax, kInf).mid() == kMax);
  EXPECT_TRUE(Interval(1, 2).certainly_positive() && !Interval(0, 2).certainly_positive());
  EXPECT_TRUE(Interval(-2, -1).certainly_negative() && !Interval(-2, 0).certainly_negative());
  EXPECT_FALSE(Interval::empty().certainly_positive() || Interval::empty().certainly_negative());
  EXPECT_TRUE(Interval(-1, 1).contains_zero() && Interval(0.0).contains_zero() && !Interval(1, 2).contains_zero());
  EXPECT_FALSE(Interval::empty().contains_zero() || Interval::empty().contains(0.0));
  EXPECT_TRUE(Interval(1, 2).contains(1.0) && Interval(1, 2).contains(2.0) && !Interval(1, 2).contains(kNaN));
  constexpr Interval ce = Interval::empty(), cn = Interval::entire(), cp = 3.0;
  static_assert(ce.lo == kInf && ce.hi == -kInf && cn.lo == -kInf && cn.hi == kInf && cp.lo == 3 && cp.hi == 3);
}

TEST(IntervalTightness, EmptyInEmptyOut) {
  const Interval e = Interval::empty(), x(1, 2);
  for (const Binary& b : kBinary) {
    EXPECT_TRUE(b.f(e, x).is_empty() && b.f(x, e).is_empty() && b.f(e, e).is_empty()) << b.name;
  }
  for (const Unary& u : kUnary) EXPECT_TRUE(u.f(e).is_empty()) << u.name;
  EXPECT_TRUE(pow(e, 3).is_empty() && pow(e, 0).is_empty() && intersect(e, x).is_empty());
  EXPECT_TRUE(intersect(Interval(0, 1), Interval(2, 3)).is_empty());
  EXPECT_TRUE(hull(e, x).lo == 1 && hull(e, x).hi == 2 && hull(e, e).is_empty());
}

// The constants of the trigonometric tests are what their comments say.
TEST(IntervalTightness, TrigConstants) {
  Mp v;
  mpfr_const_pi(v.get(), N);
  mpfr_ui_div(v.get(), 2, v.get(), N);
  EXPECT_EQ(mpfr_get_d(v.get(), N), interval_detail::kTwoOverPi);
  mpfr_const_pi(v.get(), N);
  mpfr_mul_2ui(v.get(), v.get(), 1, N);
  EXPECT_GT(mpfr_cmp_d(v.get(), interval_detail::kTwoPi), 0);  // RN(2π) < 2π: the width test is safe
  EXPECT_LT(mpfr_cmp_d(v.get(), std::nextafter(interval_detail::kTwoPi, kInf)), 0);
}

// --- never NaN -----------------------------------------------------------------------------

// Every operation on every pair from a grid of hostile intervals (±∞, ±0, subnormals,
// DBL_MAX, empty, NaN endpoints) gives NaN-free endpoints, a point inside from mid(), and
// still encloses f at the finite points of the inputs.
TEST(IntervalNoNaN, HostileGrid) {
  const std::vector<double> v = {-kInf, -kMax, -2, -1, -kNormMin, -kDenorm, -0.0, 0.0,
                                 kDenorm, kNormMin, 0.5, 1, 3, kMax, kInf};
  std::vector<Interval> grid;
  for (const double a : v)
    for (const double b : v) grid.emplace_back(a, b);  // a > b: empty
  grid.push_back(Interval::empty());
  grid.emplace_back(kNaN, 1.0);
  grid.emplace_back(kNaN, kNaN);
  // the finite points of x among the grid values (and 0 and ±1 when inside)
  auto finite_points = [&](Interval x) {
    std::vector<double> p;
    for (const double a : {x.lo, x.hi, 0.0, 1.0, -1.0, 2.5, -2.5})
      if (std::isfinite(a) && x.contains(a)) p.push_back(a);
    return p;
  };
  auto endpoints = [](Interval x) {  // for the pairs, to keep the grid fast
    std::vector<double> p;
    for (const double a : {x.lo, x.hi})
      if (std::isfinite(a) && x.contains(a)) p.push_back(a);
    return p;
  };
  int nonempty = 0;
  for (const Interval& x : grid) {
    const std::vector<double> px = finite_points(x);
    ASSERT_FALSE(std::isnan(x.width()) || std::isnan(x.mid())) << show(x);
    if (!x.is_empty() && (std::isfinite(x.lo) || std::isfinite(x.hi)) && x.lo != kInf && x.hi != -kInf) {
      ASSERT_TRUE(x.contains(x.mid()) && std::isfinite(x.mid())) << show(x);
    }
    for (const Unary& u : kUnary) ASSERT_TRUE(holds1(u.name, *u.ref, x, u.f(x), px));
    for (const int n : {INT_MIN, -3, -2, -1, 0, 1, 2, 3, 4, INT_MAX}) {
      const std::vector<double> pn = std::abs(static_cast<long>(n)) > 4 ? std::vector<double>{} : px;
      ASSERT_TRUE(holds1("pow_n", ref_pown(n), x, pow(x, n), pn)) << "n = " << n;
    }
    const std::vector<double> ex = endpoints(x);
    for (const Interval& y : grid) {
      const std::vector<double> py = endpoints(y);
      for (const Binary& b : kBinary) {
        const Interval r = b.f(x, y);
        nonempty += !r.is_empty();
        ASSERT_TRUE(holds2(b.name, *b.ref, x, y, r, ex, py));
      }
      const Interval h = hull(x, y), i = intersect(x, y);
      ASSERT_FALSE(has_nan(h) || has_nan(i)) << show(x) << show(y);
    }
  }
  EXPECT_GT(nonempty, 10000);
}

}  // namespace
}  // namespace raycert
