// The capped solids (cylinder and cone, SEED-NOTES §14) in the exact tier, and their
// certified tier (the filter of intersect/capped.cpp, exact where it is undecided): the
// side's roots as quadratic-field numbers (quadric_exact.h), the caps' t as rationals,
// compared exactly by the interval logic of capped_sets.h over exact numbers (a tie is
// the rim: the cap is reported, boundary = true); a ray through the cone's apex is a
// touch. Each output rounded from the exact value (u and a cap's v through 256-bit MPFR).
#include <mpfr.h>

#include <cmath>

#include "raycert/exact/certified_impl.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/exact/rounding.h"
#include "raycert/intersect/capped_sets.h"
#include "raycert/intersect/cone.h"
#include "raycert/intersect/cylinder.h"

namespace raycert::exact {
// --- cylinder and cone -------------------------------------------------------------
namespace {

using detail::CEvent;
using detail::SideSet;
using detail::SlabSet;
using detail::Surf;

struct ExactKernel {
  using N = QuadNum;
  std::optional<int> cmp(const QuadNum& a, const QuadNum& b) const { return compare(a, b); }
  void widen(QuadNum&, const QuadNum&) const {}
};
using CappedE = detail::Capped<ExactKernel>;

template <class S>
constexpr bool is_cone = std::is_same_v<S, Cone>;

template <class S>
SideSet<QuadNum> side_set(const S&, const ExactRay& r) {
  const auto& o = r.origin;
  const auto& d = r.dir;
  mpq_class A = d[0] * d[0] + d[1] * d[1], B = o[0] * d[0] + o[1] * d[1], C = o[0] * o[0] + o[1] * o[1];
  if constexpr (is_cone<S>) {
    A -= d[2] * d[2];
    B -= o[2] * d[2];
    C -= o[2] * o[2];
  } else {
    C -= 1;
  }
  const Roots rt = solve_quadratic(A, B, C);
  SideSet<QuadNum> s;
  if (rt.whole_line) {
    s.kind = SideSet<QuadNum>::on_surface;
    return s;
  }
  const int sa = sgn(A);
  if (sa == 0) {  // F(t) = 2B·t + C
    if (rt.t.empty()) s.kind = sgn(C) < 0 ? SideSet<QuadNum>::all : SideSet<QuadNum>::none;
    else {
      s.kind = sgn(B) > 0 ? SideSet<QuadNum>::below : SideSet<QuadNum>::above;
      s.r0 = rt.t[0];
    }
    return s;
  }
  if (rt.t.empty()) {
    s.kind = sa > 0 ? SideSet<QuadNum>::none : SideSet<QuadNum>::all;
    return s;
  }
  s.r0 = rt.t[0];
  s.r1 = rt.t.back();
  if (sa > 0) s.kind = rt.double_root ? SideSet<QuadNum>::point : SideSet<QuadNum>::between;
  else {
    s.kind = SideSet<QuadNum>::outside;
    s.double_root = rt.double_root;
  }
  return s;
}

SlabSet<QuadNum> slab_set(double zmin, double zmax, const ExactRay& r) {
  SlabSet<QuadNum> z;
  const mpq_class& z0 = r.origin[2];
  const mpq_class& z1 = r.dir[2];
  const bool has_lo = std::isfinite(zmin), has_hi = std::isfinite(zmax);
  if (sgn(z1) == 0) {
    if (has_lo && z0 == zmin) z.kind = SlabSet<QuadNum>::in_lo;
    else if (has_hi && z0 == zmax) z.kind = SlabSet<QuadNum>::in_hi;
    else if ((!has_lo || z0 > zmin) && (!has_hi || z0 < zmax)) z.kind = SlabSet<QuadNum>::all;
    else z.kind = SlabSet<QuadNum>::none;
    return z;
  }
  std::optional<QuadNum> tlo, thi;
  if (has_lo) tlo = QuadNum::rational((mpq_class(zmin) - z0) / z1);
  if (has_hi) thi = QuadNum::rational((mpq_class(zmax) - z0) / z1);
  detail::order_caps(z, tlo, thi, sgn(z1) > 0);
  return z;
}

// u = atan2(y, x)/2π in [0, 1) and, on a cap of radius R, v = √(x² + y²)/R, from the
// exact point in 256-bit MPFR.
void capped_uv(const std::array<QuadNum, 3>& P, Surf surf, double cap_radius, Hit& h) {
  mpfr_t x, y, a, tmp;
  mpfr_inits2(256, x, y, a, tmp, static_cast<mpfr_ptr>(nullptr));
  set_mpfr(x, tmp, P[0]);
  set_mpfr(y, tmp, P[1]);
  h.u = 0;
  if (sign(P[0]) != 0 || sign(P[1]) != 0) {
    mpfr_atan2(a, y, x, MPFR_RNDN);
    mpfr_const_pi(tmp, MPFR_RNDN);
    mpfr_div(a, a, tmp, MPFR_RNDN);
    mpfr_div_ui(a, a, 2, MPFR_RNDN);
    if (mpfr_sgn(a) < 0) mpfr_add_ui(a, a, 1, MPFR_RNDN);
    h.u = mpfr_get_d(a, MPFR_RNDN);
    if (h.u == 1) h.u = std::nextafter(1.0, 0.0);  // [0, 1)
  }
  if (surf == Surf::lo || surf == Surf::hi) {
    if (cap_radius == 0) h.v = 0;
    else {
      mpfr_sqr(a, x, MPFR_RNDN);
      mpfr_sqr(tmp, y, MPFR_RNDN);
      mpfr_add(a, a, tmp, MPFR_RNDN);
      mpfr_sqrt(a, a, MPFR_RNDN);
      mpfr_div_d(a, a, cap_radius, MPFR_RNDN);
      h.v = mpfr_get_d(a, MPFR_RNDN);
    }
  }
  mpfr_clears(x, y, a, tmp, static_cast<mpfr_ptr>(nullptr));
}

template <class S>
ExactHit make_capped_hit(const S& s, const ExactRay& r, Query q, const CEvent<QuadNum>& e) {
  ExactHit out;
  out.t = e.t;
  Hit& h = out.hit;
  h.t = nearest_double(e.t);
  h.has = out::t;
  h.boundary = e.boundary;
  h.tangent = e.tangent;
  h.degenerate = e.degenerate;
  std::array<QuadNum, 3> P;
  for (std::size_t i = 0; i < 3; ++i) P[i] = coord(r, i, e.t);
  Surf surf = e.surf;
  if constexpr (is_cone<S>)
    if (sign(P[0]) == 0 && sign(P[1]) == 0 && sign(P[2]) == 0) {
      surf = Surf::apex;
      h.boundary = true;
    }
  if (q.wants(out::point)) {
    for (std::size_t i = 0; i < 3; ++i) h.point[int(i)] = nearest_double(P[i]);
    h.has |= out::point;
  }
  if (q.wants(out::normal)) {
    std::array<QuadNum, 3> g;
    switch (surf) {
      case Surf::side:
        g = {P[0], P[1], QuadNum::rational(0)};
        if constexpr (is_cone<S>) g[2] = affine(0, -1, P[2]);
        break;
      case Surf::lo: g = {QuadNum::rational(0), QuadNum::rational(0), QuadNum::rational(-1)}; break;
      case Surf::hi: g = {QuadNum::rational(0), QuadNum::rational(0), QuadNum::rational(1)}; break;
      case Surf::apex:
        g = {QuadNum::rational(0), QuadNum::rational(0), QuadNum::rational(s.zmax > 0 ? -1 : 1)};
        break;
    }
    h.normal = unit_of(g);
    out.normal_exact = g;
    h.has |= out::normal;
  }
  if (q.wants(out::uv)) {
    const bool capped = std::isfinite(s.zmin) && std::isfinite(s.zmax);
    if (surf == Surf::side || surf == Surf::apex) {
      h.v = capped ? nearest_double(affine(-mpq_class(s.zmin) / (mpq_class(s.zmax) - mpq_class(s.zmin)),
                                           1 / (mpq_class(s.zmax) - mpq_class(s.zmin)), P[2]))
                   : nearest_double(P[2]);
    }
    double R = 1;
    if constexpr (is_cone<S>) R = std::abs(surf == Surf::lo ? s.zmin : s.zmax);
    capped_uv(P, surf, R, h);
    h.has |= out::uv;
  }
  return out;
}

template <class S>
auto capped_events(const S& s, const ExactRay& r, bool* inside) {
  const auto pieces = CappedE::combine(ExactKernel{}, side_set(s, r), slab_set(s.zmin, s.zmax, r));
  std::optional<QuadNum> tmax;
  if (r.tmax) tmax = QuadNum::rational(*r.tmax);
  return CappedE::events(ExactKernel{}, *pieces, QuadNum::rational(r.tmin), tmax, inside);
}

template <class S>
std::optional<ExactHit> capped_first(const S& s, const ExactRay& r, Query q) {
  const auto ev = capped_events(s, r, nullptr);
  if (ev->empty()) return std::nullopt;
  return make_capped_hit(s, r, q, ev->front());
}

template <class S>
Crossings capped_crossings(const S& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                           std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x;
  x.solid = true;
  const auto ev = capped_events(s, r, &x.inside_at_tmin);
  for (const auto& e : *ev) {
    ExactHit h = make_capped_hit(s, r, q, e);
    if (normals) normals->push_back(h.normal_exact);
    x.events.push_back({h.hit, e.kind, -1});
    if (ts) ts->push_back(e.t);
  }
  return x;
}

}  // namespace

std::optional<ExactHit> intersect_exact(const Cylinder& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return capped_first(s, r, q);
}
std::optional<ExactHit> intersect_exact(const Cone& s, const ExactRay& r, Query q, long* prim) {
  if (prim) *prim = -1;
  return capped_first(s, r, q);
}
Crossings crossings(const Cylinder& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return capped_crossings(s, r, q, ts, normals);
}
Crossings crossings(const Cone& s, const ExactRay& r, Query q, std::vector<QuadNum>* ts,
                    std::vector<std::array<QuadNum, 3>>* normals) {
  return capped_crossings(s, r, q, ts, normals);
}

}  // namespace raycert::exact

// The certified tier: the filter, exact where it is undecided.
RAYCERT_CERTIFIED_BY_FILTER(Cylinder)
RAYCERT_CERTIFIED_BY_FILTER(Cone)
