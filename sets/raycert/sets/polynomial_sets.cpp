#include "raycert/sets/polynomial_sets.h"

#include <cmath>

#include "raycert/sets/rng.h"

namespace raycert::sets {
namespace {

constexpr double A = 3.75, B = 1.25;  // the torus's radii (torus.h): equators 5 and 2.5, top circle 3.75

bool is_torus(PolyKind k) {
  return k == PolyKind::torus || k == PolyKind::torus_small || k == PolyKind::torus_large || k == PolyKind::torus_far ||
         k == PolyKind::algebraic_torus;
}
double scale_of(PolyKind k) {
  if (k == PolyKind::torus_small) return 0x1p-13;
  if (k == PolyKind::torus_large) return 0x1p13;
  return 1;
}
const Vec3d far_shift{0x1p20, -0x1p20, 0x1p19};

// The torus (x² + y² + z² − K)² − 4a²(b² − z²) with K = a² + b², written out: every
// coefficient is exact for a = 15/4, b = 5/4.
Algebraic algebraic_torus() {
  const double K = A * A + B * B;
  return make_algebraic({{4, 0, 0, 1},
                         {0, 4, 0, 1},
                         {0, 0, 4, 1},
                         {2, 2, 0, 2},
                         {2, 0, 2, 2},
                         {0, 2, 2, 2},
                         {2, 0, 0, -2 * K},
                         {0, 2, 0, -2 * K},
                         {0, 0, 2, -2 * K + 4 * A * A},
                         {0, 0, 0, K * K - 4 * A * A * B * B}});
}

Object object_of(PolyKind k) {
  const double s = scale_of(k);
  switch (k) {
    case PolyKind::torus:
    case PolyKind::torus_small:
    case PolyKind::torus_large: return make_object("torus", make_torus(A * s, B * s));
    case PolyKind::torus_far:
      return make_object("torus", make_torus(A, B),
                         make_transform({1, 0, 0, far_shift.x, 0, 1, 0, far_shift.y, 0, 0, 1, far_shift.z, 0, 0, 0, 1}));
    case PolyKind::spindle_torus: return make_object("spindle", make_torus(B, A));
    case PolyKind::algebraic_torus: return make_object("algebraic torus", algebraic_torus());
    case PolyKind::cubic:
      return make_object("monkey saddle", make_algebraic({{3, 0, 0, 1}, {1, 2, 0, -3}, {0, 0, 1, -1}}));
    case PolyKind::degree8:
      return make_object("degree 8", make_algebraic({{8, 0, 0, 1}, {0, 8, 0, 1}, {0, 0, 8, 1}, {0, 0, 0, -2}}));
    case PolyKind::capsule: return make_object("capsule", make_surface_of_revolution({{0, -1}, {1.5, -1}, {1.5, 1}, {0, 1}}));
    case PolyKind::vase:
      return make_object("vase", make_surface_of_revolution({{0, 0}, {0.5, 0}, {1, 0}, {1, 0}, {0.5, 1}, {0.5, 2}, {1, 3}}));
  }
  return make_object("torus", make_torus(A, B));
}

// The shape's box in object space.
void box_of(PolyKind k, Vec3d& lo, Vec3d& hi) {
  const double s = scale_of(k);
  if (is_torus(k)) hi = {(A + B) * s, (A + B) * s, B * s};
  else if (k == PolyKind::spindle_torus) hi = {A + B, A + B, A};
  else if (k == PolyKind::cubic) hi = {1.5, 1.5, 3};
  else if (k == PolyKind::capsule) hi = {1.5, 1.5, 1};
  else if (k == PolyKind::vase) {
    lo = {-1, -1, 0};
    hi = {1, 1, 3};
    return;
  }
  else hi = {1.2, 1.2, 1.2};
  lo = -1.0 * hi;
}

// object space → world: the far torus's shift (else 0)
Vec3d shift_of(PolyKind k) { return k == PolyKind::torus_far ? far_shift : Vec3d{0, 0, 0}; }

Vec3d in(Rng& rng, const Vec3d& lo, const Vec3d& hi) {
  Vec3d p;
  for (int i = 0; i < 3; ++i) {
    const double m = 0.1 * (hi[i] - lo[i]);
    p[i] = rng.uniform(lo[i] - m, hi[i] + m);
  }
  return p;
}

double ulps_from(double x, int k) {
  for (int j = 0; j < std::abs(k); ++j) x = std::nextafter(x, k > 0 ? INFINITY : -INFINITY);
  return x;
}

template <class F>
ObjectSet build(PolyKind k, std::uint64_t seed, long n, F&& ray) {
  Rng rng(seed);
  ObjectSet s;
  s.objects.push_back(object_of(k));
  Vec3d lo, hi;
  box_of(k, lo, hi);
  const Vec3d shift = shift_of(k);
  for (long i = 0; i < n; ++i) s.items.push_back({0, ray(rng, lo, hi, shift)});
  return s;
}

// A ray through P (+ the world shift, exactly) at t = 2 along d, its origin moved 0–4 ulp
// along N's largest component in world space (a third of the rays unmoved when `keep_exact`).
Ray near(Rng& rng, const Vec3d& P, const Vec3d& N, const Vec3d& d, bool keep_exact, const Vec3d& shift) {
  Vec3d org = (P - 2.0 * d) + shift;
  int big = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(N[i]) > std::abs(N[big])) big = i;
  int kulp = rng.integer(-4, 4);
  if (keep_exact && rng.integer(0, 2) == 0) kulp = 0;
  org[big] = ulps_from(org[big], N[big] > 0 ? kulp : -kulp);
  return Ray{org, d};
}

// (3, 4, 0) turned by a multiple of 90° and mirrored: a dyadic unit-free direction of length 5
Vec3d pythagorean(Rng& rng) {
  Vec3d v{3, 4, 0};
  if (rng.integer(0, 1)) std::swap(v.x, v.y);
  if (rng.integer(0, 1)) v.x = -v.x;
  if (rng.integer(0, 1)) v.y = -v.y;
  if (rng.integer(0, 3) == 0) v = rng.integer(0, 1) ? Vec3d{5, 0, 0} : Vec3d{0, 5, 0};
  return v;
}

Ray torus_tangent(Rng& rng, double s, const Vec3d& shift) {
  const Vec3d e = pythagorean(rng);  // |e| = 5
  const Vec3d along{-e.y, e.x, 0};   // the circle's tangent there
  const double w = rng.integer(-8, 8) / 8.0;
  switch (rng.integer(0, 3)) {
    case 0: {  // outer equator, radius 5: any tangent direction
      const Vec3d P = s * e;
      return near(rng, P, P, s * Vec3d{along.x, along.y, 5 * w}, false, shift);
    }
    case 1: {  // inner equator, radius 5/2 (the outward normal points at the axis)
      const Vec3d P = (0.5 * s) * e;
      return near(rng, P, -1.0 * P, s * Vec3d{along.x, along.y, 5 * w}, false, shift);
    }
    default: {  // top or bottom circle, radius 15/4: horizontal; along the circle a 4th-order contact
      const double z = rng.integer(0, 1) ? B : -B;
      const Vec3d P = s * Vec3d{0.75 * e.x, 0.75 * e.y, z};
      Vec3d d = along;
      if (rng.integer(0, 2) != 0) d = {rng.integer(-8, 8) / 4.0 + 0.125, rng.integer(-8, 8) / 4.0, 0};
      return near(rng, P, Vec3d{0, 0, z}, s * d, true, shift);
    }
  }
}

Ray cubic_tangent(Rng& rng, const Vec3d& shift) {
  const double x = rng.integer(-4, 4) / 4.0, y = rng.integer(-4, 4) / 4.0;
  const Vec3d P{x, y, x * x * x - 3 * x * y * y};
  const Vec3d N{3 * x * x - 3 * y * y, -6 * x * y, -1};
  // tangent directions (1, 0, N.x) and (0, 1, N.y) combined with small dyadic weights
  const double a = rng.integer(-4, 4) / 4.0, b = rng.integer(-4, 4) / 4.0 + (a == 0 ? 0.25 : 0.0);
  return near(rng, P, N, Vec3d{a, b, a * N.x + b * N.y}, true, shift);
}

Ray degree8_tangent(Rng& rng, const Vec3d& shift) {
  Vec3d P{rng.integer(0, 1) ? 1.0 : -1.0, rng.integer(0, 1) ? 1.0 : -1.0, 0};
  Vec3d d{-P.y, P.x, rng.integer(-4, 4) / 4.0};
  if (rng.integer(0, 2) == 0) d = {0, 0, 1};  // the eighth-order contact
  const int perm = rng.integer(0, 2);          // the zero coordinate on axis perm
  auto permute = [perm](Vec3d v) {
    if (perm == 0) return Vec3d{v.z, v.x, v.y};
    if (perm == 1) return Vec3d{v.x, v.z, v.y};
    return v;
  };
  P = permute(P);
  d = permute(d);
  return near(rng, P, P, d, true, shift);
}

bool any(PolyKind) { return true; }
bool tangent_applies(PolyKind k) { return k != PolyKind::spindle_torus; }
bool torus_only(PolyKind k) { return is_torus(k); }
bool revolution(PolyKind k) { return k == PolyKind::capsule || k == PolyKind::vase; }
bool axis_applies(PolyKind k) { return is_torus(k) || revolution(k); }
bool vase_only(PolyKind k) { return k == PolyKind::vase; }

// A ray tangent to a surface of revolution at a dyadic point of its profile: the profile
// point (r, z) and tangent (r', z') at s = 1/4, 1/2, 3/4 of one piece, turned to a horizontal
// axis direction ê; the direction α·(circle) + β·(meridian), both in the tangent plane.
Ray revolution_tangent(Rng& rng, PolyKind k) {
  // (r, z, r', z') at s = 1/4, 1/2, 3/4 (capsule; the vase's wall piece)
  static const double capsule_pts[3][4] = {{0.84375, -0.6875, 2.25, 2.25}, {1.125, 0, 0, 3}, {0.84375, 0.6875, -2.25, 2.25}};
  static const double vase_pts[3][4] = {{0.71875, 0.75, -0.75, 3}, {0.625, 1.5, 0, 3}, {0.71875, 2.25, 0.75, 3}};
  const auto& q = (k == PolyKind::capsule ? capsule_pts : vase_pts)[rng.integer(0, 2)];
  const int axis = rng.integer(0, 3);
  const Vec3d e = axis == 0 ? Vec3d{1, 0, 0} : axis == 1 ? Vec3d{-1, 0, 0} : axis == 2 ? Vec3d{0, 1, 0} : Vec3d{0, -1, 0};
  const Vec3d P{q[0] * e.x, q[0] * e.y, q[1]};
  const Vec3d circle{-e.y, e.x, 0}, meridian{q[2] * e.x, q[2] * e.y, q[3]};
  const double a = rng.integer(0, 4) / 4.0, b = rng.integer(0, 4) / 4.0 + (a == 0 ? 0.25 : 0.0);
  const Vec3d N{q[3] * e.x, q[3] * e.y, -q[2]};
  return near(rng, P, N, a * circle + b * meridian, true, Vec3d{0, 0, 0});
}
bool cubic_only(PolyKind k) { return k == PolyKind::cubic; }

ObjectSet uniform(PolyKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [](Rng& rng, const Vec3d& lo, const Vec3d& hi, const Vec3d& shift) {
    const Vec3d o{rng.uniform(2 * lo.x, 2 * hi.x), rng.uniform(2 * lo.y, 2 * hi.y), rng.uniform(2 * lo.z, 2 * hi.z)};
    return Ray{o + shift, in(rng, lo, hi) - o};
  });
}

