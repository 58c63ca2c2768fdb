// The real roots of a polynomial with rational coefficients, by CGAL's
// Algebraic_kernel_d_1 on GMP integers (with MPFI): square-free factorisation, Descartes
// isolation, exact multiplicities. The one translation unit that includes the kernel.
#include <CGAL/Gmpfi.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Algebraic_kernel_d_1.h>

#include <utility>
#include <vector>

#include "raycert/exact/algebraic.h"

namespace raycert::exact {
namespace {

using AK = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using Alg = AK::Algebraic_real_1;

CGAL::Gmpq to_gmpq(const mpq_class& q) { return CGAL::Gmpq(q.get_mpq_t()); }
mpq_class to_mpq(const CGAL::Gmpq& q) { return mpq_class(q.mpq()); }

}  // namespace

ExactRoots real_roots_in(QPoly p, const std::optional<mpq_class>& lo, const std::optional<mpq_class>& hi) {
  ExactRoots out;
  trim(p);
  if (p.empty()) {
    out.zero = true;
    return out;
  }
  if (p.size() == 1) return out;
  // clear the denominators: integer coefficients of the same roots
  mpz_class l = 1;
  for (const mpq_class& c : p) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  std::vector<CGAL::Gmpz> z;
  z.reserve(p.size());
  for (const mpq_class& c : p) {
    const mpq_class v = c * l;  // an integer
    z.emplace_back(v.get_num_mpz_t());
  }
  static thread_local AK ak;  // stateless but for caches; one per thread
  const AK::Polynomial_1 poly(z.begin(), z.end());
  std::vector<std::pair<Alg, AK::Multiplicity_type>> roots;
  ak.solve_1_object()(poly, std::back_inserter(roots));
  const auto cmp = ak.compare_1_object();
  std::optional<Alg> alo, ahi;
  if (lo) alo = Alg(to_gmpq(*lo));
  if (hi) ahi = Alg(to_gmpq(*hi));
  for (auto& [a, m] : roots) {
    if (alo && cmp(a, *alo) == CGAL::SMALLER) continue;
    if (ahi && cmp(a, *ahi) == CGAL::LARGER) continue;
    out.mult.push_back(int(m));
    if (a.is_rational()) {
      out.t.emplace_back(to_mpq(a.rational()));
      continue;
    }
    QPoly f;
    const auto& fp = a.polynomial();
    for (int k = 0; k <= fp.degree(); ++k) f.emplace_back(mpz_class(fp[k].mpz()));
    mpq_class rlo = to_mpq(a.low()), rhi = to_mpq(a.high());
    // an end that is itself a root of the factor: bisect (exact comparisons) until neither is
    while (sgn(eval(f, rlo)) == 0 || sgn(eval(f, rhi)) == 0) {
      const mpq_class mid = (rlo + rhi) / 2;
      if (cmp(a, Alg(to_gmpq(mid))) == CGAL::LARGER) rlo = mid;
      else rhi = mid;
    }
    // (not narrowed here: a first hit rounds one root, and refining every root at once cost
    // a third of the exact tier's time on a torus)
    out.t.push_back(on_root(make_root(std::move(f), std::move(rlo), std::move(rhi)), QPoly{0, 1}));
  }
  return out;
}

std::vector<IsolatedRoot> isolate_real_roots(const QPoly& p0) {
  QPoly p = p0;
  trim(p);
  std::vector<IsolatedRoot> out;
  if (degree(p) < 1) return out;
  mpz_class l = 1;
  for (const mpq_class& c : p) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  std::vector<CGAL::Gmpz> z;
  for (const mpq_class& c : p) {
    const mpq_class v = c * l;
    z.emplace_back(v.get_num_mpz_t());
  }
  static thread_local AK ak;
  const AK::Polynomial_1 poly(z.begin(), z.end());
  std::vector<std::pair<Alg, AK::Multiplicity_type>> roots;
  ak.solve_1_object()(poly, std::back_inserter(roots));
  for (auto& [a, m] : roots) {
    if (a.is_rational()) {
      const mpq_class q = to_mpq(a.rational());
      out.push_back({q, q});
    } else {
      out.push_back({to_mpq(a.low()), to_mpq(a.high())});
    }
  }
  return out;
}

}  // namespace raycert::exact
