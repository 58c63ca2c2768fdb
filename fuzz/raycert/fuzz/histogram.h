// Log-linear histograms that add exactly (so shards merge to the unsharded result):
//   UlpHistogram  integer ulp distances: one bin per value below 16, then 8 equal bins
//                 per power of two (a relative resolution of 1/8), 496 bins for 0..2^64
//   LogHistogram  non-negative doubles (angles, [u,v] errors, relative distances): a bin
//                 for 0, then 8 bins per power of two from 2^-80 to 2^16, under- and
//                 overflow bins at the ends
// Percentiles are read from the bins (the lower edge of the bin holding the rank); the
// maximum is kept exactly.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace raycert::fuzz {

// The two axes: bin of a value and lower edge of a bin.
struct UlpAxis {
  using Value = std::uint64_t;
  static constexpr int bins = 16 + 60 * 8;
  static Value clean(Value v) { return v; }
  static int bin_of(Value v) {
    if (v < 16) return int(v);
    const int e = 63 - __builtin_clzll(v);  // 4 … 63
    const int sub = int((v >> (e - 3)) & 7);
    return 16 + (e - 4) * 8 + sub;
  }
  static Value lower_edge(int b) {
    if (b < 16) return Value(b);
    const int e = 4 + (b - 16) / 8, sub = (b - 16) % 8;
    return (Value(8 + sub)) << (e - 3);
  }
};

struct LogAxis {
  using Value = double;
  static constexpr int lo_exp = -80, hi_exp = 16;
  static constexpr int bins = 3 + (hi_exp - lo_exp) * 8;  // zero, underflow, …, overflow
  static Value clean(Value v) { return std::isnan(v) ? INFINITY : v; }
  static int bin_of(Value v) {
    if (!(v > 0)) return 0;
    if (!std::isfinite(v)) return bins - 1;
    int e;
    const double m = std::frexp(v, &e);  // v = m·2^e, m ∈ [0.5, 1)
    --e;                                 // v = (2m)·2^e, 2m ∈ [1, 2)
    if (e < lo_exp) return 1;
    if (e >= hi_exp) return bins - 1;
    const int sub = std::min(7, int((2 * m - 1) * 8));
    return 2 + (e - lo_exp) * 8 + sub;
  }
  static Value lower_edge(int b) {
    if (b == 0) return 0;
    if (b == 1) return 0;
    if (b == bins - 1) return std::ldexp(1.0, hi_exp);
    const int e = lo_exp + (b - 2) / 8, sub = (b - 2) % 8;
    return std::ldexp(1 + sub / 8.0, e);
  }
};

template <class Axis>
struct Histogram {
  using Value = typename Axis::Value;
  static constexpr int bins = Axis::bins;
  std::array<std::uint64_t, bins> count{};
  std::uint64_t n = 0;
  Value max = 0;

  static int bin_of(Value v) { return Axis::bin_of(v); }
  void add(Value v) {
    v = Axis::clean(v);
    ++count[std::size_t(bin_of(v))];
    ++n;
    if (v > max) max = v;
  }
  void merge(const Histogram& o) {
    for (int b = 0; b < bins; ++b) count[std::size_t(b)] += o.count[std::size_t(b)];
    n += o.n;
    if (o.max > max) max = o.max;
  }
  // the lower edge of the bin of the value of rank ceil(p·n) (1-based); max for p = 1
  [[nodiscard]] Value percentile(double p) const {
    if (n == 0) return 0;
    if (p >= 1) return max;
    const std::uint64_t rank = std::max<std::uint64_t>(1, std::uint64_t(std::ceil(p * double(n))));
    std::uint64_t seen = 0;
    for (int b = 0; b < bins; ++b) {
      seen += count[std::size_t(b)];
      if (seen >= rank) return std::min(Axis::lower_edge(b), max);
    }
    return max;
  }
};

using UlpHistogram = Histogram<UlpAxis>;
using LogHistogram = Histogram<LogAxis>;

}  // namespace raycert::fuzz
