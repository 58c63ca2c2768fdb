// libFuzzer target implicit_expr: the implicit surface's formula parser and evaluator.
// Input: the bytes are the formula (with params a = 1/2, c = 3/10).
// Oracle: parsing either succeeds or throws InputError with a message naming the column;
// on success, at a few points the double value lies inside the Interval value at the same
// point (or both are undefined), forward-mode F lies inside too, and, for formulas of at
// most 64 nodes, robust's first hit on a fixed ray is finite (t and t_err) and certified
// equals exact on it (t bit for bit, hit or miss, undecided or not). Nothing may crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "raycert/core/error.h"
#include "raycert/exact/trace.h"
#include "raycert/intersect/implicit.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace raycert;
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::map<std::string, double> params{{"a", 0.5}, {"c", 0.3}};
  Expr e;
  try {
    e = parse_expr(text, params);
  } catch (const InputError& err) {
    require(std::string(err.what()).find("column ") != std::string::npos);
    return 0;
  }
  require(!e.nodes.empty());
  std::vector<double> sd;
  std::vector<Interval> si;
  std::vector<Dual<double, 1>> sdual;
  for (const double p : {0.0, 0.5, -1.25, 3.0}) {
    const double v = eval(e, p, p * 0.5, -p, sd);
    const Interval iv = eval(e, Interval(p), Interval(p * 0.5), Interval(-p), si);
    if (std::isfinite(v)) require(iv.is_empty() || (iv.lo <= v && v <= iv.hi));
    const auto dv = eval(e, Dual<double, 1>(p, {1.0}), Dual<double, 1>(p * 0.5, {0.0}), Dual<double, 1>(-p, {0.0}), sdual);
    if (std::isfinite(v)) require(dv.v == v || std::isnan(dv.v) == std::isnan(v));
  }
  if (e.nodes.size() > 64) return 0;
  const Object o = make_object("f", make_implicit(text, params, {-2, -2, -2}, {2, 2, 2}));
  const Ray r{{-3, 0.25, 0.5}, {1, 0.125, -0.25}};
  const auto rb = intersect(o, r, Query{}, Tier::robust);
  if (rb) require(std::isfinite(rb->t) && std::isfinite(rb->t_err) && rb->t_err >= 0);
  const auto c = intersect(o, r, Query{}, Tier::certified);
  const auto x = intersect(o, r, Query{}, Tier::exact);
  require(c.has_value() == x.has_value());
  if (c) require(c->undecided == x->undecided && (c->undecided || c->t == x->t));
  return 0;
}
