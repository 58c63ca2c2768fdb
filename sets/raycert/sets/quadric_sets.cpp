#include "raycert/sets/quadric_sets.h"

#include <cmath>

#include "raycert/sets/rng.h"

namespace raycert::sets {
namespace {

Transform random_transform(Rng& rng) {
  const double a = rng.uniform(0, 6.283185307179586), b = rng.uniform(-1, 1);
  const double s = rng.uniform(0.5, 2), h = rng.uniform(-0.3, 0.3);
  const double c = std::cos(a), sn = std::sin(a);
  return make_transform({s * c, -s * sn + h, 0.1 * b, rng.uniform(-1, 1),  //
                         s * sn, s * c, 0.2 * b, rng.uniform(-1, 1),      //
                         0.1 * h, 0.3 * b, rng.uniform(0.5, 2), rng.uniform(-1, 1), 0, 0, 0, 1});
}

// A new object of kind k, and the box to aim at (object space for the transformed one).
// `dyadic`: a sphere with centre in multiples of 1/8 and radius 5·2^-e (exact tangents).
Object draw(QuadricKind k, Rng& rng, Vec3d& lo, Vec3d& hi, bool dyadic) {
  switch (k) {
    case QuadricKind::sphere: {
      Vec3d c = rng.in_box(-1, 1);
      double R = rng.uniform(0.5, 2);
      if (dyadic) {
        for (int i = 0; i < 3; ++i) c[i] = rng.integer(-8, 8) / 8.0;
        R = 5 * std::ldexp(1.0, -rng.integer(2, 3));
      }
      lo = c - Vec3d{R, R, R};
      hi = c + Vec3d{R, R, R};
      return make_object("sphere", make_sphere(c, R));
    }
    case QuadricKind::ellipsoid:
      lo = {-1, -0.5, -1.0 / 3};
      hi = -1.0 * lo;
      return make_object("ellipsoid", make_quadric({1, 0, 0, 0, 4, 0, 0, 9, 0, -1}));
    case QuadricKind::hyperboloid:
      lo = {-2, -2, -2};
      hi = {2, 2, 2};
      return make_object("hyperboloid", make_quadric({1, 0, 0, 0, 1, 0, 0, -1, 0, -1}));
    case QuadricKind::cylinder:
      lo = {-1, -1, -1};
      hi = {1, 1, 1};
      return make_object("cylinder", make_cylinder(-1, 1));
    case QuadricKind::cone:
      lo = {-1, -1, 0};
      hi = {1, 1, 1};
      return make_object("cone", make_cone(0, 1));
    case QuadricKind::transformed_cylinder: {
      const Transform T = random_transform(rng);
      // the world box of the object's corners
      lo = {1e300, 1e300, 1e300};
      hi = -1.0 * lo;
      for (int i = 0; i < 8; ++i) {
        const Vec3d p{i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0};
        for (int r = 0; r < 3; ++r) {
          const double w = T.m[4 * r] * p.x + T.m[4 * r + 1] * p.y + T.m[4 * r + 2] * p.z + T.m[4 * r + 3];
          lo[r] = std::min(lo[r], w);
          hi[r] = std::max(hi[r], w);
        }
      }
      return make_object("transformed_cylinder", make_cylinder(-1, 1), T);
    }
  }
  return make_object("sphere", make_sphere({0, 0, 0}, 1));
}

Vec3d in(Rng& rng, const Vec3d& lo, const Vec3d& hi) {
  Vec3d p;
  for (int i = 0; i < 3; ++i) {
    const double m = 0.1 * (hi[i] - lo[i]);
    p[i] = rng.uniform(lo[i] - m, hi[i] + m);
  }
  return p;
}

template <class F>
ObjectSet build(QuadricKind k, std::uint64_t seed, long n, F&& ray, bool dyadic = false) {
  Rng rng(seed);
  ObjectSet s;
  Vec3d lo, hi;
  for (long i = 0; i < n; ++i) {
    if (i % rays_per_shape == 0) s.objects.push_back(draw(k, rng, lo, hi, dyadic));
    s.items.push_back({s.objects.size() - 1, ray(rng, s.objects.back(), lo, hi)});
  }
  return s;
}

double ulps_from(double x, int k) {
  for (int j = 0; j < std::abs(k); ++j) x = std::nextafter(x, k > 0 ? INFINITY : -INFINITY);
  return x;
}

}  // namespace

const char* quadric_kind_name(QuadricKind k) {
  switch (k) {
    case QuadricKind::sphere: return "sphere";
    case QuadricKind::ellipsoid: return "ellipsoid";
    case QuadricKind::hyperboloid: return "hyperboloid";
    case QuadricKind::cylinder: return "cylinder";
    case QuadricKind::cone: return "cone";
    case QuadricKind::transformed_cylinder: return "transformed cylinder";
  }
  return "?";
}

ObjectSet quadric_uniform(QuadricKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [](Rng& rng, const Object&, const Vec3d& lo, const Vec3d& hi) {
    const Vec3d o = rng.in_box(-3, 3);
    return Ray{o, in(rng, lo, hi) - o};
  });
}