ObjectSet tangent(PolyKind k, std::uint64_t seed, long n) {
  const double s = scale_of(k);
  return build(k, seed, n, [k, s](Rng& rng, const Vec3d&, const Vec3d&, const Vec3d& shift) {
    if (k == PolyKind::cubic) return cubic_tangent(rng, shift);
    if (k == PolyKind::degree8) return degree8_tangent(rng, shift);
    if (revolution(k)) return revolution_tangent(rng, k);
    return torus_tangent(rng, s, shift);
  });
}

ObjectSet axis(PolyKind k, std::uint64_t seed, long n) {
  const double s = scale_of(k);
  return build(k, seed, n, [s](Rng& rng, const Vec3d&, const Vec3d&, const Vec3d& shift) {
    auto tiny = [&] { return rng.integer(0, 2) == 0 ? 0.0 : std::ldexp(rng.integer(0, 1) ? 1.0 : -1.0, -rng.integer(1, 50)); };
    const double z0 = (rng.integer(0, 1) ? 1 : -1) * rng.integer(5, 10);
    const Vec3d o = s * Vec3d{5 * tiny(), 5 * tiny(), z0};
    const Vec3d d{tiny(), tiny(), z0 > 0 ? -1.0 : 1.0};
    return Ray{o + shift, d};
  });
}

