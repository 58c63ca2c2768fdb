#include "raycert/exact/rounding.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/unit_impl.h"

#include <mpfr.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace raycert::exact {
namespace {

struct Format {
  int precision;   // 53 or 24
  int emin;        // exponent of the smallest normal: 2^emin
  int subnormal;   // exponent of the smallest subnormal
};
constexpr Format binary64{53, -1022, -1074};
constexpr Format binary32{24, -126, -149};

// |q| ∈ [2^e, 2^(e+1)): truncation towards zero never crosses a power of two upwards.
long exponent_of(const mpq_class& q) {
  mpfr_t z;
  mpfr_init2(z, 64);
  mpfr_set_q(z, q.get_mpq_t(), MPFR_RNDZ);
  const long e = mpfr_get_exp(z) - 1;  // mpfr: z = m·2^exp with 0.5 ≤ m < 1
  mpfr_clear(z);
  return e;
}

template <class F>
F round_rational(const mpq_class& q, const Format& f) {
  const int s = sgn(q);
  if (s == 0) return F(0);
  const long e = exponent_of(q);
  if (e >= std::numeric_limits<F>::max_exponent) return s * std::numeric_limits<F>::infinity();
  long p = f.precision;
  if (e < f.emin) p = e - f.subnormal + 1;  // bits left above the smallest subnormal
  if (p <= 0) {
    // |q| < 2^(subnormal): 0 or the smallest subnormal; the midpoint 2^(subnormal−1) ties to 0
    if (p < 0) return F(s > 0 ? 0.0 : -0.0);
    mpq_class half = abs(q);
    mpq_class m(1);
    mpq_div_2exp(m.get_mpq_t(), m.get_mpq_t(), static_cast<unsigned long>(-(f.subnormal - 1)));
    const int c = cmp(half, m);
    const F tiny = std::ldexp(F(1), f.subnormal);
    if (c > 0) return s > 0 ? tiny : -tiny;
    return F(s > 0 ? 0.0 : -0.0);
  }
  mpfr_t x;
  mpfr_init2(x, p);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  F r;
  if constexpr (sizeof(F) == sizeof(double)) r = mpfr_get_d(x, MPFR_RNDN);
  else r = mpfr_get_flt(x, MPFR_RNDN);
  mpfr_clear(x);
  return r;
}

template <class F>
F round_enclosed(const Enclose& enclose, const CompareTo& compare, const Format& f) {
  mpq_class lo, hi;
  for (long bits = 64;; bits *= 2) {
    enclose(bits, lo, hi);
    const F a = round_rational<F>(lo, f), b = round_rational<F>(hi, f);
    if (a == b) {
      if (std::signbit(a) == std::signbit(b)) return a;
      return compare(mpq_class(0)) < 0 ? F(-0.0) : F(0.0);  // an enclosure of 0 or of a tiny value
    }
    if (std::isfinite(a) && std::isfinite(b) && std::nextafter(a, b) == b) {
      // adjacent: the exact midpoint decides; 0 is a tie, to the even one
      const mpq_class m = (to_rational(double(a)) + to_rational(double(b))) / 2;
      const int c = compare(m);
      if (c > 0) return b;
      if (c < 0) return a;
      F even = a;
      if constexpr (sizeof(F) == sizeof(double)) {
        if (std::bit_cast<std::uint64_t>(a) & 1u) even = b;
      } else {
        if (std::bit_cast<std::uint32_t>(a) & 1u) even = b;
      }
      return even;
    }
    if (bits > (1L << 24)) throw std::runtime_error("nearest_double: enclosure does not converge");
  }
}

}  // namespace

mpq_class to_rational(double x) {
  if (!std::isfinite(x)) throw std::domain_error("to_rational: not finite");
  mpq_class q;
  mpq_set_d(q.get_mpq_t(), x);  // exact: a double is a dyadic rational
  return q;
}

double nearest_double(const mpq_class& q) { return round_rational<double>(q, binary64); }
float nearest_float(const mpq_class& q) { return round_rational<float>(q, binary32); }
double nearest_double(const Enclose& e, const CompareTo& c) { return round_enclosed<double>(e, c, binary64); }
float nearest_float(const Enclose& e, const CompareTo& c) { return round_enclosed<float>(e, c, binary32); }

}  // namespace raycert::exact

namespace raycert::exact {
Vec3d round_unit(mpfr_t (&c)[3]) {
  mpfr_t len, tmp;
  mpfr_inits2(mpfr_get_prec(c[0]), len, tmp, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_zero(len, 1);
  for (int i = 0; i < 3; ++i) {
    mpfr_sqr(tmp, c[i], MPFR_RNDN);
    mpfr_add(len, len, tmp, MPFR_RNDN);
  }
  mpfr_sqrt(len, len, MPFR_RNDN);
  Vec3d r;
  for (int i = 0; i < 3; ++i) {
    mpfr_div(c[i], c[i], len, MPFR_RNDN);
    r[i] = mpfr_get_d(c[i], MPFR_RNDN);
  }
  mpfr_clears(len, tmp, static_cast<mpfr_ptr>(nullptr));
  return r;
}

// One MPFR unit vector for every exact tier's normal (256 bits, each component rounded).
Vec3d unit_vector(const std::array<mpq_class, 3>& n) {
  mpfr_t c[3];
  for (int i = 0; i < 3; ++i) {
    mpfr_init2(c[i], 256);
    mpfr_set_q(c[i], n[std::size_t(i)].get_mpq_t(), MPFR_RNDN);
  }
  const Vec3d r = round_unit(c);
  for (auto& x : c) mpfr_clear(x);
  return r;
}

ExactRay exact_ray(const Ray& r) {
  ExactRay e;
  for (int i = 0; i < 3; ++i) {
    e.origin[std::size_t(i)] = mpq_class(r.origin[i]);
    e.dir[std::size_t(i)] = mpq_class(r.dir[i]);
  }
  e.tmin = mpq_class(r.tmin);
  if (!std::isinf(r.tmax)) e.tmax = mpq_class(r.tmax);
  return e;
}
}  // namespace raycert::exact
