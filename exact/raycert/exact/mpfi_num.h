// Internal to exact/ (not installed): MPFI intervals (Revol & Rouillier, "Motivations for an
// arbitrary precision interval arithmetic and the MPFI library", Reliable Computing 11,
// 2005) as a number type for expr.h's eval and dual.h, at the precision of the innermost
// MpfiPrecision guard. Every operation encloses the exact result over its arguments (MPFI
// rounds outward, transcendental functions included). The domain rules are implicit.h's,
// as on Interval: a part of the argument outside a function's domain is dropped (sqrt, log,
// the real power's base ≤ 0), a division by exactly 0 is empty (F undefined there), a
// division by an interval containing 0 is everything; an empty operand gives empty; a NaN
// that MPFI might produce (0·∞) becomes everything. So no NaN ever leaves this type.
#pragma once

#include <mpfi.h>
#include <mpfr.h>
#include <gmpxx.h>

#include <utility>

namespace raycert::exact {

// The precision (bits) new Mpfi values take, for the guard's lifetime.
class MpfiPrecision {
 public:
  explicit MpfiPrecision(mpfr_prec_t p) : saved_(current()) { current() = p; }
  ~MpfiPrecision() { current() = saved_; }
  MpfiPrecision(const MpfiPrecision&) = delete;
  MpfiPrecision& operator=(const MpfiPrecision&) = delete;
  static mpfr_prec_t& current() {
    thread_local mpfr_prec_t p = 128;
    return p;
  }

 private:
  mpfr_prec_t saved_;
};

class Mpfi {
 public:
  Mpfi() { init(); mpfi_set_ui(v_, 0); }
  Mpfi(double x) { init(); mpfi_set_d(v_, x); }  // NOLINT(google-explicit-constructor)
  explicit Mpfi(const mpq_class& q) { init(); mpfi_set_q(v_, q.get_mpq_t()); }
  // [lo, hi] from two rationals (lo ≤ hi), outward
  Mpfi(const mpq_class& lo, const mpq_class& hi) {
    init();
    mpfi_interv_q(v_, lo.get_mpq_t(), hi.get_mpq_t());
  }
  Mpfi(const Mpfi& o) : empty_(o.empty_) {
    mpfi_init2(v_, mpfi_get_prec(o.v_));
    mpfi_set(v_, o.v_);
  }
  Mpfi(Mpfi&& o) noexcept : Mpfi() { swap(o); }
  Mpfi& operator=(const Mpfi& o) {
    if (this != &o) {
      mpfi_set_prec(v_, mpfi_get_prec(o.v_));
      mpfi_set(v_, o.v_);
      empty_ = o.empty_;
    }
    return *this;
  }
  Mpfi& operator=(Mpfi&& o) noexcept {
    swap(o);
    return *this;
  }
  ~Mpfi() { mpfi_clear(v_); }
  void swap(Mpfi& o) noexcept {
    mpfi_swap(v_, o.v_);
    std::swap(empty_, o.empty_);
  }

  static Mpfi empty() {
    Mpfi r;
    r.empty_ = true;
    return r;
  }
  static Mpfi entire() {
    Mpfi r;
    mpfr_set_inf(&r.v_->left, -1);
    mpfr_set_inf(&r.v_->right, 1);
    return r;
  }

  [[nodiscard]] bool is_empty() const { return empty_; }
  [[nodiscard]] bool has_zero() const { return !empty_ && mpfi_has_zero(v_) > 0; }
  [[nodiscard]] bool is_zero() const { return !empty_ && mpfi_is_zero(v_) > 0; }
  [[nodiscard]] mpfr_srcptr lo() const { return &v_->left; }
  [[nodiscard]] mpfr_srcptr hi() const { return &v_->right; }
  [[nodiscard]] mpfi_srcptr get() const { return v_; }
  mpfi_ptr get() { return v_; }
  // after an MPFI operation: a NaN endpoint (0·∞, ∞ − ∞) means "anything"
  void settle() {
    if (!empty_ && mpfi_nan_p(v_)) {
      mpfr_set_inf(&v_->left, -1);
      mpfr_set_inf(&v_->right, 1);
    }
  }