ObjectSet hole(PolyKind k, std::uint64_t seed, long n) {
  const double s = scale_of(k);
  return build(k, seed, n, [s](Rng& rng, const Vec3d&, const Vec3d&, const Vec3d& shift) {
    const Vec3d e = pythagorean(rng);  // the inner equator point (a − b)·e/5 = e/2
    const int kk = rng.integer(1, 61);
    const double f = kk == 61 ? 1.0 : 1 - std::ldexp(1.0, -kk);  // 61: exactly on the equator (a touch)
    const Vec3d p = (0.5 * f * s) * e;
    const double z0 = (rng.integer(0, 1) ? 1 : -1) * 8 * s;
    return Ray{Vec3d{p.x, p.y, z0} + shift, {0, 0, z0 > 0 ? -1.0 : 1.0}};
  });
}

ObjectSet in_surface(PolyKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [](Rng& rng, const Vec3d&, const Vec3d&, const Vec3d&) {
    // the line x = z = 0 lies in x³ − 3xy² − z = 0; a third of the rays 1 ulp beside it
    Vec3d o{0, rng.integer(-8, -2) / 4.0, 0};
    if (rng.integer(0, 2) == 0) o[rng.integer(0, 1) ? 0 : 2] = rng.integer(0, 1) ? 0x1p-1074 : 0x1p-60;
    return Ray{o, {0, 1, 0}};
  });
}

