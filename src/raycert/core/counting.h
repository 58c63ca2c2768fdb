// A scalar that counts the arithmetic done on it, to hold the fast tier to the seed's
// operation counts. Unary minus is a sign flip and is not counted. Comparisons made by
// in_range (against the ray's tmin/tmax) are counted apart from the shape's own.
#pragma once

#include <cmath>
#include <limits>

namespace raycert {

struct OpCounts {
  long add = 0, mul = 0, div = 0, sqrt = 0, cmp = 0, range_cmp = 0, trig = 0;
};

inline thread_local OpCounts op_counts;

template <class T>
struct Counted {
  T v{};
  constexpr Counted() = default;
  constexpr Counted(T x) : v(x) {}  // NOLINT: implicit, like a built-in scalar
  explicit operator T() const { return v; }

  friend Counted operator+(Counted a, Counted b) { ++op_counts.add; return a.v + b.v; }
  friend Counted operator-(Counted a, Counted b) { ++op_counts.add; return a.v - b.v; }
  friend Counted operator*(Counted a, Counted b) { ++op_counts.mul; return a.v * b.v; }
  friend Counted operator/(Counted a, Counted b) { ++op_counts.div; return a.v / b.v; }
  friend Counted operator-(Counted a) { return -a.v; }
  Counted& operator+=(Counted b) { return *this = *this + b; }
  Counted& operator-=(Counted b) { return *this = *this - b; }

  friend bool operator<(Counted a, Counted b) { ++op_counts.cmp; return a.v < b.v; }
  friend bool operator>(Counted a, Counted b) { ++op_counts.cmp; return a.v > b.v; }
  friend bool operator<=(Counted a, Counted b) { ++op_counts.cmp; return a.v <= b.v; }
  friend bool operator>=(Counted a, Counted b) { ++op_counts.cmp; return a.v >= b.v; }
  friend bool operator==(Counted a, Counted b) { ++op_counts.cmp; return a.v == b.v; }
  friend bool operator!=(Counted a, Counted b) { ++op_counts.cmp; return a.v != b.v; }

  friend Counted sqrt(Counted a) { ++op_counts.sqrt; using std::sqrt; return sqrt(a.v); }
  friend Counted abs(Counted a) { using std::abs; return abs(a.v); }  // a sign clear, not counted
  friend Counted acos(Counted a) { ++op_counts.trig; using std::acos; return acos(a.v); }
  friend Counted sin(Counted a) { ++op_counts.trig; using std::sin; return sin(a.v); }
  friend Counted atan2(Counted a, Counted b) { ++op_counts.trig; using std::atan2; return atan2(a.v, b.v); }
  friend bool isinf(Counted a) { return std::isinf(a.v); }  // a class test, not counted
  friend Counted nextafter(Counted a, Counted b) { return std::nextafter(a.v, b.v); }  // not arithmetic

  // whether the ray is [0, ∞): a property of the ray, not counted
  friend bool usual_range(const Counted& lo, const Counted& hi) { return lo.v == 0 && std::isinf(hi.v) && hi.v > 0; }
  // the range test of a quotient before the division: two range comparisons
  friend bool nonnegative_quotient(const Counted& num, const Counted& den) {
    op_counts.range_cmp += 2;
    return den.v > 0 ? !(num.v < 0) : !(num.v > 0);
  }
  // in_range for counted scalars: tally into range_cmp, same short-circuit as the generic one.
  friend bool in_range(const Counted& t, const Counted& lo, const Counted& hi) {
    ++op_counts.range_cmp;
    if (t.v < lo.v) return false;
    ++op_counts.range_cmp;
    return !(hi.v < t.v);
  }
};

}  // namespace raycert

// Counted<T> has T's limits (infinity() and the rest as T, which converts), so that code
// generic in the scalar (std::numeric_limits<T>::infinity()) counts as it runs.
template <class T>
struct std::numeric_limits<raycert::Counted<T>> : std::numeric_limits<T> {};
