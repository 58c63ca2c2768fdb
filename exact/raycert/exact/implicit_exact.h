// Internal to exact/ (not installed): the polynomial path of the implicit surface's exact
// tier, in polynomial_surface_exact.cpp beside the algebraic surface whose machinery it
// shares (F*(t) with rational coefficients from expr.h's eval, CGAL's real roots). The ray
// passed in is already clipped to the box (its tmin and tmax are the clip's ends).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "raycert/exact/exact.h"
#include "raycert/shapes/implicit.h"

namespace raycert::exact {

// A constant divisor of the formula is exactly 0: F is undefined everywhere (no roots); the
// caller answers so rather than the polynomial path.
struct PolynomialDividesByZero {};

[[nodiscard]] std::optional<ExactHit> implicit_polynomial_first(const Implicit& s, const ExactRay& clipped, Query q);
[[nodiscard]] Crossings implicit_polynomial_crossings(const Implicit& s, const ExactRay& clipped, Query q,
                                                      std::vector<QuadNum>* ts,
                                                      std::vector<std::array<QuadNum, 3>>* normals);

}  // namespace raycert::exact