ObjectSet cusp(PolyKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [](Rng& rng, const Vec3d&, const Vec3d&, const Vec3d&) {
    // through (ê, 0) at t = 2, ê a horizontal axis direction; a third of the rays 2^-40 beside
    const int axis = rng.integer(0, 3);
    Vec3d T = axis == 0 ? Vec3d{1, 0, 0} : axis == 1 ? Vec3d{-1, 0, 0} : axis == 2 ? Vec3d{0, 1, 0} : Vec3d{0, -1, 0};
    if (rng.integer(0, 2) == 0) T[rng.integer(0, 2)] += (rng.integer(0, 1) ? 1 : -1) * 0x1p-40;
    Vec3d d;
    do d = {rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0};
    while (d == Vec3d{0, 0, 0});
    return Ray{T - 2.0 * d, d};
  });
}

ObjectSet far_origin(PolyKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [](Rng& rng, const Vec3d& lo, const Vec3d& hi, const Vec3d& shift) {
    const Vec3d o = std::pow(10.0, rng.uniform(3, 8)) * rng.direction();
    return Ray{o + shift, in(rng, lo, hi) - o};
  });
}

}  // namespace

const char* poly_kind_name(PolyKind k) {
  switch (k) {
    case PolyKind::torus: return "torus";
    case PolyKind::torus_small: return "torus small";
    case PolyKind::torus_large: return "torus large";
    case PolyKind::torus_far: return "torus far";
    case PolyKind::spindle_torus: return "spindle torus";
    case PolyKind::algebraic_torus: return "algebraic torus";
    case PolyKind::cubic: return "cubic";
    case PolyKind::degree8: return "degree 8";
    case PolyKind::capsule: return "capsule";
    case PolyKind::vase: return "vase";
  }
  return "?";
}

const std::vector<NamedPolySet>& poly_sets() {
  static const std::vector<NamedPolySet> s = {{"uniform", uniform, any},          {"tangent", tangent, tangent_applies},
                                               {"axis", axis, axis_applies},       {"hole", hole, torus_only},
                                               {"in-surface", in_surface, cubic_only}, {"cusp", cusp, vase_only},
                                               {"far-origin", far_origin, any}};
  return s;
}

}  // namespace raycert::sets
