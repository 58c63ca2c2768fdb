// Shapes from raw bytes, one decoder per family, shared by the family targets and by the
// transformed target. Every double is a raw 64-bit pattern (fuzz_input.h) unless a flag
// byte says otherwise; each shape is built by the library's make_* constructor, which
// throws InputError on bad data (the caller skips the input). Layouts:
//   planar      kind%3: 0 plane     normal, d, flags (bit 0: a frame origin, u, v follows)
//                       1 triangle  v0, v1, v2
//                       2 parallelogram origin, u, v
//   polygon     count (M = 3 + count%8), form%3, flags (bit 0: planarity tolerance 0,
//               the exact test, else the default), then the vertices:
//                 form 0: M raw points
//                 form 1: z (one double), then M × (x, y): the polygon lies in z = const
//                 form 2: a, b, c, then M × (x, y) with z = fl(fl(a·x + b·y) + c): a
//                         tilted plane, planar to rounding (the tolerance decides)
//   polyhedral  kind%3: 0 parallel planes  normal, count (1 + count%8), offsets
//                       1 convex polyhedron count (K = 1 + count%12), K × (n, d); the
//                         half-spaces must have a common point (exact::check_nonempty,
//                         as the scene reader's caller checks)
//                       2 box  min, max
//   mesh        vertices (V = 3 + byte%6), triangles (T = 1 + byte%6), flags (bit 0: grid
//               coordinates, one signed byte each, else raw doubles), V points, then
//               T × 3 index bytes (each %V)
//   quadric     kind%5: 0 general quadric  q (10 doubles: a b c d e f g h i j)
//                       1 revolution quadric a, b, c
//                       2 sphere   center, radius, flags (bit 0: pole, equator follow)
//                       3 cylinder, 4 cone: flags (bit 0: zmin follows, else −inf;
//                         bit 1: zmax follows, else +inf), then the given bounds
//   torus       major, minor
//   revolution  count (n = 1 + count%4 pieces), flags (bit 0: grid coordinates, a signed byte
//               /4 each, else raw doubles), 3n + 1 points (r, z)
//   algebraic   count (1 + count%12 terms), each term i, j, k (bytes, each %9) and a
//   transform   flags (bit 0: all 16 entries raw; else rows 0–2 raw, row 3 = 0 0 0 1)
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "fuzz_input.h"
#include "raycert/exact/exact.h"
#include "raycert/scene/shape.h"
#include "raycert/scene/transform.h"

