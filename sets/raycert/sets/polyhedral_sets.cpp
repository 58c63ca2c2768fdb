#include "raycert/sets/polyhedral_sets.h"

#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "raycert/sets/rng.h"

namespace raycert::sets {
namespace {

// A face for aiming: its vertices (world space) and its unit normal (outward for solids).
struct Face {
  std::vector<Vec3d> vertices;
  Vec3d normal;
};

// The convex hull of a few dyadic points with few bits, computed exactly in doubles:
// every cross product, dot product and plane value below is exact for such data.
struct Hull {
  std::vector<HalfSpace> planes;
  std::vector<std::vector<int>> on_plane;  // indices of the points on each plane
  std::vector<int> vertices;               // points on three or more planes
  std::vector<std::pair<int, int>> edges;  // vertex pairs sharing two planes
};

Hull convex_hull(const std::vector<Vec3d>& p) {
  Hull h;
  const int m = int(p.size());
  std::vector<std::uint64_t> seen;  // a plane is known by the set of points on it
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k) {
        Vec3d n = cross(p[j] - p[i], p[k] - p[i]);
        if (n.x == 0 && n.y == 0 && n.z == 0) continue;  // collinear
        double d = -dot(n, p[i]);
        int below = 0, above = 0;
        std::uint64_t mask = 0;
        for (int q = 0; q < m; ++q) {
          const double s = dot(n, p[q]) + d;
          below += s < 0;
          above += s > 0;
          if (s == 0) mask |= std::uint64_t(1) << q;
        }
        if (below > 0 && above > 0) continue;  // not a supporting plane
        if (above > 0) n = -n, d = -d;   // outward: the points satisfy n·X + d ≤ 0
        bool known = false;
        for (std::uint64_t s : seen) known |= s == mask;
        if (known) continue;
        seen.push_back(mask);
        h.planes.push_back({n + Vec3d{0, 0, 0}, d + 0.0});  // no −0
        std::vector<int> on;
        for (int q = 0; q < m; ++q)
          if (mask >> q & 1) on.push_back(q);
        h.on_plane.push_back(std::move(on));
      }
  auto planes_with = [&](int a, int b) {
    int c = 0;
    for (std::uint64_t s : seen) c += (s >> a & 1) && (s >> b & 1);
    return c;
  };
  for (int a = 0; a < m; ++a)
    if (planes_with(a, a) >= 3) h.vertices.push_back(a);
  for (std::size_t x = 0; x < h.vertices.size(); ++x)
    for (std::size_t y = x + 1; y < h.vertices.size(); ++y)
      if (planes_with(h.vertices[x], h.vertices[y]) >= 2) h.edges.emplace_back(h.vertices[x], h.vertices[y]);
  return h;
}

// An affine map X → L·X + b (object → world); the 4×4 row-major matrix of a Transform.
struct Affine {
  double l[3][3];
  Vec3d b;
  Vec3d map(const Vec3d& p) const {
    Vec3d r;
    for (int i = 0; i < 3; ++i) r[i] = l[i][0] * p.x + l[i][1] * p.y + l[i][2] * p.z + b[i];
    return r;
  }
  // a normal to world space: the cofactor matrix (det·L⁻ᵀ, det > 0 here), normalised
  Vec3d normal(const Vec3d& n) const {
    Vec3d r;
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      Vec3d c;
      for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        c[j] = l[i1][j1] * l[i2][j2] - l[i1][j2] * l[i2][j1];
      }
      r[i] = dot(c, n);
    }
    return (1 / std::sqrt(dot(r, r))) * r;
  }
  std::array<double, 16> matrix() const {
    return {l[0][0], l[0][1], l[0][2], b.x, l[1][0], l[1][1], l[1][2], b.y,
            l[2][0], l[2][1], l[2][2], b.z, 0,       0,       0,       1};
  }
};

