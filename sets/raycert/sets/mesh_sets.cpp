#include "raycert/sets/mesh_sets.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <array>
#include <map>
#include <random>
#include <tuple>

#include "raycert/core/dd.h"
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

namespace raycert::sets {
namespace {

Aabb origin_box(const Mesh& m) {
  const Aabb& b = m.bvh.box;
  const Vec3d grow = 0.5 * (b.hi - b.lo);
  const double g = std::max({grow.x, grow.y, grow.z});
  return {b.lo - Vec3d{g, g, g}, b.hi + Vec3d{g, g, g}};
}

Vec3d in(Rng& rng, const Aabb& b) {
  return {rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y), rng.uniform(b.lo.z, b.hi.z)};
}

// a − b when it is exact
std::optional<Vec3d> exact_difference(const Vec3d& a, const Vec3d& b) {
  Vec3d d;
  for (int i = 0; i < 3; ++i) {
    const DD s = two_sum(a[i], -b[i]);
    if (s.lo != 0 || !std::isfinite(s.hi)) return std::nullopt;
    d[i] = s.hi;
  }
  return d;
}

// (a + b)/2 when it is exact
std::optional<Vec3d> exact_midpoint(const Vec3d& a, const Vec3d& b) {
  Vec3d m;
  for (int i = 0; i < 3; ++i) {
    const DD s = two_sum(a[i], b[i]);
    if (s.lo != 0 || !std::isfinite(s.hi)) return std::nullopt;
    m[i] = 0.5 * s.hi;
    if (2 * m[i] != s.hi) return std::nullopt;  // the halving lost a bit (subnormal)
  }
  return m;
}

}  // namespace

std::vector<Ray> rays_at_vertices_and_edges(const Mesh& mesh, std::uint64_t seed, long n) {
  Rng rng(seed);
  const Aabb box = origin_box(mesh);
  std::vector<Ray> out;
  out.reserve(std::size_t(n));
  const long last = long(mesh.triangle_count()) - 1;
  for (long i = 0, tries = 0; i < n; ++tries) {
    if (tries > 1000 * (n + 1)) throw std::runtime_error("rays_at_vertices_and_edges: no exact ray found in 1000 draws");
    const auto k = std::size_t(rng.integer(0L, last));
    if (mesh.is_degenerate(k)) continue;
    const int c = int(rng.integer(0L, 2L));
    std::optional<Vec3d> target = mesh.corner(k, c);
    if (i % 2 == 1) target = exact_midpoint(mesh.corner(k, c), mesh.corner(k, (c + 1) % 3));
    if (!target) continue;
    const Vec3d o = in(rng, box);
    const std::optional<Vec3d> d = exact_difference(*target, o);
    if (!d || (d->x == 0 && d->y == 0 && d->z == 0)) continue;
    out.push_back(Ray{o, *d});
    ++i;
  }
  return out;
}

std::vector<Ray> rays_through_bounds(const Mesh& mesh, std::uint64_t seed, long n) {
  Rng rng(seed);
  const Aabb box = origin_box(mesh);
  const Aabb& b = mesh.bvh.box;
  std::vector<Ray> out;
  out.reserve(std::size_t(n));
  while (long(out.size()) < n) {
    const Vec3d o = in(rng, box), t = in(rng, b);
    if (!(o == t)) out.push_back(Ray{o, t - o});
  }
  return out;
}

std::string model_dir() {
  if (const char* e = std::getenv("RAYCERT_MODELS"); e && *e) return e;
#ifdef RAYCERT_MODEL_DIR
  return RAYCERT_MODEL_DIR;
#else
  return "models";
#endif
}

const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names{"elephant.off", "armadillo.off", "bunny00.off", "fandisk.off", "sphere.ply", "sphere.stl"};
  return names;
}

}  // namespace raycert::sets