namespace raycert::fuzz {

[[nodiscard]] inline Shape decode_planar(FuzzInput& in) {
  switch (in.byte() % 3) {
    case 0: {
      const Vec3d n = in.vec3();
      const double d = in.raw_double();
      std::optional<PlaneFrame> frame;
      if (in.byte() & 1u) {
        const Vec3d o = in.vec3(), u = in.vec3(), v = in.vec3();
        frame = PlaneFrame{o, u, v};
      }
      return make_plane(n, d, frame);
    }
    case 1: {
      const Vec3d v0 = in.vec3(), v1 = in.vec3(), v2 = in.vec3();
      return make_triangle(v0, v1, v2);
    }
    default: {
      const Vec3d o = in.vec3(), u = in.vec3(), v = in.vec3();
      return make_parallelogram(o, u, v);
    }
  }
}

[[nodiscard]] inline Shape decode_polygon(FuzzInput& in) {
  const int m = 3 + in.byte() % 8;
  const int form = in.byte() % 3;
  const double tolerance = (in.byte() & 1u) ? 0.0 : default_planarity_tolerance;
  std::vector<Vec3d> vs(static_cast<std::size_t>(m));
  if (form == 0) {
    for (auto& v : vs) v = in.vec3();
  } else if (form == 1) {
    const double z = in.raw_double();
    for (auto& v : vs) {
      const double x = in.raw_double(), y = in.raw_double();
      v = {x, y, z};
    }
  } else {
    const double a = in.raw_double(), b = in.raw_double(), c = in.raw_double();
    for (auto& v : vs) {
      const double x = in.raw_double(), y = in.raw_double();
      // rounded at each step (the build has -ffp-contract=off: no fused a·x + b·y)
      const double ax = a * x, by = b * y;
      v = {x, y, (ax + by) + c};
    }
  }
  return make_polygon(std::move(vs), "polygon", tolerance);
}

[[nodiscard]] inline Shape decode_polyhedral(FuzzInput& in) {
  switch (in.byte() % 3) {
    case 0: {
      const Vec3d n = in.vec3();
      std::vector<double> d(static_cast<std::size_t>(1 + in.byte() % 8));
      for (auto& x : d) x = in.raw_double();
      return make_parallel_planes(n, std::move(d));
    }
    case 1: {
      std::vector<HalfSpace> hs(static_cast<std::size_t>(1 + in.byte() % 12));
      for (auto& h : hs) {
        h.n = in.vec3();
        h.d = in.raw_double();
      }
      ConvexPolyhedron p = make_convex_polyhedron(std::move(hs));
      exact::check_nonempty(p);
      return p;
    }
    default: {
      const Vec3d lo = in.vec3(), hi = in.vec3();
      return make_box(lo, hi);
    }
  }
}

[[nodiscard]] inline Shape decode_mesh(FuzzInput& in) {
  const std::uint32_t nv = 3 + in.byte() % 6;
  const int nt = 1 + in.byte() % 6;
  const bool grid = in.byte() & 1u;
  std::vector<Vec3d> vs(nv);
  for (auto& v : vs) v = grid ? in.grid_vec3() : in.vec3();
  std::vector<std::array<std::uint32_t, 3>> tris(static_cast<std::size_t>(nt));
  for (auto& t : tris)
    for (auto& i : t) i = in.byte() % nv;
  return make_mesh(std::move(vs), std::move(tris));
}

[[nodiscard]] inline Shape decode_quadric(FuzzInput& in) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int kind = in.byte() % 5;
  switch (kind) {
    case 0: {
      std::array<double, 10> q{};
      for (auto& x : q) x = in.raw_double();
      return make_quadric(q);
    }
    case 1: {
      const double a = in.raw_double(), b = in.raw_double(), c = in.raw_double();
      return make_revolution_quadric(a, b, c);
    }
    case 2: {
      const Vec3d c = in.vec3();
      const double r = in.raw_double();
      if (in.byte() & 1u) {
        const Vec3d pole = in.vec3(), equator = in.vec3();
        return make_sphere(c, r, pole, equator);
      }
      return make_sphere(c, r);
    }
    default: {
      const std::uint8_t flags = in.byte();
      const double zmin = (flags & 1u) ? in.raw_double() : -inf;
      const double zmax = (flags & 2u) ? in.raw_double() : inf;
      if (kind == 3) return make_cylinder(zmin, zmax);
      return make_cone(zmin, zmax);
    }
  }
}

// The torus: major and minor as raw doubles (any pattern; make_torus refuses the invalid).
[[nodiscard]] inline Shape decode_torus(FuzzInput& in) {
  const double a = in.raw_double(), b = in.raw_double();
  return make_torus(a, b);
}

// The algebraic surface: a count byte (1 + count % 12 terms), each term three exponent bytes
// (each % 9, so degrees up to 16 and beyond, which make_algebraic refuses above 16) and a raw
// coefficient.
[[nodiscard]] inline Shape decode_algebraic(FuzzInput& in) {
  const int n = 1 + in.byte() % 12;
  std::vector<AlgebraicTerm> terms;
  for (int k = 0; k < n; ++k) {
    AlgebraicTerm t;
    t.i = in.byte() % 9;
    t.j = in.byte() % 9;
    t.k = in.byte() % 9;
    t.a = in.raw_double();
    terms.push_back(t);
  }
  return make_algebraic(std::move(terms));
}

// The surface of revolution: a count byte (n = 1 + count%4 pieces), a flags byte (bit 0: grid
// coordinates, one signed byte each /4, else raw doubles), then 3n + 1 points (r, z).
[[nodiscard]] inline Shape decode_revolution(FuzzInput& in) {
  const int n = 1 + in.byte() % 4;
  const bool grid = in.byte() & 1u;
  std::vector<std::array<double, 2>> pts;
  for (int i = 0; i < 3 * n + 1; ++i) {
    const double r = grid ? in.grid() / 4 : in.raw_double();
    const double z = grid ? in.grid() / 4 : in.raw_double();
    pts.push_back({r, z});
  }
  return make_surface_of_revolution(std::move(pts));
}

[[nodiscard]] inline Transform decode_transform(FuzzInput& in) {
  std::array<double, 16> m{};
  const bool raw_last_row = in.byte() & 1u;
  for (std::size_t i = 0; i < 12; ++i) m[i] = in.raw_double();
  if (raw_last_row) {
    for (std::size_t i = 12; i < 16; ++i) m[i] = in.raw_double();
  } else {
    m[15] = 1;
  }
  return make_transform(m);
}

}  // namespace raycert::fuzz
