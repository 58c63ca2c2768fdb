#include "raycert/sets/planar_sets.h"

#include <cmath>

#include "raycert/sets/rng.h"

namespace raycert::sets {
namespace {

Vec3d scaled(const Vec3d& v, double s) { return s * v; }

// A random shape of kind k with corner near `at` and edges of size ~`size`.
Shape random_shape(Kind k, Rng& rng, const Vec3d& at, double size) {
  for (;;) {
    const Vec3d a = at + scaled(rng.in_box(-1, 1), size), b = at + scaled(rng.in_box(-1, 1), size),
                c = at + scaled(rng.in_box(-1, 1), size);
    const Vec3d n = cross(b - a, c - a);
    if (dot(n, n) < 1e-3 * size * size * size * size) continue;  // keep away from slivers
    switch (k) {
      case Kind::plane: return make_plane(n, -dot(n, a));
      case Kind::parallelogram: return make_parallelogram(a, b - a, c - a);
      case Kind::triangle: return make_triangle(a, b, c);
    }
  }
}

// A point on the shape's bounds enlarged by 20%: a random combination u·U + v·V.
Vec3d aim_point(const Shape& s, Rng& rng) {
  if (const auto* p = std::get_if<Plane>(&s)) {
    // a point near the foot of the normal from the origin
    const Vec3d n = p->unit_normal;
    const double len = std::sqrt(dot(p->normal, p->normal));
    return scaled(n, -p->d / len) + rng.in_box(-1, 1);
  }
  const auto& pp = std::holds_alternative<Triangle>(s) ? static_cast<const PlanarPatch&>(std::get<Triangle>(s))
                                                        : static_cast<const PlanarPatch&>(std::get<Parallelogram>(s));
  const double a = rng.uniform(-0.2, 1.2), b = rng.uniform(-0.2, 1.2);
  return pp.v0 + scaled(pp.e1, a) + scaled(pp.e2, b);
}

Vec3d unit_normal_of(const Shape& s) {
  if (const auto* p = std::get_if<Plane>(&s)) return p->unit_normal;
  if (const auto* t = std::get_if<Triangle>(&s)) return t->unit_normal;
  return std::get<Parallelogram>(s).unit_normal;
}

Vec3d anchor(const Shape& s) {
  if (const auto* p = std::get_if<Plane>(&s)) return scaled(p->unit_normal, -p->d / std::sqrt(dot(p->normal, p->normal)));
  if (const auto* t = std::get_if<Triangle>(&s)) return t->v0;
  return std::get<Parallelogram>(s).v0;
}

}  // namespace

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::plane: return "plane";
    case Kind::parallelogram: return "parallelogram";
    case Kind::triangle: return "triangle";
  }
  return "?";
}

std::vector<Case> uniform(Kind k, std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Case> out;
  out.reserve(std::size_t(n));
  for (long i = 0; i < n; ++i) {
    Shape s = random_shape(k, rng, {0, 0, 0}, 1.0);
    const Vec3d o = rng.in_box(-3, 3);
    const Vec3d target = aim_point(s, rng);
    out.push_back({std::move(s), Ray{o, scaled(target - o, std::pow(2.0, rng.uniform(-3, 3)))}});
  }
  return out;
}

std::vector<Case> near_parallel(Kind k, std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Case> out;
  for (long i = 0; i < n; ++i) {
    Shape s = random_shape(k, rng, {0, 0, 0}, 1.0);
    const Vec3d target = aim_point(s, rng);
    // unit normal and an in-plane direction
    const Vec3d nrm = unit_normal_of(s);
    Vec3d w = cross(nrm, rng.direction());
    w = scaled(w, 1 / std::sqrt(dot(w, w)));
    const double angle = std::pow(10.0, rng.uniform(-12, -3));
    const double back = std::pow(10.0, rng.uniform(-6, 0)) / std::tan(angle);  // distance along the plane
    const Vec3d dir = scaled(w, std::cos(angle)) - scaled(nrm, std::sin(angle));
    const Vec3d o = target - scaled(dir, back);
    out.push_back({std::move(s), Ray{o, dir}});
  }
  return out;
}

std::vector<Case> far_origin(Kind k, std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Case> out;
  for (long i = 0; i < n; ++i) {
    Shape s = random_shape(k, rng, {0, 0, 0}, 1.0);
    const Vec3d target = aim_point(s, rng);
    Vec3d dir = rng.direction();
    dir = scaled(dir, 1 / std::sqrt(dot(dir, dir)));
    const Vec3d o = target - scaled(dir, std::pow(10.0, rng.uniform(6, 8)));
    out.push_back({std::move(s), Ray{o, target - o}});
  }
  return out;
}