// Non-uniform scale 2^[-2, 2] per axis, then an upper and a lower shear with entries in
// [-1, 1], then a shift in [-1, 1]^3: non-integer entries, det = the product of the scales.
Affine random_affine(Rng& rng) {
  double s[3], u[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, w[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (double& x : s) x = std::exp2(rng.uniform(-2, 2));
  u[0][1] = rng.uniform(-1, 1), u[0][2] = rng.uniform(-1, 1), u[1][2] = rng.uniform(-1, 1);
  w[1][0] = rng.uniform(-1, 1), w[2][0] = rng.uniform(-1, 1), w[2][1] = rng.uniform(-1, 1);
  Affine a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double x = 0;
      for (int k = 0; k < 3; ++k) x += u[i][k] * w[k][j];
      a.l[i][j] = x * s[j];
    }
  a.b = rng.in_box(-1, 1);
  return a;
}

// One random shape, its data as drawn, and what the ray sets aim at (world space).
struct Draft {
  Solid kind = Solid::box;
  // data
  Vec3d normal;                  // parallel planes
  std::vector<double> offsets;   // parallel planes
  std::vector<HalfSpace> planes; // convex polyhedron
  Vec3d lo, hi;                  // box (object space when transformed)
  std::vector<Vec3d> vertices;   // polygon; triangle (object space)
  std::optional<Affine> affine;  // transformed objects
  // aiming
  std::vector<Vec3d> extent;     // points whose bounding box is the shape's bounds
  double spread = 0.6;           // aim within spread × extent of the bounds' centre
  // planar shapes aim in their plane instead: at0 + a·e1 + b·e2, a, b ∈ [ab_lo, ab_hi]
  std::optional<std::array<Vec3d, 3>> aim_frame;
  double ab_lo = 0, ab_hi = 0;
  std::vector<Face> faces;
  // exact features (through-features): vertices, edges as index pairs into them
  std::vector<Vec3d> feature_vertices;
  std::vector<std::pair<int, int>> feature_edges;
  std::vector<HalfSpace> feature_planes;  // a solid's exact planes (dyadic data: exact values)
  bool solid = false;
};

std::vector<Vec3d> box_corners(const Vec3d& lo, const Vec3d& hi) {
  std::vector<Vec3d> c;
  for (int i = 0; i < 8; ++i) c.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  return c;
}

// Faces and features of a hull of `pts`, mapped by `a` when given.
void take_hull(Draft& d, const std::vector<Vec3d>& pts, const Hull& h, const Affine* a) {
  for (std::size_t k = 0; k < h.planes.size(); ++k) {
    Face f;
    for (int q : h.on_plane[k]) f.vertices.push_back(a ? a->map(pts[std::size_t(q)]) : pts[std::size_t(q)]);
    const Vec3d n = h.planes[k].n;
    f.normal = a ? a->normal(n) : (1 / std::sqrt(dot(n, n))) * n;
    d.faces.push_back(std::move(f));
  }
  for (const Vec3d& p : pts) d.extent.push_back(a ? a->map(p) : p);
  if (a) return;  // the mapped features are not exact
  d.feature_planes = h.planes;
  std::vector<int> index(pts.size(), -1);
  for (int v : h.vertices) {
    index[std::size_t(v)] = int(d.feature_vertices.size());
    d.feature_vertices.push_back(pts[std::size_t(v)]);
  }
  for (auto [x, y] : h.edges) d.feature_edges.emplace_back(index[std::size_t(x)], index[std::size_t(y)]);
}

Draft draft_parallel_planes(Rng& rng) {
  Draft d;
  d.kind = Solid::parallel_planes;
  const Vec3d dir = rng.direction();
  d.normal = std::exp2(rng.uniform(-2, 2)) / std::sqrt(dot(dir, dir)) * dir;
  const double len = std::sqrt(dot(d.normal, d.normal));
  const int count = rng.integer(3, 5);
  for (int i = 0; i < count; ++i) d.offsets.push_back(len * rng.uniform(-1, 1));
  d.extent = box_corners({-1, -1, -1}, {1, 1, 1});
  // each plane: a square of half-size 1 about the foot of the normal from the origin
  const Vec3d un = (1 / len) * d.normal;
  Vec3d u = cross(un, std::abs(un.x) < 0.5 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
  u = (1 / std::sqrt(dot(u, u))) * u;
  const Vec3d v = cross(un, u);
  for (double off : d.offsets) {
    const Vec3d foot = (-off / len) * un;
    d.faces.push_back({{foot + u + v, foot - u + v, foot - u - v, foot + u - v}, un});
  }
  return d;
}

Draft draft_convex_polyhedron(Rng& rng) {
  for (;;) {
    // integer points near the sphere of radius 16, scaled by 1/16 (exact)
    std::vector<Vec3d> pts;
    const int want = rng.integer(6, 9);
    while (int(pts.size()) < want) {
      Vec3d v = rng.direction();
      v = (16 / std::sqrt(dot(v, v))) * v;
      const Vec3d p{std::round(v.x) / 16, std::round(v.y) / 16, std::round(v.z) / 16};
      bool dup = false;
      for (const Vec3d& q : pts) dup |= q.x == p.x && q.y == p.y && q.z == p.z;
      if (!dup) pts.push_back(p);
    }
    const Hull h = convex_hull(pts);
    if (h.planes.size() < 8 || h.planes.size() > 14) continue;
    Draft d;
    d.kind = Solid::convex_polyhedron;
    d.planes = h.planes;
    d.solid = true;
    take_hull(d, pts, h, nullptr);
    return d;
  }
}

Draft draft_box(Rng& rng, bool transformed) {
  Draft d;
  d.kind = transformed ? Solid::transformed_box : Solid::box;
  for (int i = 0; i < 3; ++i) {
    d.lo[i] = rng.integer(-16, 0) / 16.0;
    d.hi[i] = d.lo[i] + rng.integer(8, 32) / 16.0;
  }
  if (transformed) d.affine = random_affine(rng);
  const std::vector<Vec3d> corners = box_corners(d.lo, d.hi);
  take_hull(d, corners, convex_hull(corners), d.affine ? &*d.affine : nullptr);
  d.spread = transformed ? 0.5 : 1.0;  // a box fills its bounds; a sheared one less so
  d.solid = true;
  return d;
}

Draft draft_polygon(Rng& rng) {
  Draft d;
  d.kind = Solid::polygon;
  Vec3d e1, e2, n;
  do {
    for (int i = 0; i < 3; ++i) e1[i] = rng.integer(-3, 3) / 8.0, e2[i] = rng.integer(-3, 3) / 8.0;
    n = cross(e1, e2);
  } while (dot(n, n) < 1.0 / 64);
  const Vec3d v0{rng.integer(-8, 8) / 16.0, rng.integer(-8, 8) / 16.0, rng.integer(-8, 8) / 16.0};
  // a four-pointed star: tips at radius R_i on the axes, notches at (±r, ±r) with
  // r < min R / 2, so each notch is a reflex vertex (non-convex) and the star is simple
  double tip[4], rmin = 4;
  for (double& t : tip) t = rng.integer(8, 16) / 4.0, rmin = std::min(rmin, t);
  const double r = rng.integer(2, int(rmin * 4) - 1) / 8.0;
  const double ab[8][2] = {{tip[0], 0}, {r, r}, {0, tip[1]}, {-r, r}, {-tip[2], 0}, {-r, -r}, {0, -tip[3]}, {r, -r}};
  for (const auto& [a, b] : ab) d.vertices.push_back(v0 + a * e1 + b * e2);
  d.aim_frame = {v0, e1, e2};
  d.ab_hi = 0.55 * std::max(std::max(tip[0], tip[1]), std::max(tip[2], tip[3]));
  d.ab_lo = -d.ab_hi;
  d.extent = d.vertices;
  d.faces.push_back({d.vertices, (1 / std::sqrt(dot(n, n))) * n});
  d.feature_vertices = d.vertices;
  for (int i = 0; i < 8; ++i) d.feature_edges.emplace_back(i, (i + 1) % 8);
  return d;
}

Draft draft_transformed_triangle(Rng& rng) {
  Draft d;
  d.kind = Solid::transformed_triangle;
  Vec3d a, b, c, n;
  do {
    a = rng.in_box(-1, 1), b = rng.in_box(-1, 1), c = rng.in_box(-1, 1);
    n = cross(b - a, c - a);
  } while (dot(n, n) < 1e-3);  // keep away from slivers
  d.vertices = {a, b, c};
  d.affine = random_affine(rng);
  Face f{{}, d.affine->normal(n)};
  for (const Vec3d& p : d.vertices) f.vertices.push_back(d.affine->map(p));
  d.extent = f.vertices;
  d.aim_frame = {f.vertices[0], f.vertices[1] - f.vertices[0], f.vertices[2] - f.vertices[0]};
  d.ab_lo = -0.1, d.ab_hi = 0.9;  // about half of that square is the triangle
  d.faces.push_back(std::move(f));
  return d;
}

Draft draft(Solid k, Rng& rng) {
  switch (k) {
    case Solid::parallel_planes: return draft_parallel_planes(rng);
    case Solid::convex_polyhedron: return draft_convex_polyhedron(rng);
    case Solid::box: return draft_box(rng, false);
    case Solid::polygon: return draft_polygon(rng);
    case Solid::transformed_triangle: return draft_transformed_triangle(rng);
    case Solid::transformed_box: return draft_box(rng, true);
  }
  return draft_box(rng, false);
}

// X → s·X + c applied to the shape's data and to what the sets aim at (s > 0, so
// normals stay). Rounded: only log-scales uses it.
void place(Draft& d, double s, const Vec3d& c) {
  auto pt = [&](Vec3d& p) { p = s * p + c; };
  for (double& off : d.offsets) off = s * off - dot(d.normal, c);
  for (HalfSpace& h : d.planes) h.d = s * h.d - dot(h.n, c);
  if (d.affine) {
    for (auto& row : d.affine->l)
      for (double& x : row) x *= s;
    pt(d.affine->b);
  } else {
    pt(d.lo), pt(d.hi);
    for (Vec3d& p : d.vertices) pt(p);
  }
  for (Vec3d& p : d.extent) pt(p);
  if (d.aim_frame) pt((*d.aim_frame)[0]), (*d.aim_frame)[1] = s * (*d.aim_frame)[1], (*d.aim_frame)[2] = s * (*d.aim_frame)[2];
  for (Face& f : d.faces)
    for (Vec3d& p : f.vertices) pt(p);
  d.feature_vertices.clear(), d.feature_edges.clear(), d.feature_planes.clear();
}

Object build(const Draft& d, std::size_t index) {
  const std::string id = std::string(solid_name(d.kind)) + "_" + std::to_string(index);
  std::optional<Transform> m;
  if (d.affine) m = make_transform(d.affine->matrix());
  switch (d.kind) {
    case Solid::parallel_planes: return make_object(id, make_parallel_planes(d.normal, d.offsets));
    case Solid::convex_polyhedron: return make_object(id, make_convex_polyhedron(d.planes));
    case Solid::polygon: return make_object(id, make_polygon(d.vertices));
    case Solid::transformed_triangle:
      return make_object(id, make_triangle(d.vertices[0], d.vertices[1], d.vertices[2]), m);
    case Solid::box:
    case Solid::transformed_box: return make_object(id, make_box(d.lo, d.hi), m);
  }
  return make_object(id, make_box(d.lo, d.hi), m);
}

// A point of the bounding box of d.extent scaled by 2·spread about its centre, or of
// the shape's plane near it (planar shapes): a ray through it hits about half the time.
Vec3d aim(const Draft& d, Rng& rng) {
  if (d.aim_frame) {
    const auto& [at, e1, e2] = *d.aim_frame;
    return at + rng.uniform(d.ab_lo, d.ab_hi) * e1 + rng.uniform(d.ab_lo, d.ab_hi) * e2;
  }
  Vec3d lo = d.extent[0], hi = d.extent[0];
  for (const Vec3d& p : d.extent)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  Vec3d r;
  for (int i = 0; i < 3; ++i) {
    const double mid = 0.5 * (lo[i] + hi[i]), half = d.spread * (hi[i] - lo[i]);
    r[i] = mid + half * rng.uniform(-1, 1);
  }
  return r;
}

// A point of the face enlarged by 20% about its centroid (a random convex combination).
Vec3d aim_on_face(const Face& f, Rng& rng) {
  Vec3d centre{0, 0, 0}, p{0, 0, 0};
  double total = 0;
  for (const Vec3d& v : f.vertices) {
    const double w = -std::log(rng.uniform(1e-300, 1));
    centre = centre + v;
    p = p + w * v;
    total += w;
  }
  centre = (1.0 / double(f.vertices.size())) * centre;
  return centre + 1.2 * ((1 / total) * p - centre);
}

Vec3d unit(const Vec3d& v) { return (1 / std::sqrt(dot(v, v))) * v; }

// n rays, a new shape every rays_per_shape: `ray(d, rng)` draws one for the draft d.
template <class MakeDraft, class MakeRay>
ObjectSet generate(long n, Rng& rng, MakeDraft&& make_draft, MakeRay&& make_ray) {
  ObjectSet s;
  s.items.reserve(std::size_t(std::max(0L, n)));
  std::optional<Draft> d;
  for (long i = 0; i < n; ++i) {
    if (i % rays_per_shape == 0) {
      d = make_draft();
      s.objects.push_back(build(*d, s.objects.size()));
    }
    s.items.push_back({s.objects.size() - 1, make_ray(*d, rng)});
  }
  return s;
}

}  // namespace

const char* solid_name(Solid k) {
  switch (k) {
    case Solid::parallel_planes: return "parallel_planes";
    case Solid::convex_polyhedron: return "convex_polyhedron";
    case Solid::box: return "box";
    case Solid::polygon: return "polygon";
    case Solid::transformed_triangle: return "transformed_triangle";
    case Solid::transformed_box: return "transformed_box";
  }
  return "?";
}

bool has_features(Solid k) { return k == Solid::convex_polyhedron || k == Solid::box || k == Solid::polygon; }

ObjectSet uniform(Solid k, std::uint64_t seed, long n) {
  Rng rng(seed);
  return generate(n, rng, [&] { return draft(k, rng); }, [](const Draft& d, Rng& g) {
    const Vec3d o = g.in_box(-3, 3);
    const double len = std::exp2(g.uniform(-3, 3));
    // infinite planes: a ray aimed at them nearly always hits, so the family gets random
    // directions (from outside its slab, about half of them point away)
    if (d.kind == Solid::parallel_planes) return Ray{o, len * g.direction()};
    return Ray{o, len * (aim(d, g) - o)};
  });
}

ObjectSet near_parallel(Solid k, std::uint64_t seed, long n) {
  Rng rng(seed);
  return generate(n, rng, [&] { return draft(k, rng); }, [](const Draft& d, Rng& g) {
    const Face& f = d.faces[std::size_t(g.integer(0, int(d.faces.size()) - 1))];
    const Vec3d target = aim_on_face(f, g);
    const Vec3d w = unit(cross(f.normal, g.direction()));  // along the plane
    const double angle = std::pow(10.0, g.uniform(-12, -3));
    const double back = std::pow(10.0, g.uniform(-6, 0)) / std::tan(angle);
    const Vec3d dir = std::cos(angle) * w - std::sin(angle) * f.normal;  // descending onto the plane
    return Ray{target - back * dir, dir};
  });
}

ObjectSet far_origin(Solid k, std::uint64_t seed, long n) {
  Rng rng(seed);
  return generate(n, rng, [&] { return draft(k, rng); }, [](const Draft& d, Rng& g) {
    const Vec3d target = aim(d, g);
    const Vec3d o = target - std::pow(10.0, g.uniform(6, 8)) * unit(g.direction());
    return Ray{o, target - o};
  });
}

ObjectSet log_scales(Solid k, std::uint64_t seed, long n) {
  Rng rng(seed);
  double s = 1;
  Vec3d c{0, 0, 0};
  return generate(
      n, rng,
      [&] {
        Draft d = draft(k, rng);
        s = std::pow(10.0, rng.uniform(-8, 8));
        c = s * rng.in_box(-100, 100);
        place(d, s, c);
        return d;
      },
      [&](const Draft& d, Rng& g) {
        const Vec3d o = s * g.in_box(-3, 3) + c;
        return Ray{o, aim(d, g) - o};
      });
}

ObjectSet through_features(Solid k, std::uint64_t seed, long n) {
  if (!has_features(k)) return {};
  Rng rng(seed);
  long i = 0;
  return generate(n, rng, [&] { return draft(k, rng); }, [&](const Draft& d, Rng& g) {
    const long j = i++;
    // target: a vertex, or a point k/16 along an edge (dyadic, exactly on the edge)
    Vec3d target;
    if (j % 2 == 0) {
      target = d.feature_vertices[std::size_t(g.integer(0, int(d.feature_vertices.size()) - 1))];
    } else {
      const auto [a, b] = d.feature_edges[std::size_t(g.integer(0, int(d.feature_edges.size()) - 1))];
      const Vec3d va = d.feature_vertices[std::size_t(a)], vb = d.feature_vertices[std::size_t(b)];
      target = va + (g.integer(1, 15) / 16.0) * (vb - va);
    }
    // from inside a solid: the mean of four random vertices (dyadic) if strictly inside
    if (d.solid && j % 4 < 2) {
      for (int tries = 0; tries < 64; ++tries) {
        Vec3d o{0, 0, 0};
        for (int q = 0; q < 4; ++q) o = o + d.feature_vertices[std::size_t(g.integer(0, int(d.feature_vertices.size()) - 1))];
        o = 0.25 * o;
        bool inside = true;
        for (const HalfSpace& h : d.feature_planes) inside &= dot(h.n, o) + h.d < 0;  // exact
        if (inside) return Ray{o, target - o};
      }
    }
    // from outside (or off the polygon's plane): a dyadic offset, possibly in the plane
    Vec3d away{0, 0, 0};
    while (away.x == 0 && away.y == 0 && away.z == 0)
      away = {g.integer(-32, 32) / 8.0, g.integer(-32, 32) / 8.0, g.integer(-32, 32) / 8.0};
    return Ray{target + away, -away};
  });
}

const std::vector<NamedObjectSet>& hard_object_sets() {
  static const std::vector<NamedObjectSet> s{{"near-parallel", near_parallel},
                                             {"far-origin", far_origin},
                                             {"log-scales", log_scales},
                                             {"through-features", through_features}};
  return s;
}

}  // namespace raycert::sets
