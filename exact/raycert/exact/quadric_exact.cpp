// Exact quadrics in GMP rationals and quadratic-field numbers (no CGAL).
#include "raycert/exact/quadric_exact.h"
#include "raycert/exact/certified_impl.h"
#include "raycert/intersect/quadric.h"
#include "raycert/intersect/sphere.h"

#include <mpfr.h>

#include <cmath>


#include "raycert/exact/algebraic.h"
#include "raycert/exact/rounding.h"
#include "raycert/exact/unit_impl.h"

namespace raycert::exact {
namespace {

using V = std::array<mpq_class, 3>;

// d = n/m in lowest terms is a square iff n and m are: then √d is rational.
bool rational_sqrt(const mpq_class& d, mpq_class& root) {
  if (!mpz_perfect_square_p(d.get_num_mpz_t()) || !mpz_perfect_square_p(d.get_den_mpz_t())) return false;
  mpz_class n, m;
  mpz_sqrt(n.get_mpz_t(), d.get_num_mpz_t());
  mpz_sqrt(m.get_mpz_t(), d.get_den_mpz_t());
  root = mpq_class(n, m);
  root.canonicalize();
  return true;
}

// The coefficients A, B, C of A·t² + 2B·t + C for x·Q·xᵀ along the ray (w = 1 for the
// origin, 0 for the direction): A = p1ᵀQp1, B = p1ᵀQP0, C = P0ᵀQP0.
void coefficients(const Quadric& s, const ExactRay& r, mpq_class& A, mpq_class& B, mpq_class& C) {
  mpq_class Q[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Q[i][j] = s.at(i, j);
  const mpq_class o[4] = {r.origin[0], r.origin[1], r.origin[2], 1};
  const mpq_class d[4] = {r.dir[0], r.dir[1], r.dir[2], 0};
  mpq_class Qo[4], Qd[4];
  for (int i = 0; i < 4; ++i) {
    Qo[i] = 0;
    Qd[i] = 0;
    for (int j = 0; j < 4; ++j) {
      Qo[i] += Q[i][j] * o[j];
      Qd[i] += Q[i][j] * d[j];
    }
  }
  A = 0;
  B = 0;
  C = 0;
  for (int i = 0; i < 4; ++i) {
    A += d[i] * Qd[i];
    B += d[i] * Qo[i];
    C += o[i] * Qo[i];
  }
}

void coefficients(const Sphere& s, const ExactRay& r, mpq_class& A, mpq_class& B, mpq_class& C) {
  A = 0;
  B = 0;
  C = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const mpq_class f = r.origin[i] - mpq_class(s.center[int(i)]);
    A += r.dir[i] * r.dir[i];
    B += f * r.dir[i];
    C += f * f;
  }
  const mpq_class R(s.radius);
  C -= R * R;
}

}  // namespace

// The point P0 + t·p1, one coordinate.
QuadNum coord(const ExactRay& r, std::size_t i, const QuadNum& t) { return affine(r.origin[i], r.dir[i], t); }

// x = p + q·√d at the precision of `out`, each step rounded to nearest; tmp is scratch.
void set_mpfr(mpfr_t out, mpfr_t tmp, const QuadNum& x) {
  if (x.root) {
    approximate(out, x);
    return;
  }
  mpfr_set_q(out, x.d.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(out, out, MPFR_RNDN);
  mpfr_set_q(tmp, x.q.get_mpq_t(), MPFR_RNDN);
  mpfr_mul(out, out, tmp, MPFR_RNDN);
  mpfr_set_q(tmp, x.p.get_mpq_t(), MPFR_RNDN);
  mpfr_add(out, out, tmp, MPFR_RNDN);
}


// A vector of quadratic-field numbers to a unit double vector, 256 bits.
Vec3d unit_of(const std::array<QuadNum, 3>& n) {
  mpfr_t c[3], tmp;
  mpfr_init2(tmp, 256);
  for (int i = 0; i < 3; ++i) {
    mpfr_init2(c[i], 256);
    set_mpfr(c[i], tmp, n[std::size_t(i)]);
  }
  const Vec3d out = round_unit(c);
  for (auto& x : c) mpfr_clear(x);
  mpfr_clear(tmp);
  return out;
}

namespace {

// ∇(x·Q·xᵀ)/2 = (Q·x)_{0..2} at the point x(t).
std::array<QuadNum, 3> gradient(const Quadric& s, const ExactRay& r, const QuadNum& t) {
  std::array<QuadNum, 3> g;
  for (int i = 0; i < 3; ++i) {
    mpq_class a = s.at(i, 3), b = 0;  // a + b·t
    for (int j = 0; j < 3; ++j) {
      a += mpq_class(s.at(i, j)) * r.origin[std::size_t(j)];
      b += mpq_class(s.at(i, j)) * r.dir[std::size_t(j)];
    }
    g[std::size_t(i)] = affine(a, b, t);
  }
  return g;
}

std::array<QuadNum, 3> gradient(const Sphere& s, const ExactRay& r, const QuadNum& t) {
  std::array<QuadNum, 3> g;
  for (std::size_t i = 0; i < 3; ++i) g[i] = affine(r.origin[i] - mpq_class(s.center[int(i)]), r.dir[i], t);
  return g;
}

// [u,v] on the sphere (SEED-NOTES §13) from the exact point, in 256-bit MPFR, rounded:
// v = arccos(−N·P)/π, θ = arccos((E·N)/sin(πv))/(2π), u = θ if (P × E)·N > 0 else 1 − θ.
// At the poles (sin(πv) = 0) u = 0; on the seam the exact sign of (P × E)·N is 0 and u = θ = 0.
void sphere_uv(const Sphere& s, const std::array<QuadNum, 3>& g, Hit& h) {
  mpfr_t n[3], P[3], E[3], len, tmp, a, b;
  for (int i = 0; i < 3; ++i) {
    mpfr_inits2(256, n[i], P[i], E[i], static_cast<mpfr_ptr>(nullptr));
  }
  mpfr_inits2(256, len, tmp, a, b, static_cast<mpfr_ptr>(nullptr));
  auto normalise = [&](mpfr_t* v) {
    mpfr_set_zero(len, 1);
    for (int i = 0; i < 3; ++i) {
      mpfr_sqr(tmp, v[i], MPFR_RNDN);
      mpfr_add(len, len, tmp, MPFR_RNDN);
    }
    mpfr_sqrt(len, len, MPFR_RNDN);
    for (int i = 0; i < 3; ++i) mpfr_div(v[i], v[i], len, MPFR_RNDN);
  };
  for (int i = 0; i < 3; ++i) {
    set_mpfr(n[i], tmp, g[std::size_t(i)]);
    mpfr_set_d(P[i], s.pole[i], MPFR_RNDN);
    mpfr_set_d(E[i], s.equator[i], MPFR_RNDN);
  }
  normalise(n);
  normalise(P);
  normalise(E);
  // −N·P, clamped to [−1, 1]
  mpfr_set_zero(a, 1);
  for (int i = 0; i < 3; ++i) {
    mpfr_mul(tmp, n[i], P[i], MPFR_RNDN);
    mpfr_sub(a, a, tmp, MPFR_RNDN);
  }
  if (mpfr_cmp_si(a, 1) > 0) mpfr_set_si(a, 1, MPFR_RNDN);
  if (mpfr_cmp_si(a, -1) < 0) mpfr_set_si(a, -1, MPFR_RNDN);
  mpfr_acos(b, a, MPFR_RNDN);  // π·v
  mpfr_const_pi(tmp, MPFR_RNDN);
  mpfr_div(a, b, tmp, MPFR_RNDN);
  h.v = mpfr_get_d(a, MPFR_RNDN);
  mpfr_sin(b, b, MPFR_RNDN);  // sin(πv)
  double u = 0;
  if (mpfr_cmp_d(b, 0x1p-200) > 0) {
    mpfr_set_zero(a, 1);
    for (int i = 0; i < 3; ++i) {
      mpfr_mul(tmp, E[i], n[i], MPFR_RNDN);
      mpfr_add(a, a, tmp, MPFR_RNDN);
    }
    mpfr_div(a, a, b, MPFR_RNDN);
    if (mpfr_cmp_si(a, 1) > 0) mpfr_set_si(a, 1, MPFR_RNDN);
    if (mpfr_cmp_si(a, -1) < 0) mpfr_set_si(a, -1, MPFR_RNDN);
    mpfr_acos(a, a, MPFR_RNDN);
    mpfr_const_pi(tmp, MPFR_RNDN);
    mpfr_div(a, a, tmp, MPFR_RNDN);
    mpfr_div_ui(a, a, 2, MPFR_RNDN);  // θ
    // (P × E)·N
    mpfr_set_zero(b, 1);
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      mpfr_mul(tmp, P[j], E[k], MPFR_RNDN);
      mpfr_t t2;
      mpfr_init2(t2, 256);
      mpfr_mul(t2, P[k], E[j], MPFR_RNDN);
      mpfr_sub(tmp, tmp, t2, MPFR_RNDN);
      mpfr_mul(tmp, tmp, n[i], MPFR_RNDN);
      mpfr_add(b, b, tmp, MPFR_RNDN);
      mpfr_clear(t2);
    }
    if (mpfr_sgn(b) < 0 && mpfr_sgn(a) != 0) mpfr_ui_sub(a, 1, a, MPFR_RNDN);
    u = mpfr_get_d(a, MPFR_RNDN);
  }
  h.u = u;
  h.has |= out::uv;
  for (int i = 0; i < 3; ++i) mpfr_clears(n[i], P[i], E[i], static_cast<mpfr_ptr>(nullptr));
  mpfr_clears(len, tmp, a, b, static_cast<mpfr_ptr>(nullptr));
}

template <class S>
ExactHit make_hit(const S& s, const ExactRay& r, Query q, const QuadNum& t) {
  ExactHit out;
  out.t = t;
  Hit& h = out.hit;
  h.t = nearest_double(t);
  h.has = out::t;
  if (q.wants(out::point)) {
    for (std::size_t i = 0; i < 3; ++i) h.point[int(i)] = nearest_double(coord(r, i, t));
    h.has |= out::point;
  }
  if (q.wants(out::normal) || q.wants(out::uv)) {
    const auto g = gradient(s, r, t);
    if (q.wants(out::normal)) {
      h.normal = unit_of(g);
      out.normal_exact = g;
      h.has |= out::normal;
    }
    if constexpr (std::is_same_v<S, Sphere>)
      if (q.wants(out::uv)) sphere_uv(s, g, h);
  }
  return out;
}

template <class S>
std::optional<ExactHit> first_hit(const S& s, const ExactRay& r, Query q) {
  mpq_class A, B, C;
  coefficients(s, r, A, B, C);
  const Roots roots = solve_quadratic(A, B, C);
  if (roots.whole_line) {
    ExactHit h = make_hit(s, r, q, QuadNum::rational(r.tmin));
    h.hit.degenerate = true;
    return h;
  }
  for (const QuadNum& t : roots.t) {
    if (compare(t, r.tmin) < 0) continue;
    if (r.tmax && compare(t, *r.tmax) > 0) return std::nullopt;
    ExactHit h = make_hit(s, r, q, t);
    h.hit.tangent = roots.double_root;
    return h;
  }
  return std::nullopt;
}

template <class S>
Crossings all_crossings(const S& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                        std::vector<std::array<QuadNum, 3>>* normals, bool solid) {
  Crossings x;
  x.solid = solid;
  mpq_class A, B, C;
  coefficients(s, r, A, B, C);
  const Roots roots = solve_quadratic(A, B, C);
  if (solid) {
    // the sphere: inside between the roots (A > 0); P(tmin) inside iff C(tmin) ≤ 0
    const mpq_class f = A * r.tmin * r.tmin + 2 * B * r.tmin + C;
    x.inside_at_tmin = sgn(f) <= 0;
  }
  if (roots.whole_line) {
    ExactHit h = make_hit(s, r, q, QuadNum::rational(r.tmin));
    if (normals) normals->push_back(h.normal_exact);
    x.events.push_back({h.hit, EventKind::touch, -1});
    if (ts) ts->push_back(QuadNum::rational(r.tmin));
    return x;
  }
  for (std::size_t k = 0; k < roots.t.size(); ++k) {
    const QuadNum& t = roots.t[k];
    if (compare(t, r.tmin) < 0 || (r.tmax && compare(t, *r.tmax) > 0)) continue;
    EventKind kind = EventKind::cross;
    if (roots.double_root) kind = EventKind::touch;
    else if (solid) kind = k == 0 ? EventKind::enter : EventKind::leave;
    ExactHit h = make_hit(s, r, q, t);
    if (normals) normals->push_back(h.normal_exact);
    x.events.push_back({h.hit, kind, -1});
    if (ts) ts->push_back(t);
  }
  return x;
}

}  // namespace

Roots solve_quadratic(const mpq_class& A, const mpq_class& B, const mpq_class& C) {
  Roots out;
  if (sgn(A) == 0) {
    if (sgn(B) == 0) {
      out.whole_line = sgn(C) == 0;
      return out;
    }
    out.t.push_back(QuadNum::rational(-C / (2 * B)));
    return out;
  }
  const mpq_class disc = B * B - A * C;  // Δ/4
  const int sd = sgn(disc);
  if (sd < 0) return out;
  if (sd == 0) {
    out.t.push_back(QuadNum::rational(-B / A));
    out.double_root = true;
    return out;
  }
  // t = (−B ± √disc)/A, the smaller first
  mpq_class root;
  const mpq_class p = -B / A, q = 1 / A;
  if (rational_sqrt(disc, root)) {
    mpq_class a = p - q * root, b = p + q * root;
    if (a > b) std::swap(a, b);
    out.t = {QuadNum::rational(a), QuadNum::rational(b)};
  } else {
    const mpq_class qa = abs(q);
    out.t = {QuadNum{p, -qa, disc}, QuadNum{p, qa, disc}};
  }
  return out;
}

std::optional<ExactHit> intersect_exact(const Quadric& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return first_hit(s, r, q);
}
std::optional<ExactHit> intersect_exact(const Sphere& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return first_hit(s, r, q);
}
Crossings crossings(const Quadric& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return all_crossings(s, r, q, ts, normals, false);
}
Crossings crossings(const Sphere& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return all_crossings(s, r, q, ts, normals, true);
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_BY_FILTER(Quadric)
RAYCERT_CERTIFIED_BY_FILTER(Sphere)