ObjectSet quadric_far_origin(QuadricKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [](Rng& rng, const Object&, const Vec3d& lo, const Vec3d& hi) {
    const Vec3d o = std::pow(10.0, rng.uniform(3, 8)) * rng.direction();
    return Ray{o, in(rng, lo, hi) - o};
  });
}

ObjectSet quadric_tangent(QuadricKind k, std::uint64_t seed, long n) {
  return build(k, seed, n, [k](Rng& rng, const Object& o, const Vec3d&, const Vec3d&) {
    // an exact point P, the exact unit-free normal N there and an exact tangent direction d
    Vec3d P, N, d;
    const double sg = (rng.integer(0, 1) ? 1.0 : -1.0);
    const double w = rng.integer(-8, 8) / 8.0;
    switch (k) {
      case QuadricKind::sphere: {
        // a sphere of radius 5s (s = 2^-e, dyadic centre) and its exact point (3, 4, 0)·s
        const auto& sp = std::get<Sphere>(o.shape);
        const double s = sp.radius / 5;
        P = sp.center + Vec3d{3 * s, 4 * s * sg, 0};
        N = P - sp.center;
        d = {-4 * sg, 3, w};
        break;
      }
      case QuadricKind::ellipsoid: P = {sg, 0, 0}, N = {sg, 0, 0}, d = {0, 1, w}; break;
      case QuadricKind::hyperboloid: P = {sg, 0, 0}, N = {sg, 0, 0}, d = {0, 1, 0.5 * w}; break;
      case QuadricKind::cylinder:
      case QuadricKind::transformed_cylinder:
        P = {sg, 0, rng.integer(-7, 7) / 8.0}, N = {sg, 0, 0}, d = {0, 1, w};
        break;
      case QuadricKind::cone: {
        const double s = std::ldexp(1.0, -rng.integer(3, 4));  // (3, 4, 5)·s with z < 1
        P = {3 * s, 4 * s * sg, 5 * s};
        N = {3 * s, 4 * s * sg, -5 * s};
        d = {-4 * sg, 3, 0};
        break;
      }
    }
    Vec3d org = P - 2.0 * d;
    // 0–4 ulp along the normal's largest component, in or out
    int big = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(N[i]) > std::abs(N[big])) big = i;
    const int kulp = rng.integer(-4, 4);
    org[big] = ulps_from(org[big], N[big] > 0 ? kulp : -kulp);
    Ray r{org, d};
    if (o.transform) {
      // the tangent ray of the object-space cylinder, mapped to world space by M exactly
      // enough: the set is then "near tangent" in world space
      const auto& m = o.transform->m;
      Vec3d wo, wd;
      for (int i = 0; i < 3; ++i) {
        wo[i] = m[4 * i] * org.x + m[4 * i + 1] * org.y + m[4 * i + 2] * org.z + m[4 * i + 3];
        wd[i] = m[4 * i] * d.x + m[4 * i + 1] * d.y + m[4 * i + 2] * d.z;
      }
      r = Ray{wo, wd};
    }
    return r;
  }, true);
}

ObjectSet quadric_rim_apex(QuadricKind k, std::uint64_t seed, long n) {
  if (k != QuadricKind::cylinder && k != QuadricKind::cone) return {};
  return build(k, seed, n, [k](Rng& rng, const Object&, const Vec3d&, const Vec3d&) {
    Vec3d T;
    const int axis = rng.integer(0, 1);
    const double sg = rng.integer(0, 1) ? 1.0 : -1.0;
    if (k == QuadricKind::cylinder) {
      T = {0, 0, rng.integer(0, 1) ? 1.0 : -1.0};
      T[axis] = sg;
    } else if (rng.integer(0, 1)) {
      T = {0, 0, 0};  // the apex
    } else {
      T = {0, 0, 1};
      T[axis] = sg;
    }
    if (rng.integer(0, 2) == 0) T[rng.integer(0, 2)] += (rng.integer(0, 1) ? 1 : -1) * 0x1p-40;
    Vec3d d;
    do d = {rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0};
    while (d == Vec3d{0, 0, 0});
    return Ray{T - 2.0 * d, d};
  });
}

const std::vector<NamedQuadricSet>& quadric_sets() {
  static const std::vector<NamedQuadricSet> s = {{"uniform", quadric_uniform},
                                                  {"tangent", quadric_tangent},
                                                  {"far-origin", quadric_far_origin},
                                                  {"rim-apex", quadric_rim_apex}};
  return s;
}

}  // namespace raycert::sets
