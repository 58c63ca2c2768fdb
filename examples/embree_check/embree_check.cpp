// Embree 3 as a peer: trace rays at a closed triangle mesh in Embree's default and robust
// scene modes and dump its answers for `raycert validate` (run.sh does both and tabulates).
//
// The mesh is a cube whose faces are n × n grids of quads, each split into two triangles,
// every vertex moved along its ray from the centre by a random factor in [1, 1.125) and
// rounded to float: a closed surface, no two neighbouring triangles coplanar, coordinates
// with full float mantissas. The rays' origins and directions are floats too, so Embree
// (float32) and raycert (--precision float32) see the same rays.
//
// Ray sets (each `--rays` long, or fewer where the mesh has fewer vertices):
//   vertex-inside   from the centre with the vertex as direction: through it exactly, t = 1;
//   edge-inside     from the centre through the float nearest a random point of an edge
//                   (on the edge, or beside it by that rounding: the rays a leak needs);
//   edge-outside    from outside (2× that point) back through it: a crossing, or a touch
//                   on a silhouette edge;
//   grazing         from outside at a small angle (2^-10 … 2^-4) to a triangle's plane, aimed at a
//                   point inside it;
//   uniform         from interior points in random directions.
// Files written in OUT_DIR: mesh.obj, scene.json, rays_SET.csv; for MODE default and
// robust, hits_SET_MODE.bin (RTCRayHit records after rtcIntersect1, in the rays' order)
// and allhits_SET_MODE.csv (ray, how many hits Embree reports along the whole ray with an
// intersection filter that rejects each, against raycert's certified count of contacts:
// more is a double hit — one crossing counted twice — fewer a crossing lost).
//
// usage: embree_check OUT_DIR [--grid N] [--rays N] [--seed S]
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "raycert/exact/scene.h"
#include "raycert/exact/trace.h"
#include "raycert/scene/scene_io.h"

namespace {

struct V3 {
  double x, y, z;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_float(double x) { return double(float(x)) == x; }

struct Mesh {
  std::vector<V3> v;
  std::vector<std::array<std::uint32_t, 3>> t;
};

// The displaced cube (see the opening comment): grid point g of the cube [−1, 1]³ moved
// along its ray from the centre by a factor 1 + r, r uniform in [0, 1/8), each coordinate
// then rounded to float (full 24-bit mantissas: the rounding a float tracer's edge tests
// meet in practice).
Mesh make_mesh(int n, std::mt19937_64& rng) {
  Mesh m;
  std::uniform_real_distribution<double> bump(0, 0.125);
  std::map<std::array<int, 3>, std::uint32_t> index;
  const auto vertex = [&](std::array<int, 3> g) {
    if (auto it = index.find(g); it != index.end()) return it->second;
    const double s = 1 + bump(rng);
    V3 p{s * (2.0 * g[0] / n - 1), s * (2.0 * g[1] / n - 1), s * (2.0 * g[2] / n - 1)};
    p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
    const auto id = std::uint32_t(m.v.size());
    m.v.push_back(p);
    index.emplace(g, id);
    return id;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= 1; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int a = (axis + 1) % 3, b = (axis + 2) % 3;
          const auto g = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[std::size_t(axis)] = side * n;
            p[std::size_t(a)] = i + di;
            p[std::size_t(b)] = j + dj;
            return vertex(p);
          };
          const std::uint32_t q[4] = {g(0, 0), g(1, 0), g(1, 1), g(0, 1)};
          const bool flip_diagonal = (i + j) % 2 == 1;
          const std::array<std::uint32_t, 3> tris[2] = {
              flip_diagonal ? std::array{q[0], q[1], q[3]} : std::array{q[0], q[1], q[2]},
              flip_diagonal ? std::array{q[1], q[2], q[3]} : std::array{q[0], q[2], q[3]}};
          for (auto tri : tris) {
            // outward: the winding's normal points away from the centre
            const V3 nrm = cross(m.v[tri[1]] - m.v[tri[0]], m.v[tri[2]] - m.v[tri[0]]);
            if (dot(nrm, m.v[tri[0]]) < 0) std::swap(tri[1], tri[2]);
            m.t.push_back(tri);
          }
        }
  return m;
}

struct RaySpec {
  V3 o, d;
};

void write_rays(const std::string& path, const std::vector<RaySpec>& rays) {
  std::ofstream f(path);
  f << "ray,ox,oy,oz,dx,dy,dz,tmin,tmax\n";
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RaySpec& r = rays[i];
    f << i;
    for (double x : {r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z}) f << ',' << raycert::format_double(x);
    f << ",0,inf\n";
  }
}

