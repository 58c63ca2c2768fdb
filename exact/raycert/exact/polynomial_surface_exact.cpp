// The exact tier of the torus and the algebraic surface: the polynomial along the ray with
// exact rational coefficients (intersect/polynomial_along.h on mpq_class, the origin not
// moved: nothing is lost in rationals), its real roots with exact multiplicities from
// CGAL's Algebraic_kernel_d_1 (algebraic_roots.cpp), t and the point correctly rounded,
// the normal the gradient at the exact point (a polynomial in the root) through 256-bit
// MPFR, the torus's [u,v] from the point in 256-bit MPFR. The surface of revolution: each
// piece's K*(s) exactly, its roots in [0, 1], t = (z(s) − z0)/z1 (or, horizontally, the t's of
// ρ(t) = r(s)²). And their certified tier.
#include <mpfr.h>

#include <gmpxx.h>

#include "raycert/exact/algebraic.h"
#include "raycert/exact/certified_impl.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/exact/implicit_exact.h"
#include "raycert/intersect/algebraic.h"
#include "raycert/intersect/implicit.h"
#include "raycert/intersect/revolution.h"
#include "raycert/exact/rounding.h"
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

// A polynomial implicit formula (Expr::polynomial()) evaluated on polynomials in t with
// rational coefficients: expr.h's eval on this type gives F*(t) exactly, and on Dual of it
// the gradient along the ray. Only + − * ^n and division by a constant occur in such a
// formula; the other operations are never reached (the parser's degree says so).
struct TPoly {
  QPoly p;
  TPoly() = default;
  TPoly(double c) : p{mpq_class(c)} { trim(p); }  // NOLINT(google-explicit-constructor)
  explicit TPoly(QPoly q) : p(std::move(q)) { trim(p); }
};
TPoly operator+(const TPoly& a, const TPoly& b) { return TPoly(add(a.p, b.p)); }
TPoly operator-(const TPoly& a) { return TPoly(scale(a.p, mpq_class(-1))); }
TPoly operator-(const TPoly& a, const TPoly& b) { return a + (-b); }
TPoly operator*(const TPoly& a, const TPoly& b) { return TPoly(mul(a.p, b.p)); }
TPoly operator/(const TPoly& a, const TPoly& b) {
  if (b.p.size() > 1) throw std::logic_error("implicit: division by a non-constant in a polynomial formula");
  if (b.p.empty()) throw PolynomialDividesByZero{};
  return TPoly(scale(a.p, 1 / b.p[0]));
}
TPoly ipow(const TPoly& x, int n) {
  if (n < 0) throw std::logic_error("implicit: a negative power in a polynomial formula");
  return ipow_by_squaring(x, n);
}
[[noreturn]] TPoly not_polynomial() { throw std::logic_error("implicit: a function in a polynomial formula"); }
TPoly sin(const TPoly&) { not_polynomial(); }
TPoly cos(const TPoly&) { not_polynomial(); }
TPoly tan(const TPoly&) { not_polynomial(); }
TPoly exp(const TPoly&) { not_polynomial(); }
TPoly log(const TPoly&) { not_polynomial(); }
TPoly sqrt(const TPoly&) { not_polynomial(); }
TPoly abs(const TPoly&) { not_polynomial(); }
TPoly sign_of(const TPoly&) { not_polynomial(); }
TPoly pow(const TPoly&, const TPoly&) { not_polynomial(); }

