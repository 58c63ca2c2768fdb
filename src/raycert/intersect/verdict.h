// The certified tier's filter answer: decided (hit or miss, with every asked-for output
// final) or undecided (the caller asks the exact tier).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "raycert/core/fp_constants.h"
#include "raycert/core/dd.h"
#include "raycert/core/query.h"

namespace raycert::certified {

enum class Verdict : std::uint8_t { miss, hit, undecided };

// A vector and a ray known to within bounds: a world ray mapped into an object's space
// by the double-double inverse of its transform. Every certified filter takes a Ray
// (exact doubles) or a BRay.
struct BVec {
  Bounded x, y, z;
  Bounded& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  const Bounded& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
struct BRay {
  BVec o, d;
  double tmin = 0, tmax = std::numeric_limits<double>::infinity();
};

struct Filtered {
  Verdict verdict = Verdict::undecided;
  Hit hit;
  // a decided hit: its t in double-double with a bound (for a point on another ray, e.g.
  // the world ray of a transformed object); err = ∞ when the filter did not keep it
  Bounded t{{0, 0}, std::numeric_limits<double>::infinity()};
};

// Mode all: every event decided (crossings final), or not (the caller asks the exact tier).
// Every shape with an event list of its own answers its filter_crossings with this.
struct FilteredCrossings {
  bool decided = false;
  Crossings crossings;
};
// An event list that may be undecided (empty), as a FilteredCrossings.
[[nodiscard]] inline FilteredCrossings decided(std::optional<Crossings> x) {
  if (!x) return {};
  return {true, std::move(*x)};
}

// The double nearest the exact value x, when the bound decides it: x ∈ [b − err, b + err]
// must lie strictly inside the rounding interval of b.v.hi. Returns false if undecided.
[[nodiscard]] inline bool decide_rounding(const Bounded& b, double& out) {
  const double r = b.v.hi;
  if (!std::isfinite(r) || !std::isfinite(b.err)) return false;
  // the gaps to the neighbours of r (exact), by the bits: r ± 1 ulp is the next integer
  // of r's bit pattern away from or towards 0 (finite r; ±0's neighbours are ±2^-1074)
  const auto step = [](double x, bool away) {
    if (x == 0) return away ? 0x1p-1074 : -0x1p-1074;
    const std::uint64_t b = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(away ? b + 1 : b - 1);
  };
  const bool pos = r > 0 || (r == 0 && !std::signbit(r));
  const double up = (pos ? step(r, true) : -step(-r, false)) - r;
  const double down = r - (pos ? step(r, false) : -step(-r, true));
  if (!std::isfinite(up) || !std::isfinite(down)) return false;
  // x − r ∈ [lo − err, lo + err] must lie strictly inside (−down/2, up/2); the sums are
  // rounded, so a relative margin of 2^-50 keeps the test conservative.
  const double above = (b.v.lo + b.err) * (b.v.lo + b.err > 0 ? 1 + 0x1p-50 : 1 - 0x1p-50);
  const double below = (b.v.lo - b.err) * (b.v.lo - b.err < 0 ? 1 + 0x1p-50 : 1 - 0x1p-50);
  // (compared as 2·x against the gap: half the smallest subnormal gap would round to 0)
  if (!(2 * above < up && 2 * below > -down)) return false;
  out = r;
  return true;
}

// Inputs whose magnitudes keep every double-double quantity of a degree ≤ 3 polynomial
// inside [2^-900, 2^900]: |x| ∈ [2^-250, 2^250] or x = 0. Outside, the exact tier decides.
[[nodiscard]] inline bool in_certified_range(double x) {
  return fp::in_certified_range<3>(x);
}

}  // namespace raycert::certified