std::vector<Case> log_scales(Kind k, std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Case> out;
  for (long i = 0; i < n; ++i) {
    const double size = std::pow(10.0, rng.uniform(-8, 8));
    const Vec3d at = scaled(rng.direction(), std::pow(10.0, rng.uniform(-8, 8)));
    Shape s = random_shape(k, rng, at, size);
    const Vec3d target = aim_point(s, rng);
    const Vec3d o = anchor(s) + scaled(rng.in_box(-3, 3), size);
    out.push_back({std::move(s), Ray{o, target - o}});
  }
  return out;
}

std::vector<Case> midpoint(Kind k, std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Case> out;
  for (long i = 0; i < n; ++i) {
    // shape in the plane x = X; origin x = −ulp(X)/2; direction 2^j·(1, 0, 0):
    // t = (X + ulp(X)/2)/2^j is the midpoint of two adjacent doubles.
    const int e = rng.integer(-20, 20);
    const double X = std::ldexp(rng.uniform(1, 2), e);
    const double half_ulp = (std::nextafter(X, INFINITY) - X) / 2;
    const double scale = std::ldexp(1.0, rng.integer(-3, 3));
    Shape s;
    switch (k) {
      case Kind::plane: s = make_plane({1, 0, 0}, -X); break;
      case Kind::parallelogram: s = make_parallelogram({X, -1, -1}, {0, 2, 0}, {0, 0, 2}); break;
      case Kind::triangle: s = make_triangle({X, -1, -1}, {X, 3, -1}, {X, -1, 3}); break;
    }
    const Vec3d o{-half_ulp, rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9)};
    out.push_back({std::move(s), Ray{o, {scale, 0, 0}}});
  }
  return out;
}

std::vector<Triangle> cube_surface(int cells) {
  std::vector<Triangle> tris;
  const double h = 8.0 / cells;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
          auto corner = [&](int di, int dj) {
            Vec3d p;
            p[axis] = 4.0 * side;
            p[a] = -4 + (i + di) * h;
            p[b] = -4 + (j + dj) * h;
            return p;
          };
          const Vec3d p00 = corner(0, 0), p10 = corner(1, 0), p01 = corner(0, 1), p11 = corner(1, 1);
          if ((i + j) % 2 == 0) {
            tris.push_back(make_triangle(p00, p10, p11));
            tris.push_back(make_triangle(p00, p11, p01));
          } else {
            tris.push_back(make_triangle(p00, p10, p01));
            tris.push_back(make_triangle(p10, p11, p01));
          }
        }
    }
  return tris;
}

std::vector<Ray> rays_from_inside(int cells, std::uint64_t seed, long n) {
  Rng rng(seed);
  const std::vector<Triangle> tris = cube_surface(cells);
  std::vector<Ray> out;
  out.reserve(std::size_t(n));
  for (long i = 0; i < n; ++i) {
    const Vec3d o{rng.integer(-28, 28) / 8.0, rng.integer(-28, 28) / 8.0, rng.integer(-28, 28) / 8.0};
    const Triangle& t = tris[std::size_t(rng.integer(0, int(tris.size()) - 1))];
    Vec3d target;
    const Vec3d vs[3] = {t.v0, t.v1, t.v2};
    switch (i % 3) {
      case 0: target = vs[rng.integer(0, 2)]; break;
      case 1: {  // a dyadic point on an edge: (k/16) along it
        const int e = rng.integer(0, 2);
        const double f = rng.integer(1, 15) / 16.0;
        target = vs[e] + scaled(vs[(e + 1) % 3] - vs[e], f);
        break;
      }
      default: {  // a dyadic face point strictly inside
        const double a = rng.integer(1, 7) / 16.0, b = rng.integer(1, 7) / 16.0;
        target = t.v0 + scaled(t.e1, a) + scaled(t.e2, b);
      }
    }
    out.push_back(Ray{o, target - o});
  }
  return out;
}

const std::vector<NamedSet>& hard_sets() {
  static const std::vector<NamedSet> s{{"near-parallel", near_parallel},
                                       {"far-origin", far_origin},
                                       {"log-scales", log_scales},
                                       {"midpoint-t", midpoint}};
  return s;
}

}  // namespace raycert::sets
