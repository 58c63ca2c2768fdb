// The exact tier of the torus and the algebraic surface: the polynomial along the ray with
// exact rational coefficients (intersect/polynomial_along.h on mpq_class, the origin not
// moved: nothing is lost in rationals), its real roots with exact multiplicities from
// CGAL's Algebraic_kernel_d_1 (algebraic_roots.cpp), t and the point correctly rounded,
// the normal the gradient at the exact point (a polynomial in the root) through 256-bit
// MPFR, the torus's [u,v] from the point in 256-bit MPFR. And their certified tier.
#include <mpfr.h>

#include <gmpxx.h>

#include "raycert/exact/algebraic.h"
#include "raycert/exact/certified_impl.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/intersect/algebraic.h"
#include "raycert/intersect/torus.h"

namespace raycert {
template <>
struct Constant<mpq_class> {
  static mpq_class of(double x) { return mpq_class(x); }
};
}  // namespace raycert

namespace raycert::exact {
namespace {

void ray_of(const ExactRay& r, mpq_class (&o)[3], mpq_class (&d)[3]) {
  for (std::size_t i = 0; i < 3; ++i) {
    o[i] = r.origin[i];
    d[i] = r.dir[i];
  }
}

QPoly along(const Torus& s, const ExactRay& r) {
  mpq_class o[3], d[3], c[5];
  ray_of(r, o, d);
  torus_along(s, o, d, c);
  QPoly p(c, c + 5);
  trim(p);
  return p;
}
QPoly along(const Algebraic& s, const ExactRay& r) {
  mpq_class o[3], d[3];
  ray_of(r, o, d);
  std::vector<mpq_class> c;
  algebraic_along(s.terms, s.degree, o, d, c);
  trim(c);
  return c;
}

// The gradient along the ray, each component a polynomial in t.
std::array<QPoly, 3> gradient(const Torus& s, const ExactRay& r) {
  // ∇T/4 = (K'x, K'y, (K' + 2a²)z), K' = |P(t)|² − a² − b²
  std::array<QPoly, 3> P;
  QPoly K;
  for (std::size_t i = 0; i < 3; ++i) {
    P[i] = {r.origin[i], r.dir[i]};
    K = add(K, mul(P[i], P[i]));
  }
  const mpq_class a(s.major), b(s.minor);
  K = add(K, QPoly{-(a * a + b * b)});
  return {mul(K, P[0]), mul(K, P[1]), mul(add(K, QPoly{2 * a * a}), P[2])};
}
std::array<QPoly, 3> gradient(const Algebraic& s, const ExactRay& r) {
  mpq_class o[3], d[3];
  ray_of(r, o, d);
  std::array<QPoly, 3> g;
  for (int axis = 0; axis < 3; ++axis) {
    const auto terms = algebraic_partial(s.terms, axis);
    std::vector<mpq_class> c;
    if (!terms.empty()) algebraic_along(terms, std::max(0, s.degree - 1), o, d, c);
    trim(c);
    g[std::size_t(axis)] = std::move(c);
  }
  return g;
}

// g(t) for t a rational or a root (t = θ itself, as real_roots_in gives it)
QuadNum at(const QPoly& g, const QuadNum& t) {
  if (!t.root) return QuadNum(eval(g, t.p));
  // g(c(θ)) by Horner on polynomials
  QPoly acc;
  for (std::size_t k = g.size(); k-- > 0;) acc = add(mul(acc, t.c), QPoly{g[k]});
  return on_root(t.root, std::move(acc));
}

// sign of g(t)
int sign_at_t(const QPoly& g, const QuadNum& t) { return sign(at(g, t)); }

// The torus's [u,v] from the exact point in 256-bit MPFR (torus.h): u = atan2(y, x)/2π,
// v = atan2(z, √(x² + y²) − a)/2π, in [0, 1).
void torus_uv(const Torus& s, const std::array<QuadNum, 3>& p, Hit& h) {
  mpfr_t x[3], tmp, r, pi2;
  for (auto& c : x) mpfr_init2(c, 256);
  mpfr_inits2(256, tmp, r, pi2, static_cast<mpfr_ptr>(nullptr));
  for (int i = 0; i < 3; ++i) set_mpfr(x[i], tmp, p[std::size_t(i)]);
  mpfr_const_pi(pi2, MPFR_RNDN);
  mpfr_mul_2ui(pi2, pi2, 1, MPFR_RNDN);
  auto turn = [&](mpfr_t angle) {  // (−π, π] → [0, 1)
    mpfr_div(angle, angle, pi2, MPFR_RNDN);
    if (mpfr_sgn(angle) < 0) mpfr_add_ui(angle, angle, 1, MPFR_RNDN);
    double f = mpfr_get_d(angle, MPFR_RNDN);
    return f >= 1 ? 0.0 : f;
  };
  mpfr_atan2(tmp, x[1], x[0], MPFR_RNDN);
  h.u = turn(tmp);
  mpfr_hypot(r, x[0], x[1], MPFR_RNDN);
  mpfr_sub_d(r, r, s.major, MPFR_RNDN);
  mpfr_atan2(tmp, x[2], r, MPFR_RNDN);
  h.v = turn(tmp);
  h.has |= out::uv;
  for (auto& c : x) mpfr_clear(c);
  mpfr_clears(tmp, r, pi2, static_cast<mpfr_ptr>(nullptr));
}

template <class S>
ExactHit make_hit(const S& s, const ExactRay& r, Query q, const QuadNum& t) {
  ExactHit out;
  out.t = t;
  Hit& h = out.hit;
  h.t = nearest_double(t);
  h.has = out::t;
  const bool uv = std::is_same_v<S, Torus> && q.wants(out::uv);
  if (q.wants(out::point) || uv) {
    std::array<QuadNum, 3> p;
    for (std::size_t i = 0; i < 3; ++i) p[i] = coord(r, i, t);
    if (q.wants(out::point)) {
      for (std::size_t i = 0; i < 3; ++i) h.point[int(i)] = nearest_double(p[i]);
      h.has |= out::point;
    }
    if constexpr (std::is_same_v<S, Torus>)
      if (uv) torus_uv(s, p, h);
  }
  if (q.wants(out::normal)) {
    const auto g = gradient(s, r);
    for (std::size_t i = 0; i < 3; ++i) out.normal_exact[i] = at(g[i], t);
    h.normal = unit_of(out.normal_exact);
    h.has |= out::normal;
  }
  return out;
}

// The sign of p just above a root of multiplicity m: that of p^(m) at it.
int sign_after(const QPoly& p, const QuadNum& t, int m) {
  QPoly d = p;
  for (int k = 0; k < m; ++k) d = derivative(d);
  return sign_at_t(d, t);
}

template <class S>
std::optional<ExactHit> first_hit(const S& s, const ExactRay& r, Query q) {
  const QPoly p = along(s, r);
  const ExactRoots roots = real_roots_in(p, r.tmin, r.tmax);
  if (roots.zero) {
    ExactHit h = make_hit(s, r, q, QuadNum(r.tmin));
    h.hit.degenerate = true;
    return h;
  }
  if (roots.t.empty()) return std::nullopt;
  ExactHit h = make_hit(s, r, q, roots.t[0]);
  h.hit.tangent = roots.mult[0] > 1;
  return h;
}

template <class S>
Crossings all_crossings(const S& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                        std::vector<std::array<QuadNum, 3>>* normals) {
  constexpr bool solid = std::is_same_v<S, Torus>;
  Crossings x;
  x.solid = solid;
  const QPoly p = along(s, r);
  if (solid) x.inside_at_tmin = sgn(eval(p, r.tmin)) <= 0;
  const ExactRoots roots = real_roots_in(p, r.tmin, r.tmax);
  if (roots.zero) {
    auto h = first_hit(s, r, q);
    return single_event(std::move(h), ts, normals);
  }
  for (std::size_t k = 0; k < roots.t.size(); ++k) {
    const QuadNum& t = roots.t[k];
    const int m = roots.mult[k];
    EventKind kind = EventKind::cross;
    if (m % 2 == 0) kind = EventKind::touch;
    else if (solid) kind = sign_after(p, t, m) < 0 ? EventKind::enter : EventKind::leave;
    ExactHit h = make_hit(s, r, q, t);
    h.hit.tangent = m > 1;
    if (normals) normals->push_back(h.normal_exact);
    x.events.push_back({h.hit, kind, -1});
    if (ts) ts->push_back(t);
  }
  return x;
}

}  // namespace

std::optional<ExactHit> intersect_exact(const Torus& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return first_hit(s, r, q);
}
std::optional<ExactHit> intersect_exact(const Algebraic& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return first_hit(s, r, q);
}
Crossings crossings(const Torus& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return all_crossings(s, r, q, ts, normals);
}
Crossings crossings(const Algebraic& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return all_crossings(s, r, q, ts, normals);
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_BY_FILTER(Torus)
RAYCERT_CERTIFIED_BY_FILTER(Algebraic)
