// The implicit surfaces' ray sets (implicit_sets.h).
#include "raycert/sets/implicit_sets.h"

#include <cmath>

#include "raycert/intersect/implicit.h"
#include "raycert/sets/rng.h"

namespace raycert::sets {

const char* implicit_kind_name(ImplicitKind k) {
  switch (k) {
    case ImplicitKind::seed: return "seed implicit";
    case ImplicitKind::gyroid: return "gyroid";
    case ImplicitKind::twin_sheets: return "twin sheets";
    case ImplicitKind::sphere: return "implicit sphere";
  }
  return "?";
}

namespace {

constexpr double twin_u = 1.0 / 3;
constexpr double twin_w = twin_u + 0x1p-33;

double half_size(ImplicitKind k) { return k == ImplicitKind::sphere ? 2 : 4; }

}  // namespace

Object implicit_object(ImplicitKind k) {
  const double h = half_size(k);
  const Vec3d lo{-h, -h, -h}, hi{h, h, h};
  switch (k) {
    case ImplicitKind::seed:
      return make_object("seed", make_implicit("(c - cos(a*x))*cos(z) + (y + a*sin(a*x))*sin(z) + cos(a*(x + z))",
                                               {{"a", 0.5}, {"c", 0.3}}, lo, hi));
    case ImplicitKind::gyroid:
      return make_object("gyroid", make_implicit("sin(x)*cos(y) + sin(y)*cos(z) + sin(z)*cos(x)", {}, lo, hi));
    case ImplicitKind::twin_sheets:
      return make_object("twin sheets", make_implicit("sin(x - u)*sin(x - w)", {{"u", twin_u}, {"w", twin_w}}, lo, hi));
    case ImplicitKind::sphere: return make_object("sphere", make_implicit("x^2 + y^2 + z^2 - 1", {}, lo, hi));
  }
  return make_object("sphere", make_implicit("x^2 + y^2 + z^2 - 1", {}, lo, hi));
}

namespace {

template <class F>
ObjectSet build(ImplicitKind k, std::uint64_t seed, long n, F&& ray) {
  ObjectSet o;
  o.objects.push_back(implicit_object(k));
  Rng rng(seed);
  for (long i = 0; i < n; ++i) o.items.push_back({0, ray(std::get<Implicit>(o.objects[0].shape), rng, i)});
  return o;
}

Ray uniform_ray(double h, Rng& rng) {
  const Vec3d a = rng.in_box(-2 * h, 2 * h);
  return Ray{a, rng.in_box(-h, h) - a};
}

Vec3d gradient(const Implicit& s, const Vec3d& p) {
  std::vector<Dual<double, 3>> scratch;
  const auto g = eval(*s.f, Dual<double, 3>::variable(p.x, 0), Dual<double, 3>::variable(p.y, 1),
                      Dual<double, 3>::variable(p.z, 2), scratch);
  return {g.d[0], g.d[1], g.d[2]};
}

Vec3d unit(const Vec3d& v) { return (1 / std::sqrt(dot(v, v))) * v; }

// a direction perpendicular to n (unit)
Vec3d tangent_direction(const Vec3d& n, Rng& rng) {
  for (;;) {
    const Vec3d v = rng.direction();
    const Vec3d t = v - dot(v, n) * n;
    if (dot(t, t) > 1e-4) return unit(t);
  }
}

Ray grazing_ray(const Implicit& s, ImplicitKind k, Rng& rng, long i) {
  const double h = half_size(k);
  if (k == ImplicitKind::sphere) {
    // an exact tangent ray at (±1, 0, 0) (or a permutation) in a dyadic tangent direction
    const int axis = int(i % 3);
    Vec3d p{0, 0, 0}, d{0, 0, 0};
    p[axis] = (rng.integer(0, 1) != 0) ? 1 : -1;
    for (int j = 0; j < 3; ++j)
      if (j != axis) d[j] = double(rng.integer(-8, 8)) / 8;
    if (d.x == 0 && d.y == 0 && d.z == 0) d[(axis + 1) % 3] = 1;
    Vec3d o = p - 4.0 * d;
    const int m = int(i % 3) == 0 ? 0 : int(rng.integer(1, 4));  // ulps along the normal, in or out
    for (int u = 0; u < m; ++u) o[axis] = std::nextafter(o[axis], (i & 1) != 0 ? 2.0 : 0.0);
    return Ray{o, d};
  }
  for (int attempt = 0; attempt < 64; ++attempt) {
    const Ray r = uniform_ray(h, rng);
    const auto hit = fast::intersect(fast::ImplicitT<double>{s}, r, Query{});
    if (!hit) continue;
    const Vec3d p = r.origin + hit->t * r.dir;
    const Vec3d g = gradient(s, p);
    if (!(dot(g, g) > 1e-12) || !std::isfinite(dot(g, g))) continue;
    const Vec3d n = unit(g);
    const Vec3d d = tangent_direction(n, rng);
    Vec3d q = p;
    switch (i % 3) {
      case 0: break;
      case 1: q = p + rng.log_uniform(-12, -4) * n; break;
      default:
        for (int j = 0; j < 3; ++j) {
          const int m = int(rng.integer(1, 4));
          for (int u = 0; u < m; ++u) q[j] = std::nextafter(q[j], n[j] > 0 ? INFINITY : -INFINITY);
        }
    }
    return Ray{q - rng.uniform(2, 6) * d, d};
  }
  return uniform_ray(h, rng);
}

Ray close_roots_ray(Rng& rng) {
  // through the sheets with |dx| ≥ 1/2: each pair's roots lie 2^-33/|dx| apart in t
  const Vec3d a{rng.uniform(-8, -5), rng.uniform(-3, 3), rng.uniform(-3, 3)};
  Vec3d d = rng.direction();
  d.x = std::max(std::fabs(d.x), 0.5);
  if ((rng.integer(0, 1)) != 0) return Ray{{-a.x, a.y, a.z}, {-d.x, d.y, d.z}};
  return Ray{a, d};
}

}  // namespace

const std::vector<NamedImplicitSet>& implicit_sets() {
  static const std::vector<NamedImplicitSet> sets = {
      {"uniform",
       [](ImplicitKind k, std::uint64_t s, long n) {
         return build(k, s, n, [k](const Implicit&, Rng& rng, long) { return uniform_ray(half_size(k), rng); });
       },
       [](ImplicitKind) { return true; }},
      {"grazing",
       [](ImplicitKind k, std::uint64_t s, long n) {
         return build(k, s, n, [k](const Implicit& f, Rng& rng, long i) { return grazing_ray(f, k, rng, i); });
       },
       [](ImplicitKind k) { return k != ImplicitKind::twin_sheets; }},
      {"close-roots",
       [](ImplicitKind k, std::uint64_t s, long n) {
         return build(k, s, n, [](const Implicit&, Rng& rng, long) { return close_roots_ray(rng); });
       },
       [](ImplicitKind k) { return k == ImplicitKind::twin_sheets; }},
  };
  return sets;
}

}  // namespace raycert::sets