 private:
  void init() { mpfi_init2(v_, MpfiPrecision::current()); }
  mpfi_t v_;
  bool empty_ = false;
};

namespace mpfi_detail {
template <class Op>
Mpfi binary(const Mpfi& a, const Mpfi& b, Op op) {
  if (a.is_empty() || b.is_empty()) return Mpfi::empty();
  Mpfi r;
  op(r.get(), a.get(), b.get());
  r.settle();
  return r;
}
template <class Op>
Mpfi unary(const Mpfi& a, Op op) {
  if (a.is_empty()) return Mpfi::empty();
  Mpfi r;
  op(r.get(), a.get());
  r.settle();
  return r;
}
}  // namespace mpfi_detail

inline Mpfi operator+(const Mpfi& a, const Mpfi& b) { return mpfi_detail::binary(a, b, mpfi_add); }
inline Mpfi operator-(const Mpfi& a, const Mpfi& b) { return mpfi_detail::binary(a, b, mpfi_sub); }
inline Mpfi operator*(const Mpfi& a, const Mpfi& b) {
  // 0 · anything is 0 (also against an infinite end)
  if (!a.is_empty() && !b.is_empty() && (a.is_zero() || b.is_zero())) return Mpfi(0.0);
  return mpfi_detail::binary(a, b, mpfi_mul);
}
inline Mpfi operator/(const Mpfi& a, const Mpfi& b) {
  if (a.is_empty() || b.is_empty() || b.is_zero()) return Mpfi::empty();
  if (b.has_zero()) return Mpfi::entire();
  if (a.is_zero()) return Mpfi(0.0);
  return mpfi_detail::binary(a, b, mpfi_div);
}
inline Mpfi operator-(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_neg); }

inline Mpfi sin(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_sin); }
inline Mpfi cos(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_cos); }
inline Mpfi tan(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_tan); }
inline Mpfi exp(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_exp); }
inline Mpfi abs(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_abs); }
inline Mpfi sqr(const Mpfi& a) { return mpfi_detail::unary(a, mpfi_sqr); }

// the part of a at or above 0 (strictly above when `open`), or empty
inline Mpfi nonnegative_part(const Mpfi& a, bool open) {
  if (a.is_empty()) return a;
  const int s = mpfr_sgn(a.hi());
  if (s < 0 || (open && s == 0)) return Mpfi::empty();
  if (mpfr_sgn(a.lo()) >= 0 && !(open && mpfr_zero_p(a.lo()))) return a;
  Mpfi r = a;
  mpfr_set_zero(&r.get()->left, 1);
  return r;
}
inline Mpfi sqrt(const Mpfi& a) { return mpfi_detail::unary(nonnegative_part(a, false), mpfi_sqrt); }
inline Mpfi log(const Mpfi& a) {
  const Mpfi p = nonnegative_part(a, true);
  if (p.is_empty()) return p;
  Mpfi r = mpfi_detail::unary(p, mpfi_log);  // log(+0) = −∞ at the lower end
  return r;
}
// x^n: x² tight (mpfi_sqr), so even powers of intervals across 0 stay tight
inline Mpfi ipow(const Mpfi& x, int n) {
  if (n < 0) return Mpfi(1.0) / ipow(x, -n);
  if (n == 0) return x.is_empty() ? x : Mpfi(1.0);
  if (n == 1) return x;
  if (n % 2 == 0) return sqr(ipow(x, n / 2));
  return x * ipow(x, n - 1);
}
inline Mpfi pow(const Mpfi& a, const Mpfi& b) { return exp(b * log(a)); }
// the sign of x as an interval: [−1, 1] where x may be 0
inline Mpfi sign_of(const Mpfi& x) {
  if (x.is_empty()) return x;
  if (mpfr_sgn(x.lo()) > 0) return Mpfi(1.0);
  if (mpfr_sgn(x.hi()) < 0) return Mpfi(-1.0);
  Mpfi r(-1.0);
  mpfi_put_d(r.get(), 1.0);
  return r;
}

}  // namespace raycert::exact