QPoly along(const Implicit& s, const ExactRay& r) {
  std::vector<TPoly> scratch;
  const TPoly f = eval(*s.f, TPoly(QPoly{r.origin[0], r.dir[0]}), TPoly(QPoly{r.origin[1], r.dir[1]}),
                       TPoly(QPoly{r.origin[2], r.dir[2]}), scratch);
  return f.p;
}
std::array<QPoly, 3> gradient(const Implicit& s, const ExactRay& r) {
  using D = Dual<TPoly, 3>;
  std::vector<D> scratch;
  std::array<D, 3> x;
  for (std::size_t i = 0; i < 3; ++i) x[i] = D::variable(TPoly(QPoly{r.origin[i], r.dir[i]}), int(i));
  const D g = eval(*s.f, x[0], x[1], x[2], scratch);
  return {g.d[0].p, g.d[1].p, g.d[2].p};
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


// --- the surface of revolution ---------------------------------------------------------
QPoly bezier_q(const SurfaceOfRevolution& S, int k, int axis) {
  mpq_class c[4];
  bezier_power(S, k, axis, c);
  QPoly p(c, c + 4);
  trim(p);
  return p;
}

QPoly minus_const(QPoly p, const mpq_class& c) {
  if (p.empty()) p.resize(1);
  p[0] -= c;
  trim(p);
  return p;
}

// The t's (increasing) where the ray's r² = ρ(t) = b·t² + 2e·t + f equals w: a quadratic
// in Q when w is rational; else the real roots of χ_w(ρ(t)), χ_w the characteristic
// polynomial of w, at which ρ is w exactly (the others belong to w's conjugates).
std::vector<QuadNum> ts_where_rho_is(const RayConic<mpq_class>& q, const QuadNum& w) {
  if (w.is_rational()) return solve_quadratic(q.b, q.e, q.f - w.p).t;
  const QPoly chi = characteristic(w.c, w.root->poly);
  const QPoly rho = {q.f, 2 * q.e, q.b};
  QPoly composed;
  for (std::size_t k = chi.size(); k-- > 0;) composed = add(mul(composed, rho), QPoly{chi[k]});
  std::vector<QuadNum> out;
  for (const QuadNum& t : real_roots_in(composed, std::nullopt, std::nullopt).t)
    if (compare(at(rho, t), w) == 0) out.push_back(t);
  return out;
}

struct RevEvent {
  QuadNum t;
  int piece;
  QuadNum s;  // the profile parameter (for the normal and v)
  bool touch = false, degenerate = false;
};

bool in_ray_range(const ExactRay& r, const QuadNum& t) { return compare(t, r.tmin) >= 0 && (!r.tmax || compare(t, *r.tmax) <= 0); }

// The first t of {t : lo ≤ ρ(t) ≤ hi} ∩ [tmin, tmax], if any (a horizontal ray in the plane of
// a horizontal piece, an annulus lo ≤ r² ≤ hi): ρ is a convex quadratic (b > 0), so the set is
// [t1, t2] minus (t3, t4) with ρ(t1,2) = hi and ρ(t3,4) = lo.
std::optional<QuadNum> first_in_annulus(const RayConic<mpq_class>& q, const QuadNum& lo, const QuadNum& hi,
                                        const ExactRay& r) {
  const std::vector<QuadNum> outer = ts_where_rho_is(q, hi), inner = ts_where_rho_is(q, lo);
  if (outer.empty()) return std::nullopt;
  const QuadNum& t1 = outer.front();
  const QuadNum& t2 = outer.back();
  std::vector<std::pair<QuadNum, QuadNum>> pieces;
  if (inner.size() == 2) pieces = {{t1, inner[0]}, {inner[1], t2}};
  else pieces = {{t1, t2}};
  for (const auto& [a, b] : pieces) {
    const QuadNum from = compare(a, r.tmin) >= 0 ? a : QuadNum(r.tmin);
    if (compare(from, b) <= 0 && (!r.tmax || compare(from, *r.tmax) <= 0)) return from;
  }
  return std::nullopt;
}

// A ray through the joint of pieces k and k + 1 (the control point P_3k+3, at radius r_j): in
// the rz plane it crosses the profile there iff the two pieces leave the joint on opposite
// sides of the ray's direction D = (dr/dt, z1) — their directions A (back along piece k) and
// B (along piece k + 1) towards the first control point distinct from the joint (a Bézier's
// end tangent, also where the end is stationary). r·dr/dt = e + b·t (exact), so the sides
// are the signs of (e + b·t)·A_z − z1·r_j·A_r. On the axis (r_j = 0) it crosses.
bool joint_crosses(const SurfaceOfRevolution& S, const RayConic<mpq_class>& q, const mpq_class& z1, int k,
                   const QuadNum& t) {
  const auto& J = S.control(k + 1, 0);
  if (J[0] == 0) return true;
  auto away = [&](int first, int step) {  // the first control point distinct from the joint
    for (int i = 1; i <= 3; ++i) {
      const auto& c = S.profile[std::size_t(first + step * i)];
      if (c != J) return std::array<mpq_class, 2>{mpq_class(c[0]) - J[0], mpq_class(c[1]) - J[1]};
    }
    return std::array<mpq_class, 2>{0, 0};
  };
  const int j = 3 * (k + 1);
  const auto A = away(j, -1), B = away(j, 1);
  const QuadNum rdr = affine(q.e, q.b, t);  // e + b·t
  const mpq_class rj = J[0];
  auto side = [&](const std::array<mpq_class, 2>& v) { return sign(affine(-z1 * rj * v[0], v[1], rdr)); };
  return side(A) * side(B) < 0;
}

std::vector<RevEvent> revolution_events(const SurfaceOfRevolution& S, const ExactRay& r) {
  mpq_class o[3], d[3];
  ray_of(r, o, d);
  const RayConic<mpq_class> q = ray_conic(o, d);
  std::vector<RevEvent> ev;
  for (int k = 0; k < S.pieces(); ++k) {
    const QPoly R = bezier_q(S, k, 0), Z = bezier_q(S, k, 1);
    if (sgn(d[2]) != 0) {
      mpq_class c7[7];
      revolution_along(S, k, q, c7);
      QPoly K(c7, c7 + 7);
      trim(K);
      const QPoly tz = scale(minus_const(Z, o[2]), 1 / d[2]);  // t(s) = (z(s) − z0)/z1
      const ExactRoots roots = real_roots_in(K, mpq_class(0), mpq_class(1));
      if (roots.zero) {
        // the ray lies in the surface along this piece (a generator of a cone or cylinder
        // piece): the first t of the overlap of t(s), s ∈ [0, 1], with [tmin, tmax]
        QuadNum ta(eval(tz, 0)), tb(eval(tz, 1));
        if (compare(ta, tb) > 0) std::swap(ta, tb);
        const QuadNum from = compare(ta, r.tmin) >= 0 ? ta : QuadNum(r.tmin);
        if (compare(from, tb) <= 0 && in_ray_range(r, from)) {
          // its s: the root of z(s) = z0 + z1·t in [0, 1] (t is rational here)
          QuadNum s(mpq_class(1, 2));
          const ExactRoots sr = real_roots_in(minus_const(Z, o[2] + d[2] * from.p), mpq_class(0), mpq_class(1));
          if (!sr.t.empty()) s = sr.t.front();
          ev.push_back({from, k, s, true, true});
        }
        continue;
      }
      for (std::size_t j = 0; j < roots.t.size(); ++j) {
        const QuadNum t = at(tz, roots.t[j]);
        // on the axis (r(s) = 0, a pole) K* = …·r(s)² counts the one crossing twice
        const int m = sign(at(R, roots.t[j])) == 0 ? roots.mult[j] / 2 : roots.mult[j];
        if (in_ray_range(r, t)) ev.push_back({t, k, roots.t[j], m % 2 == 0, false});
      }
    } else {
      // horizontal: z(s) = z0, then the circle of radius r(s) at the t's of ρ(t) = r(s)²
      const ExactRoots roots = real_roots_in(minus_const(Z, o[2]), mpq_class(0), mpq_class(1));
      if (roots.zero) {
        // the piece is flat at z0 (an annulus between its smallest and largest r) and the ray
        // lies in its plane
        std::vector<QuadNum> rs = {QuadNum(eval(R, 0)), QuadNum(eval(R, 1))};
        for (const QuadNum& c : real_roots_in(derivative(R), mpq_class(0), mpq_class(1)).t) rs.push_back(at(R, c));
        QuadNum lo = rs[0], hi = rs[0];
        for (const QuadNum& x : rs) {
          if (compare(x, lo) < 0) lo = x;
          if (compare(x, hi) > 0) hi = x;
        }
        const QPoly sq = {0, 0, 1};
        // (its s is not needed for the normal, (0, 0, ∓1) on a flat piece; v is the piece's middle)
        if (auto t = first_in_annulus(q, at(sq, lo), at(sq, hi), r)) ev.push_back({*t, k, QuadNum(mpq_class(1, 2)), true, true});
        continue;
      }
      for (std::size_t j = 0; j < roots.t.size(); ++j) {
        const QuadNum w = at(mul(R, R), roots.t[j]);
        const std::vector<QuadNum> ts = ts_where_rho_is(q, w);
        for (const QuadNum& t : ts)
          if (in_ray_range(r, t)) ev.push_back({t, k, roots.t[j], roots.mult[j] % 2 == 0 || ts.size() == 1, false});
      }
    }
  }
  std::stable_sort(ev.begin(), ev.end(), [](const RevEvent& a, const RevEvent& b) { return compare(a.t, b.t) < 0; });
  // one event per distinct t; a joint met from both of its pieces is one event, whose kind
  // the joint rule decides
  std::vector<RevEvent> out;
  for (RevEvent& e : ev) {
    if (!out.empty() && compare(out.back().t, e.t) == 0) {
      RevEvent& p = out.back();
      const int lo = std::min(p.piece, e.piece);
      if (std::abs(p.piece - e.piece) == 1 && !p.degenerate && !e.degenerate) p.touch = !joint_crosses(S, q, d[2], lo, p.t);
      else p.touch = p.touch || e.touch;
      continue;
    }
    out.push_back(std::move(e));
  }
  return out;
}

// x at 300 bits as a rational (an approximation: the normal and [u,v] are 256-bit MPFR values)
mpq_class approx_q(const QuadNum& x) {
  if (x.is_rational()) return x.p;
  mpfr_t v, tmp;
  mpfr_inits2(300, v, tmp, static_cast<mpfr_ptr>(nullptr));
  set_mpfr(v, tmp, x);
  mpq_class out;
  mpfr_get_q(out.get_mpq_t(), v);
  mpfr_clears(v, tmp, static_cast<mpfr_ptr>(nullptr));
  return out;
}

ExactHit revolution_hit(const SurfaceOfRevolution& S, const ExactRay& r, Query q, const RevEvent& e) {
  ExactHit out;
  out.t = e.t;
  Hit& h = out.hit;
  h.t = nearest_double(e.t);
  h.has = out::t;
  h.tangent = e.touch && !e.degenerate;
  h.degenerate = e.degenerate;
  std::array<QuadNum, 3> p;
  for (std::size_t i = 0; i < 3; ++i) p[i] = coord(r, i, e.t);
  if (q.wants(out::point)) {
    for (std::size_t i = 0; i < 3; ++i) h.point[int(i)] = nearest_double(p[i]);
    h.has |= out::point;
  }
  if (q.wants(out::normal) || q.wants(out::uv)) {
    // the normal (z'·x, z'·y, −r'·r) (revolution.h, times r ≥ 0): exactly, when t and s are
    // one root's polynomials (or rational); from 300-bit values otherwise
    const QPoly R = bezier_q(S, e.piece, 0), Z = bezier_q(S, e.piece, 1);
    const QPoly dR = derivative(R), dZ = derivative(Z);
    // each rational or a polynomial in one shared root (a quadratic irrational t, of a
    // horizontal ray, takes the approximate path)
    auto plain = [](const QuadNum& x) { return x.is_rational() || x.root; };
    const bool one_root = plain(e.t) && plain(e.s) && (!e.t.root || !e.s.root || e.t.root == e.s.root);
    if (q.wants(out::normal)) {
      if (one_root && !e.degenerate) {
        const QuadNum rr = at(R, e.s), drr = at(dR, e.s), dzz = at(dZ, e.s);
        if (sign(rr) == 0) {
          out.normal_exact = {QuadNum(0), QuadNum(0), sign(drr) > 0 ? QuadNum(-1) : QuadNum(1)};
        } else {
          // x, y as polynomials in the shared root
          auto times = [](const QuadNum& a, const QuadNum& b) -> QuadNum {
            if (a.is_rational() && b.is_rational()) return QuadNum(a.p * b.p);
            const auto& root = a.root ? a.root : b.root;
            const QPoly pa = a.root ? a.c : QPoly{a.p}, pb = b.root ? b.c : QPoly{b.p};
            return on_root(root, mul(pa, pb));
          };
          out.normal_exact = {times(dzz, p[0]), times(dzz, p[1]), times(QuadNum(-1), times(drr, rr))};
        }
      } else {
        const double s = nearest_double(e.s);
        double pd[3] = {nearest_double(p[0]), nearest_double(p[1]), nearest_double(p[2])}, n[3];
        revolution_normal(S, e.piece, s, pd, n);
        out.normal_exact = {QuadNum(to_rational(n[0])), QuadNum(to_rational(n[1])), QuadNum(to_rational(n[2]))};
      }
      h.normal = unit_of(out.normal_exact);
      h.has |= out::normal;
    }
    if (q.wants(out::uv)) {
      mpfr_t x, y, a, pi2;
      mpfr_inits2(256, x, y, a, pi2, static_cast<mpfr_ptr>(nullptr));
      mpfr_set_q(x, approx_q(p[0]).get_mpq_t(), MPFR_RNDN);
      mpfr_set_q(y, approx_q(p[1]).get_mpq_t(), MPFR_RNDN);
      mpfr_atan2(a, y, x, MPFR_RNDN);
      mpfr_const_pi(pi2, MPFR_RNDN);
      mpfr_mul_2ui(pi2, pi2, 1, MPFR_RNDN);
      mpfr_div(a, a, pi2, MPFR_RNDN);
      if (mpfr_sgn(a) < 0) mpfr_add_ui(a, a, 1, MPFR_RNDN);
      const double uu = mpfr_get_d(a, MPFR_RNDN);
      h.u = uu >= 1 ? 0.0 : uu;
      const mpq_class sv = approx_q(e.s) + e.piece;
      mpfr_set_q(a, sv.get_mpq_t(), MPFR_RNDN);
      mpfr_div_ui(a, a, static_cast<unsigned long>(S.pieces()), MPFR_RNDN);
      h.v = mpfr_get_d(a, MPFR_RNDN);
      h.has |= out::uv;
      mpfr_clears(x, y, a, pi2, static_cast<mpfr_ptr>(nullptr));
    }
  }
  return out;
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

std::optional<ExactHit> implicit_polynomial_first(const Implicit& s, const ExactRay& clipped, Query q) {
  return first_hit(s, clipped, q);
}
Crossings implicit_polynomial_crossings(const Implicit& s, const ExactRay& clipped, Query q, std::vector<QuadNum>* ts,
                                        std::vector<std::array<QuadNum, 3>>* normals) {
  return all_crossings(s, clipped, q, ts, normals);
}

std::optional<ExactHit> intersect_exact(const SurfaceOfRevolution& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  const std::vector<RevEvent> ev = revolution_events(s, r);
  if (ev.empty()) return std::nullopt;
  return revolution_hit(s, r, q, ev.front());
}
Crossings crossings(const SurfaceOfRevolution& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x;
  for (const RevEvent& e : revolution_events(s, r)) {
    ExactHit h = revolution_hit(s, r, q, e);
    x.events.push_back({h.hit, e.touch ? EventKind::touch : EventKind::cross, -1});
    if (ts) ts->push_back(e.t);
    if (normals) normals->push_back(h.normal_exact);
  }
  return x;
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_BY_FILTER(Torus)
RAYCERT_CERTIFIED_BY_FILTER(Algebraic)
RAYCERT_CERTIFIED_BY_FILTER(SurfaceOfRevolution)
