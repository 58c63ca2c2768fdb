// Algebraic surface (shapes/algebraic.h) in the fast, robust and certified tiers
// (SEED-NOTES §9). A*(t) by substitution (intersect/polynomial_along.h) on each tier's
// number type; fast: the real roots by the polynomial solver of roots/polynomial.h on the
// double coefficients taken as exact (no bounds), so unverified; robust: the coefficients
// with running error bounds and the same solver with them (a cluster is reported as a hit
// at its centre, its half width the bound); certified: double-double coefficients with
// bounds, each root narrowed by Newton in double-double with a mean-value bound, rounded
// when that decides, undecided otherwise (the exact tier answers). A surface: odd
// multiplicity crosses, even touches. A*(t) ≡ 0 (exactly zero coefficients): the ray lies in
// the surface, a degenerate hit at tmin. Normals ∇A at the point (not flipped).
// Shared with the torus: intersect/polynomial_surface.cpp.
#pragma once

#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/polynomial_along.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/algebraic.h"

namespace raycert {

namespace fast {

template <class T>
struct AlgebraicT {
  Algebraic s;
  std::vector<AlgebraicTerm> grad[3];  // ∂A/∂x, ∂A/∂y, ∂A/∂z
};

template <class T>
[[nodiscard]] AlgebraicT<T> prepare(const Algebraic& s) {
  return {s, {algebraic_partial(s.terms, 0), algebraic_partial(s.terms, 1), algebraic_partial(s.terms, 2)}};
}

// The roots in [tmin, tmax] (increasing, at most 2·degree), or −1: A*(t) ≡ 0.
int algebraic_roots(const AlgebraicT<double>& s, const Ray& r, double* t, int* mult);
void algebraic_outputs(const AlgebraicT<double>& s, const Ray& r, Query q, Hit& h);
[[nodiscard]] std::optional<Hit> intersect(const AlgebraicT<double>& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const AlgebraicT<double>& s, const Ray& r, Query q);

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Algebraic& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Algebraic& s, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const Algebraic& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Algebraic& s, const BRay& r, Query q, long* prim = nullptr);
[[nodiscard]] FilteredCrossings filter_crossings(const Algebraic& s, const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
