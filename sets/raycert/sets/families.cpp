#include "raycert/sets/families.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "raycert/sets/csg_sets.h"
#include "raycert/sets/implicit_sets.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/sets/planar_sets.h"
#include "raycert/sets/polynomial_sets.h"
#include "raycert/sets/quadric_sets.h"
#include "raycert/sets/rng.h"
#include "raycert/shapes/mesh_io.h"

namespace raycert::sets {
namespace {

ObjectSet as_objects(const std::vector<Case>& cases) {
  ObjectSet s;
  for (const auto& c : cases) {
    s.items.push_back({s.objects.size(), c.ray});
    s.objects.push_back(make_object("o", c.shape));
  }
  return s;
}

// Special patterns in place of ray components (a quarter of the components of a third
// of the rays each).
ObjectSet raw_bits(ObjectSet s, std::uint64_t seed) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double special[] = {0.0,     -0.0, 0x1p-1074, -0x1p-1074, 0x1p-1022, 0x1.fffffffffffffp+1023, -0x1p+1000,
                            0x1p-600, 1e300, std::numeric_limits<double>::quiet_NaN(), inf, -inf};
  Rng rng(seed ^ 0x5bd1e995u);
  for (auto& item : s.items) {
    if (rng.integer(0, 2) != 0) continue;
    double* c[8] = {&item.ray.origin.x, &item.ray.origin.y, &item.ray.origin.z, &item.ray.dir.x,
                    &item.ray.dir.y,    &item.ray.dir.z,    &item.ray.tmin,     &item.ray.tmax};
    for (double* x : c)
      if (rng.integer(0, 3) == 0) *x = special[rng.integer<std::size_t>(0, std::size(special) - 1)];
  }
  return s;
}

Family with_raw_bits(Family f) {
  auto uniform = f.generators.front().make;
  f.generators.push_back({"raw-bits", [uniform](std::uint64_t seed, long n) { return raw_bits(uniform(seed, n), seed); }});
  return f;
}

// One family per kind, with each named set that applies to it (a set: name, make(kind,
// seed, n), applies(kind)), and raw-bits.
template <class Kind, std::size_t N, class Set>
void add_kinds(std::vector<Family>& out, const Kind (&kinds)[N], const std::vector<Set>& sets,
               const char* (*name)(Kind)) {
  for (Kind k : kinds) {
    Family f{name(k), {}};
    for (const auto& p : sets)
      if (p.applies(k))
        f.generators.push_back({p.name, [k, make = p.make](std::uint64_t s, long n) { return make(k, s, n); }});
    out.push_back(with_raw_bits(f));
  }
}

constexpr int mesh_cells = 4;  // 12·4² = 192 triangles

// The public model set (mesh_sets.h), each model read once and shared by every block: a
// block's copy of the object shares its fast data too (fast::MeshLazy).
std::shared_ptr<const Object> model(const std::string& name) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const Object>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto& m = cache[name];
  if (!m) m = std::make_shared<const Object>(make_object(name, read_mesh_file(model_dir() + "/" + name)));
  return m;
}

// `model`: each block one model of the set, drawn by the block's seed; absent, with a note
// on stderr, when the models are not installed (Debian's libcgal-demo).
std::optional<Family> model_family() {
  for (const std::string& n : model_names())
    if (!std::filesystem::exists(model_dir() + "/" + n)) {
      std::cerr << "raycert: the fuzz family 'model' is left out: " << model_dir() << "/" << n
                << " is missing (Debian's libcgal-demo; scripts/model_set.sh installs it)\n";
      return std::nullopt;
    }
  auto block = [](std::vector<Ray> (*rays)(const Mesh&, std::uint64_t, long)) {
    return [rays](std::uint64_t s, long n) {
      const auto& names = model_names();
      const std::string& name = names[std::size_t(Rng(s ^ 0x6d6f64656cULL).integer(0L, long(names.size()) - 1))];
      const std::shared_ptr<const Object> m = model(name);
      ObjectSet o;
      for (const Ray& r : rays(std::get<Mesh>(m->shape), s, n)) o.items.push_back({0, r});
      o.objects.push_back(*m);
      return o;
    };
  };
  Family f{"model", {}};
  f.generators.push_back({"vertex-edge", block(&rays_at_vertices_and_edges)});
  f.generators.push_back({"uniform", block(&rays_through_bounds)});
  return f;
}

std::vector<Family> build() {
  std::vector<Family> out;
  for (Kind k : all_kinds) {
    Family f{kind_name(k), {}};
    f.generators.push_back({"uniform", [k](std::uint64_t s, long n) { return as_objects(uniform(k, s, n)); }});
    for (const auto& h : hard_sets())
      f.generators.push_back({h.name, [k, make = h.make](std::uint64_t s, long n) { return as_objects(make(k, s, n)); }});
    out.push_back(with_raw_bits(f));
  }
  for (Solid k : all_solids) {
    Family f{solid_name(k), {}};
    f.generators.push_back({"uniform", [k](std::uint64_t s, long n) { return uniform(k, s, n); }});
    for (const auto& h : hard_object_sets()) {
      if (h.name == "through-features" && !has_features(k)) continue;
      f.generators.push_back({h.name, [k, make = h.make](std::uint64_t s, long n) { return make(k, s, n); }});
    }
    out.push_back(with_raw_bits(f));
  }
  for (QuadricKind k : all_quadric_kinds) {
    Family f{quadric_kind_name(k), {}};
    for (const auto& q : quadric_sets()) {
      if (q.name == "rim-apex" && k != QuadricKind::cylinder && k != QuadricKind::cone) continue;
      f.generators.push_back({q.name, [k, make = q.make](std::uint64_t s, long n) { return make(k, s, n); }});
    }
    out.push_back(with_raw_bits(f));
  }
  add_kinds(out, all_poly_kinds, poly_sets(), poly_kind_name);
  add_kinds(out, all_implicit_kinds, implicit_sets(), implicit_kind_name);
  add_kinds(out, all_csg_kinds, csg_sets(), csg_kind_name);
  Family mesh{"mesh", {}};
  mesh.generators.push_back({"from-inside", [](std::uint64_t s, long n) {
                               ObjectSet o;
                               o.objects.push_back(make_object("mesh", cube_mesh(mesh_cells)));
                               for (const Ray& r : rays_from_inside(mesh_cells, s, n)) o.items.push_back({0, r});
                               return o;
                             }});
  mesh.generators.push_back({"to-mesh", [](std::uint64_t s, long n) {
                               ObjectSet o;
                               const Mesh m = bumpy_mesh(2);
                               for (const Ray& r : rays_to_mesh(m, 0.5, s, n)) o.items.push_back({0, r});
                               o.objects.push_back(make_object("mesh", m));
                               return o;
                             }});
  mesh.generators.push_back({"uniform", [](std::uint64_t s, long n) {
                               ObjectSet o;
                               o.objects.push_back(make_object("mesh", cube_mesh(mesh_cells)));
                               Rng rng(s);
                               for (long i = 0; i < n; ++i) {
                                 const Vec3d a = rng.in_box(-12, 12);
                                 o.items.push_back({0, Ray{a, rng.in_box(-5, 5) - a}});
                               }
                               return o;
                             }});
  out.push_back(mesh);
  if (std::optional<Family> m = model_family()) out.push_back(std::move(*m));
  return out;
}

}  // namespace

const std::vector<Family>& families() {
  static const std::vector<Family> f = build();
  return f;
}

}  // namespace raycert::sets
