#include "raycert/sets/mesh_sets.h"

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <tuple>

#include "raycert/core/error.h"
#include "raycert/sets/rng.h"

namespace raycert::sets {
namespace {

// Welds corner points into vertices and triangles.
struct Welder {
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  std::vector<Vec3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::uint32_t at(const Vec3d& p) {
    auto [it, added] = index.try_emplace({p.x, p.y, p.z}, std::uint32_t(vertices.size()));
    if (added) vertices.push_back(p);
    return it->second;
  }
  void add(const Vec3d& a, const Vec3d& b, const Vec3d& c) { tris.push_back({at(a), at(b), at(c)}); }
};

}  // namespace

Mesh weld(const std::vector<Triangle>& tris) {
  Welder w;
  for (const Triangle& t : tris) w.add(t.v0, t.v1, t.v2);
  return make_mesh(std::move(w.vertices), std::move(w.tris));
}

Mesh cube_mesh(int cells) { return weld(cube_surface(cells)); }

Mesh bumpy_mesh(int m) {
  Welder w;
  long k = 1;
  while (k < 2 * m) k *= 2;
  auto moved = [k](Vec3d p) {
    const long s = 3 * long(p.x) + 5 * long(p.y) + 7 * long(p.z);
    const long h = ((s % 5) + 5) % 5 - 2;
    return (double(k + h) / double(k)) * p;  // exact: a small integer times a dyadic
  };
  const int n = 2 * m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto corner = [&](int di, int dj) {
            Vec3d p;
            p[axis] = double(m * side);
            p[a] = double(-m + i + di);
            p[b] = double(-m + j + dj);
            return moved(p);
          };
          const Vec3d p00 = corner(0, 0), p10 = corner(1, 0), p01 = corner(0, 1), p11 = corner(1, 1);
          // outward winding on every face is not needed (a surface), only closedness
          if ((i + j) % 2 == 0) {
            w.add(p00, p10, p11);
            w.add(p00, p11, p01);
          } else {
            w.add(p00, p10, p01);
            w.add(p10, p11, p01);
          }
        }
    }
  return make_mesh(std::move(w.vertices), std::move(w.tris), "bumpy_mesh");
}

std::vector<Ray> rays_to_mesh(const Mesh& mesh, double inner, std::uint64_t seed, long n) {
  Rng rng(seed);
  const long k = long(inner * 8);
  std::vector<Ray> out;
  out.reserve(std::size_t(n));
  for (long i = 0; i < n; ++i) {
    const Vec3d o{double(rng.integer(-k, k)) / 8, double(rng.integer(-k, k)) / 8, double(rng.integer(-k, k)) / 8};
    const auto t = std::size_t(rng.integer(0L, long(mesh.triangle_count()) - 1));
    const Vec3d vs[3] = {mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)};
    Vec3d target;
    switch (i % 3) {
      case 0: target = vs[rng.integer(0L, 2L)]; break;
      case 1: {
        const long e = rng.integer(0L, 2L);
        target = vs[e] + (double(rng.integer(1L, 15L)) / 16) * (vs[(e + 1) % 3] - vs[e]);
        break;
      }
      default: {
        const double a = double(rng.integer(1L, 7L)) / 16, b = double(rng.integer(1L, 7L)) / 16;
        target = vs[0] + a * (vs[1] - vs[0]) + b * (vs[2] - vs[0]);
      }
    }
    out.push_back(Ray{o, target - o});
  }
  return out;
}

Mesh random_mesh(std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Vec3d> pool;
  for (long i = 0; i < n / 2 + 3; ++i) pool.push_back(rng.in_box(-2, 2));
  std::vector<std::array<std::uint32_t, 3>> idx;
  const long top = long(pool.size()) - 1;
  while (long(idx.size()) < n) {
    // mostly small triangles from nearby pool entries, some large ones across the box
    const auto a = std::uint32_t(rng.integer(0L, top));
    std::uint32_t b, c;
    if (rng.integer(0L, 9L) > 0) {
      b = std::uint32_t(std::clamp<long>(long(a) + rng.integer(-8L, 8L), 0, top));
      c = std::uint32_t(std::clamp<long>(long(a) + rng.integer(-8L, 8L), 0, top));
    } else {
      b = std::uint32_t(rng.integer(0L, top));
      c = std::uint32_t(rng.integer(0L, top));
    }
    if (a == b || b == c || a == c) continue;
    try {
      (void)make_triangle(pool[a], pool[b], pool[c]);
    } catch (const InputError&) {
      continue;
    }
    idx.push_back({a, b, c});
  }
  return make_mesh(std::move(pool), std::move(idx), "random_mesh");
}

std::vector<Ray> random_rays(std::uint64_t seed, long n) {
  Rng rng(seed);
  std::vector<Ray> out;
  for (long i = 0; i < n; ++i) {
    const Vec3d o = rng.in_box(-4, 4), target = rng.in_box(-2.5, 2.5);
    out.push_back(Ray{o, target - o});
  }
  return out;
}

}  // namespace raycert::sets