struct AllHits {
  RTCIntersectContext ctx;  // first: Embree passes this pointer back to the filter
  int count = 0;
};

void count_and_reject(const RTCFilterFunctionNArguments* args) {
  auto* c = reinterpret_cast<AllHits*>(args->context);
  for (unsigned i = 0; i < args->N; ++i)
    if (args->valid[i] != 0) {
      ++c->count;
      args->valid[i] = 0;  // go on along the ray
    }
}

RTCRayHit embree_ray(const RaySpec& s) {
  RTCRayHit rh{};
  rh.ray.org_x = float(s.o.x);
  rh.ray.org_y = float(s.o.y);
  rh.ray.org_z = float(s.o.z);
  rh.ray.dir_x = float(s.d.x);
  rh.ray.dir_y = float(s.d.y);
  rh.ray.dir_z = float(s.d.z);
  rh.ray.tnear = 0;
  rh.ray.tfar = INFINITY;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: embree_check OUT_DIR [--grid N] [--rays N] [--seed S]\n";
    return 2;
  }
  const std::string dir = argv[1];
  int grid = 16;
  long per_set = 2000;
  unsigned long seed = 1;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--grid") grid = std::atoi(argv[i + 1]);
    else if (k == "--rays") per_set = std::atol(argv[i + 1]);
    else if (k == "--seed") seed = std::strtoul(argv[i + 1], nullptr, 10);
    else {
      std::cerr << "embree_check: unknown option " << k << "\n";
      return 2;
    }
  }
  if (grid < 2 || grid > 1024 || per_set < 1) {
    std::cerr << "embree_check: --grid 2 … 1024, --rays ≥ 1\n";
    return 2;
  }
  std::mt19937_64 rng(seed);
  const Mesh m = make_mesh(grid, rng);
  {
    std::ofstream obj(dir + "/mesh.obj");
    obj << "# embree_check: a displaced cube, " << m.t.size() << " triangles\n";
    for (const V3& p : m.v)
      obj << "v " << raycert::format_double(p.x) << ' ' << raycert::format_double(p.y) << ' '
          << raycert::format_double(p.z) << "\n";
    for (const auto& t : m.t) obj << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << "\n";
    std::ofstream(dir + "/scene.json") << R"({"raycert_scene": 1, "objects": [{"id": "mesh", "type": "mesh", "obj": "mesh.obj"}]})"
                                       << "\n";
  }

  // the ray sets; every coordinate rounded to float, so Embree and raycert see the same ray
  std::uniform_real_distribution<double> uni(0, 1);
  const auto to_float = [](V3 p) { return V3{double(float(p.x)), double(float(p.y)), double(float(p.z))}; };
  const auto interior = [&] { return to_float(V3{uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5}); };
  std::vector<std::pair<std::string, std::vector<RaySpec>>> sets;
  {
    std::vector<RaySpec> rs;
    std::vector<std::size_t> order(m.v.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    // from the centre: the direction is the vertex itself, so the ray meets it exactly
    for (std::size_t i = 0; i < order.size() && long(rs.size()) < per_set; ++i) rs.push_back({{0, 0, 0}, m.v[order[i]]});
    sets.emplace_back("vertex-inside", rs);
  }
  std::vector<std::array<std::uint32_t, 2>> edges;
  {
    std::set<std::array<std::uint32_t, 2>> e;
    for (const auto& t : m.t)
      for (int k = 0; k < 3; ++k) e.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    edges.assign(e.begin(), e.end());
    std::shuffle(edges.begin(), edges.end(), rng);
  }
  // the float nearest a point of an edge: on the edge, or beside it by a rounding
  const auto edge_point = [&](std::size_t i) {
    const auto& e = edges[i % edges.size()];
    return to_float(m.v[e[0]] + uni(rng) * (m.v[e[1]] - m.v[e[0]]));
  };
  {
    std::vector<RaySpec> in, out;
    for (long i = 0; i < per_set; ++i) {
      const V3 p = edge_point(std::size_t(i));
      in.push_back({{0, 0, 0}, p});  // from the centre, through p exactly
      out.push_back({2.0 * p, -1.0 * p});  // from outside, back through p exactly
    }
    sets.emplace_back("edge-inside", in);
    sets.emplace_back("edge-outside", out);
  }
  {
    std::vector<RaySpec> rs;
    while (long(rs.size()) < per_set) {
      const auto& t = m.t[std::size_t(uni(rng) * double(m.t.size())) % m.t.size()];
      const V3 a = m.v[t[0]], b = m.v[t[1]], c = m.v[t[2]];
      double u = uni(rng), v = uni(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const V3 p = a + u * (b - a) + v * (c - a);
      V3 nrm = cross(b - a, c - a);
      const double ln = std::sqrt(dot(nrm, nrm));
      nrm = (1 / ln) * nrm;
      V3 tan = b - a;
      tan = (1 / std::sqrt(dot(tan, tan))) * tan;
      const double angle = std::ldexp(1.0, -4 - int(uni(rng) * 7));  // 2^-4 … 2^-10
      const V3 d = tan + (-angle) * nrm;                             // towards the surface
      const V3 o = p + (-2.0) * d;
      // round to floats so that Embree and raycert see the same ray
      rs.push_back({to_float(o), to_float(d)});
    }
    sets.emplace_back("grazing", rs);
  }
  {
    std::vector<RaySpec> rs;
    std::normal_distribution<double> g(0, 1);
    while (long(rs.size()) < per_set) {
      const V3 d{double(float(g(rng))), double(float(g(rng))), double(float(g(rng)))};
      if (dot(d, d) == 0) continue;
      rs.push_back({interior(), d});
    }
    sets.emplace_back("uniform", rs);
  }
  for (const auto& [name, rs] : sets)
    for (const RaySpec& r : rs)
      for (double x : {r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z})
        if (!is_float(x)) {
          std::cerr << "embree_check: a ray of " << name << " is not in floats\n";
          return 1;
        }

  for (const auto& [name, rs] : sets) write_rays(dir + "/rays_" + name + ".csv", rs);

  // raycert's certified count of contacts along each ray (mode all: one event per contact)
  const raycert::Scene rc = raycert::exact::scene_of_mesh_file(dir + "/mesh.obj", raycert::Precision::float32);

  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) {
    std::cerr << "embree_check: rtcNewDevice failed\n";
    return 1;
  }
  for (const char* mode : {"default", "robust"}) {
    RTCScene scene = rtcNewScene(device);
    // the context filter counts every hit along a ray (allhits_*.csv); it does not change
    // how a triangle is intersected
    const bool robust = std::strcmp(mode, "robust") == 0;
    rtcSetSceneFlags(scene, RTCSceneFlags(RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | (robust ? RTC_SCENE_FLAG_ROBUST : 0)));
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.v.size()));
    for (std::size_t i = 0; i < m.v.size(); ++i) {
      vb[3 * i] = float(m.v[i].x);
      vb[3 * i + 1] = float(m.v[i].y);
      vb[3 * i + 2] = float(m.v[i].z);
    }
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.t.size()));
    for (std::size_t i = 0; i < m.t.size(); ++i)
      for (int k = 0; k < 3; ++k) ib[3 * i + std::size_t(k)] = m.t[i][std::size_t(k)];
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);  // geomID 0: the scene's object 0
    rtcCommitScene(scene);

    for (const auto& [name, rs] : sets) {
      std::ofstream bin(dir + "/hits_" + name + "_" + mode + ".bin", std::ios::binary);
      std::ofstream all(dir + "/allhits_" + name + "_" + mode + ".csv");
      all << "ray,embree,certified\n";
      for (std::size_t i = 0; i < rs.size(); ++i) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh = embree_ray(rs[i]);
        rtcIntersect1(scene, &ctx, &rh);
        bin.write(reinterpret_cast<const char*>(&rh), sizeof rh);
        // every hit along the ray: an intersection filter that counts and rejects each
        AllHits ah;
        rtcInitIntersectContext(&ah.ctx);
        ah.ctx.filter = count_and_reject;
        RTCRayHit rh2 = embree_ray(rs[i]);
        rtcIntersect1(scene, &ah.ctx, &rh2);
        const raycert::Ray ray{{rs[i].o.x, rs[i].o.y, rs[i].o.z}, {rs[i].d.x, rs[i].d.y, rs[i].d.z}, 0, INFINITY};
        const auto ev = raycert::trace_all(rc, ray, raycert::Query{raycert::Mode::all, raycert::out::t},
                                           raycert::Tier::certified);
        all << i << ',' << ah.count << ',' << ev.events.size() << "\n";
      }
    }
    rtcReleaseGeometry(geom);
    rtcReleaseScene(scene);
  }
  rtcReleaseDevice(device);
  std::cout << "embree_check: " << m.t.size() << " triangles, " << sets.size() << " ray sets of up to " << per_set
            << " rays, in " << dir << "\n";
  return 0;
}
