// Helpers shared by the robust and certified tests: run a tier on a sets::Case.
#pragma once

#include <optional>

#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/exact/rounding.h"
#include "raycert/sets/planar_sets.h"

namespace raycert::test {

inline std::optional<exact::ExactHit> run_exact(const sets::Case& c, Query q) {
  return std::visit([&](const auto& s) { return exact::intersect_exact(s, c.ray, q); }, c.shape);
}
inline std::optional<Hit> run_robust(const sets::Case& c, Query q) {
  return std::visit([&](const auto& s) { return robust::intersect(s, c.ray, q); }, c.shape);
}
inline std::optional<Hit> run_certified(const sets::Case& c, Query q, certified::Stats* st) {
  return std::visit([&](const auto& s) { return certified::intersect(s, c.ray, q, st); }, c.shape);
}

}  // namespace raycert::test
