#include "raycert/scene/bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace raycert {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double down(double x, int steps = 1) {
  for (int i = 0; i < steps; ++i) x = std::nextafter(x, -kInf);
  return x;
}
double up(double x, int steps = 1) {
  for (int i = 0; i < steps; ++i) x = std::nextafter(x, kInf);
  return x;
}

struct BoxBuilder {
  Aabb b{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  void add(const Vec3d& p) {
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], p[i]);
      b.hi[i] = std::max(b.hi[i], p[i]);
    }
  }
  // p computed with at most `steps` roundings per coordinate, each within an ulp
  void add_rounded(const Vec3d& p, int steps) {
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], down(p[i], steps));
      b.hi[i] = std::max(b.hi[i], up(p[i], steps));
    }
  }
};

std::optional<Aabb> finite(const Aabb& b) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i]) || b.lo[i] > b.hi[i]) return std::nullopt;
  return b;
}

std::optional<Aabb> cube(double r, double zlo, double zhi) {
  return finite({{down(-r), down(-r), down(zlo)}, {up(r), up(r), up(zhi)}});
}

std::optional<Aabb> object_bounds(const Box& s) { return Aabb{s.min, s.max}; }
std::optional<Aabb> object_bounds(const Sphere& s) {
  BoxBuilder b;
  b.add_rounded(s.center - Vec3d{s.radius, s.radius, s.radius}, 1);
  b.add_rounded(s.center + Vec3d{s.radius, s.radius, s.radius}, 1);
  return finite(b.b);
}
std::optional<Aabb> object_bounds(const Triangle& s) {
  BoxBuilder b;
  b.add(s.v0);
  b.add(s.v1);
  b.add(s.v2);
  return finite(b.b);
}
std::optional<Aabb> object_bounds(const Parallelogram& s) {
  BoxBuilder b;
  b.add(s.v0);
  b.add_rounded(s.v0 + s.e1, 1);
  b.add_rounded(s.v0 + s.e2, 1);
  b.add_rounded(s.v0 + s.e1 + s.e2, 2);
  return finite(b.b);
}
std::optional<Aabb> object_bounds(const Polygon& s) {
  BoxBuilder b;
  for (const Vec3d& v : s.vertices) b.add(v);
  return finite(b.b);
}
std::optional<Aabb> object_bounds(const Mesh& s) {
  if (s.bvh.quads.empty()) return std::nullopt;
  return finite(s.bvh.box);
}
std::optional<Aabb> object_bounds(const Cylinder& s) { return cube(1, s.zmin, s.zmax); }
std::optional<Aabb> object_bounds(const Cone& s) {
  const double r = std::max(std::abs(s.zmin), std::abs(s.zmax));
  return cube(r, s.zmin, s.zmax);
}
std::optional<Aabb> object_bounds(const Torus& s) { return cube(up(s.major + s.minor), -s.minor, s.minor); }
std::optional<Aabb> object_bounds(const SurfaceOfRevolution& s) {
  // a Bézier piece lies in the convex hull of its control points
  double r = 0, zlo = kInf, zhi = -kInf;
  for (const auto& p : s.profile) {
    r = std::max(r, p[0]);
    zlo = std::min(zlo, p[1]);
    zhi = std::max(zhi, p[1]);
  }
  return cube(r, zlo, zhi);
}
std::optional<Aabb> object_bounds(const Implicit& s) { return Aabb{s.lo, s.hi}; }
template <class S>
std::optional<Aabb> object_bounds(const S&) {
  return std::nullopt;  // unbounded
}

// M·corner for the eight corners, each coordinate widened by its rounding bound
// (three products and three sums: |error| ≤ γ6·Σ|m_ij·c_j|, taken as 2^-49·Σ + 2^-1000).
Aabb to_world(const Transform& T, const Aabb& b) {
  BoxBuilder out;
  for (int k = 0; k < 8; ++k) {
    const Vec3d c{(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z};
    Vec3d w, e;
    for (int i = 0; i < 3; ++i) {
      double sum = T.a(i, 3), mag = std::abs(T.a(i, 3));
      for (int j = 0; j < 3; ++j) {
        sum += T.a(i, j) * c[j];
        mag += std::abs(T.a(i, j) * c[j]);
      }
      w[i] = sum;
      e[i] = mag * 0x1p-49 + 0x1p-1000;
    }
    out.add(w - e);
    out.add(w + e);
  }
  return out.b;
}

}  // namespace

std::optional<Aabb> csg_bounds(const Csg& c) {
  if (c.op == CsgOp::difference) return world_bounds(c.children.front());
  std::optional<Aabb> acc;
  for (std::size_t i = 0; i < c.children.size(); ++i) {
    const auto b = world_bounds(c.children[i]);
    if (c.op == CsgOp::union_) {
      if (!b) return std::nullopt;
      if (!acc) acc = b;
      for (int k = 0; k < 3; ++k) {
        acc->lo[k] = std::min(acc->lo[k], b->lo[k]);
        acc->hi[k] = std::max(acc->hi[k], b->hi[k]);
      }
    } else if (b) {  // intersection: inside every bounded child's box
      if (!acc) acc = b;
      for (int k = 0; k < 3; ++k) {
        acc->lo[k] = std::max(acc->lo[k], b->lo[k]);
        acc->hi[k] = std::min(acc->hi[k], b->hi[k]);
      }
    }
  }
  if (acc && c.op == CsgOp::intersection)
    for (int k = 0; k < 3; ++k)
      if (acc->lo[k] > acc->hi[k]) acc->hi[k] = acc->lo[k];  // empty: a point box
  return acc;
}

std::optional<Aabb> world_bounds(const Object& o) {
  if (o.is_csg()) return csg_bounds(*o.csg);
  const auto b = std::visit([](const auto& s) { return object_bounds(s); }, o.shape);
  if (!b || !o.transform) return b;
  return finite(to_world(*o.transform, *b));
}

}  // namespace raycert
