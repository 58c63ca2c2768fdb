// Correct rounding (to nearest, ties to even) of exact values to double and float.
// A rational is rounded directly (MPFR's mpfr_set_q is correctly rounded; subnormal
// results are rounded at the precision the format has left there). A value known only by
// shrinking enclosures (an algebraic number) is rounded by the recipe of
// EXACT-NOTES.md: round both ends; equal → done; adjacent → the exact sign of
// (value − their midpoint) decides, zero being a tie; else refine. So the loop ends on
// values that are exactly doubles and on exact midpoints.
#pragma once

#include <gmpxx.h>

#include <functional>

namespace raycert::exact {

[[nodiscard]] double nearest_double(const mpq_class& q);
[[nodiscard]] float nearest_float(const mpq_class& q);

// enclose(bits, lo, hi): lo ≤ x ≤ hi, hi − lo ≤ 2^-bits·max(|lo|, |hi|), and tighter for
// larger bits. compare(m): the exact sign of x − m.
using Enclose = std::function<void(long bits, mpq_class& lo, mpq_class& hi)>;
using CompareTo = std::function<int(const mpq_class& m)>;

[[nodiscard]] double nearest_double(const Enclose& enclose, const CompareTo& compare);
[[nodiscard]] float nearest_float(const Enclose& enclose, const CompareTo& compare);

// The double as the exact rational it denotes (finite x only).
[[nodiscard]] mpq_class to_rational(double x);

}  // namespace raycert::exact
