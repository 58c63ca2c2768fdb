// Triangle mesh (src/raycert/shapes/mesh.h) through its BVH, in the fast and robust tiers.
// first: the hit of least t, ties to the lower prim (the triangle index); any: the first
// triangle found that is hit; all (crossings): in fast and robust one `cross` event per
// triangle hit, sorted by t then prim (a surface: no inside) — so a ray through a shared
// edge or vertex may give several crossings where it crosses once or grazes (certified
// and exact give one event per contact, decided exactly: mesh_exact.cpp,
// docs/guarantees.md). Traversal is near first and shrinks the interval to the best hit
// so far.
// fast: the plain slab test and the seed's triangle test on its own faces (FaceT:
//   the plane and the projected corner data, in leaf order), generic in the scalar T; a
//   scene object builds them on first use and reads the mesh's nodes in place (MeshLazy);
//   no promise (a ray through a shared edge may slip between the two triangles, or
//   between two boxes).
// robust: the conservative slab test (bvh.h) and robust::intersect(Triangle) in two
//   halves (triangle.h: the classification on the corners, then t from the triangle's
//   double-double normal, derived only for a triangle that passes): the
//   watertight test decides every shared edge and vertex with the same exact signs from
//   both sides, and no box that holds a hit is culled, so a ray through a closed mesh never
//   escapes — except a ray lying in the plane of a triangle it meets: robust takes that
//   triangle as a miss (triangle.h), and the neighbour across the edge the ray crosses may
//   see the ray on the in-plane triangle's side (1 ray in 10^5 in the tests' bumpy mesh;
//   the certified tier gets it right). Culling after a hit uses best.t + best.t_err: no triangle whose exact t is at
//   most the best one's is skipped. The ordering between two hits is that of their rounded
//   t; where two t's lie within their error bounds the certified tier decides.
// certified and exact: exact/raycert/exact/certified.h and exact.h; a transformed mesh's
// certified filter on the bounded ray: certified::filter below (mesh.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/accel/bvh.h"
#include "raycert/intersect/triangle.h"
#include "raycert/shapes/mesh.h"

namespace raycert {

namespace fast {

// The fast tier's face of a triangle, in BVH leaf order: what the seed's test reads from
// PatchT — the plane (n, d), then V0 and the edges on the projection (px, py) — and
// nothing else (the point is P0 + t·p1, the normal the unit n): 88 bytes in double,
// where a PatchT is 144 and the corners by index would cost a cache miss each.
template <class T>
struct FaceT {
  Vec3<T> n;               // PlanarPatch::n
  T d{};                   // PlanarPatch::d
  T v0x{}, v0y{};          // V0[px], V0[py]
  T e1x{}, e1y{};          // PlanarPatch::e1[px], e1[py]
  T e2x{}, e2y{};          // PlanarPatch::e2[px], e2[py]
  std::uint8_t proj = 0;   // px in bits 0–1, py in bits 2–3, solve_v_on_x in bit 4
  [[nodiscard]] int px() const { return proj & 3; }
  [[nodiscard]] int py() const { return (proj >> 2) & 3; }
  [[nodiscard]] bool v_on_x() const { return (proj & 16) != 0; }
};

// The faces of a mesh in leaf order (faces[k]: triangle m.bvh.prims[k]), from the
// triangles make_triangle builds (trusted_triangle), each value converted to T.
template <class T>
[[nodiscard]] std::vector<FaceT<T>> faces_of(const Mesh& m) {
  std::vector<FaceT<T>> f(m.bvh.prims.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::uint32_t p = m.bvh.prims[k];
    const Triangle t = trusted_triangle(m.corner(p, 0), m.corner(p, 1), m.corner(p, 2));
    const int px = t.proj_x, py = t.proj_y;
    f[k] = {Vec3<T>(t.n), T(t.d), T(t.v0[px]), T(t.v0[py]), T(t.e1[px]), T(t.e1[py]), T(t.e2[px]), T(t.e2[py]),
            std::uint8_t(px | py << 2 | (t.solve_v_on_x ? 16 : 0))};
  }
  return f;
}

using raycert::Bvh4Node;

// What the fast walk reads: the mesh's four-child nodes (Bvh::quads, in every scalar:
// their float boxes are converted), the faces and the triangle of each face; in a scalar
// other than double also each face's unit normal, PatchT's (the double unit normal
// converted), which n in T no longer determines.
template <class T>
struct MeshView {
  const Bvh4Node* quads = nullptr;  // the mesh's own, which must outlive this
  const FaceT<T>* faces = nullptr;
  const std::uint32_t* prim = nullptr;
  const Vec3<T>* unit_normal = nullptr;  // null: unit_normal_of(n), exact for double
};

// The fast tier's mesh in the scalar T: the faces, the triangle of each face (and in
// T ≠ double each face's unit normal); the nodes are the mesh's.
template <class T>
struct MeshT {
  const Bvh4Node* quads = nullptr;  // the mesh's own (Bvh::quads), which must outlive this
  std::vector<FaceT<T>> faces;
  std::vector<std::uint32_t> prim;
  std::vector<Vec3<T>> unit_normal;
};

template <class T>
[[nodiscard]] MeshView<T> view(const MeshT<T>& s) {
  return {s.quads, s.faces.data(), s.prim.data(), s.unit_normal.empty() ? nullptr : s.unit_normal.data()};
}

template <class T>
[[nodiscard]] MeshT<T> prepare(const Mesh& m) {
  MeshT<T> s;
  s.quads = m.bvh.quads.data();
  s.faces = faces_of<T>(m);
  s.prim = m.bvh.prims;
  if constexpr (!std::is_same_v<T, double>)
    for (std::uint32_t p : s.prim) {
      const Triangle t = m.triangle(p);
      s.unit_normal.push_back(Vec3<T>(t.unit_normal));
    }
  return s;
}

// A scene object's fast data for a mesh: in double the mesh's own nodes and prims, and
// the faces, built the first time the fast tier asks (once, thread-safe), so that a run
// of the other tiers does not hold them. Copies of the object share it: their meshes are
// copies of one mesh, which nothing changes after make_mesh (a fuzz block's copy of a
// 10^4-triangle model must not rebuild 10^4 faces for its 16 rays).
class MeshLazy {
 public:
  MeshLazy() : s_(std::make_shared<State>()) {}
  // `m`: the mesh this data belongs to (the object's shape)
  [[nodiscard]] MeshView<double> view(const Mesh& m) const {
    std::call_once(s_->once, [&] { s_->faces = faces_of<double>(m); });
    return {m.bvh.quads.data(), s_->faces.data(), m.bvh.prims.data(), nullptr};
  }
  [[nodiscard]] bool built() const { return !s_->faces.empty(); }

 private:
  struct State {
    std::once_flag once;
    std::vector<FaceT<double>> faces;
  };
  std::shared_ptr<State> s_;
};

// The seed's triangle test (fast_planar.h) on face k: bit for bit intersect_triangle on
// the triangle's PatchT (the same operations on the same values).
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect_face(const MeshView<T>& s, std::uint32_t k, const RayT<T>& r,
                                                    Query q) {
  const FaceT<T>& f = s.faces[k];
  bool ok = false;
  const std::optional<T> t = plane_t_ranged(f.n, f.d, r, ok);
  if (!t) return std::nullopt;
  const int px = f.px(), py = f.py();
  const T dx = (r.origin[px] + *t * r.dir[px]) - f.v0x, dy = (r.origin[py] + *t * r.dir[py]) - f.v0y;
  return patch_at<true>(
      *t, ok, dx, dy, f.e1x, f.e1y, f.e2x, f.e2y, [&] { return r.origin + *t * r.dir; },
      [&] {
        if (s.unit_normal) return s.unit_normal[k];
        return Vec3<T>(unit_normal_of(Vec3d(double(f.n.x), double(f.n.y), double(f.n.z))));
      },
      q);
}

// The plain test of a node's four children in T: in double the vector test (slab4_plain),
// in another scalar each child's slab_plain in T on its float box converted.
template <class T>
[[nodiscard]] unsigned plain_children(const Bvh4Node& n, const RayT<T>& r, const Vec3<T>& inv, T tmax, T tn[4]) {
  if constexpr (std::is_same_v<T, double>) {
    return slab4_plain(n, r.origin, inv, r.tmin, tmax, tn);
  } else {  // float → double → T is exact, as float → T is
    return children_met(n, [&](int j) {
      const Aabb b = child_box(n, j);
      return slab_plain(Vec3<T>(b.lo), Vec3<T>(b.hi), r.origin, inv, r.tmin, tmax, tn[j]);
    });
  }
}

// Visits every triangle whose box the plain slab test passes, near first (the four-child
// nodes, traverse4_near_first; a deferred leaf's faces prefetched); `on_hit(k, h, stop)`
// receives face k's hit, returns the new tmax and sets `stop` to end the walk.
template <class T, class OnHit>
void walk(const MeshView<T>& s, const RayT<T>& r, Query q, OnHit&& on_hit) {
  Vec3<T> inv;
  for (int i = 0; i < 3; ++i) inv[i] = T(1) / r.dir[i];
  RayT<T> cur = r;
  bool stop = false;
  traverse4_near_first<T>(
      s.quads, r.tmin, [&](const Bvh4Node& n, T tn[4]) { return plain_children(n, r, inv, cur.tmax, tn); },
      [&](const T& tn) { return !(cur.tmax < tn); },
      [&](std::uint32_t first, std::uint32_t count) {
        for (std::uint32_t k = first; k < first + count; ++k)
          if (auto h = intersect_face(s, k, cur, q)) {
            cur.tmax = on_hit(k, *h, stop);
            if (stop) return true;
          }
        return false;
      },
      [&](std::uint32_t first) { __builtin_prefetch(&s.faces[first]); });
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const MeshView<T>& s, const RayT<T>& r, Query q,
                                               long* prim = nullptr) {
  std::optional<HitT<T>> best;
  std::uint32_t best_prim = 0;
  walk(s, r, q, [&](std::uint32_t k, const HitT<T>& h, bool& stop) {
    if (!best || h.t < best->t || (!(best->t < h.t) && s.prim[k] < best_prim)) {
      best = h;
      best_prim = s.prim[k];
    }
    stop = q.mode == Mode::any;
    return best->t;  // closed interval: a later tie at the same t is still seen
  });
  if (best && prim) *prim = long(best_prim);
  return best;
}

template <class T>
[[nodiscard]] Crossings crossings(const MeshView<T>& s, const RayT<T>& r, Query q) {
  Crossings x;
  walk(s, r, q, [&](std::uint32_t k, const HitT<T>& h, bool&) {
    Event e;
    e.hit.t = double(h.t);
    e.hit.has = h.has;
    e.hit.point = Vec3d(h.point);
    e.hit.normal = Vec3d(h.normal);
    e.hit.u = double(h.u);
    e.hit.v = double(h.v);
    e.prim = long(s.prim[k]);
    x.events.push_back(e);
    return r.tmax;
  });
  std::sort(x.events.begin(), x.events.end(), [](const Event& a, const Event& b) {
    return a.hit.t < b.hit.t || (!(b.hit.t < a.hit.t) && a.prim < b.prim);
  });
  return x;
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const MeshT<T>& s, const RayT<T>& r, Query q, long* prim = nullptr) {
  return intersect(view(s), r, q, prim);
}
template <class T>
[[nodiscard]] Crossings crossings(const MeshT<T>& s, const RayT<T>& r, Query q) {
  return crossings(view(s), r, q);
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Mesh& m, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Mesh& m, const Ray& r, Query q);
}  // namespace robust

namespace certified {
// A transformed mesh: the ray mapped into object space within bounds. The BVH with the
// interval slab test (bvh.h) on the bounded ray, certified::filter(Triangle, BRay) per
// triangle. Decided only when the answer is the exact one: first — the hit of least
// exact t, which needs every triangle that could come first decided and the winner's
// rounded t strictly below every other hit's (rounding is monotone; equal rounded t's
// — a ray through a shared edge, or a tie that would go to the lower prim — cannot be
// ordered from bounds, so they are undecided); any — some decided hit; a miss — every
// triangle in a box the ray may meet decided as a miss. `prim` is set on a decided hit;
// Filtered::t is the winner's bounded t. Undecided: the exact tier on the rational ray.
[[nodiscard]] Filtered filter(const Mesh& m, const BRay& r, Query q, long* prim = nullptr);
}  // namespace certified

namespace detail {
// Near-first walk of the mesh's BVH with the conservative slab test (the robust,
// certified and exact tiers). `on_triangle(k)` is called for each leaf position k (the
// triangle mesh.bvh.prims[k]) of a passed leaf and returns false to stop; the caller may
// lower `tmax` between calls.
// The walk both use: `test(node, tn)` the children a conservative test passes.
template <class Test, class OnTriangle>
void walk_leaf_positions(const Mesh& m, double tmin, const double& tmax, Test&& test, OnTriangle&& on_triangle) {
  traverse4_near_first(
      m.bvh.quads.data(), tmin, test, [&](double tn) { return tn <= tmax; },
      [&](std::uint32_t first, std::uint32_t count) {
        // every corner of the leaf asked for at once: the tests below read them one
        // triangle after another, behind branches that end a test early
        for (std::uint32_t k = first; k < first + count; ++k)
          for (int j = 0; j < 3; ++j) __builtin_prefetch(&m.vertices[m.leaf_indices[k][std::size_t(j)]]);
        for (std::uint32_t k = first; k < first + count; ++k)
          if (!on_triangle(k)) return true;
        return false;
      },
      [](std::uint32_t) {});
}

template <class OnTriangle>
void walk_conservative(const Mesh& m, const Ray& r, const double& tmax, OnTriangle&& on_triangle) {
  const SlabRay sr = slab_ray(r, m.bvh.boxes_in_slab_range);
  walk_leaf_positions(
      m, r.tmin, tmax, [&](const Bvh4Node& n, double tn[4]) { return slab4_conservative(n, sr, r.tmin, tmax, tn); },
      on_triangle);
}

// The same walk for a ray known within bounds (a transformed mesh): the interval slab
// test (bvh.h); `tmin` a lower bound of the exact tmin, `tmax` an upper bound of the
// exact one, which the caller may lower between calls.
template <class OnTriangle>
void walk_interval(const Mesh& m, const IntervalSlabRay& sr, double tmin, const double& tmax,
                   OnTriangle&& on_triangle) {
  // each child's interval test on its float box (which holds its double box)
  walk_leaf_positions(
      m, tmin, tmax,
      [&](const Bvh4Node& n, double tn[4]) {
        return children_met(n, [&](int j) { return slab_interval(child_box(n, j), sr, tmin, tmax, tn[j]); });
      },
      on_triangle);
}

// Corner j of the triangle at leaf position k.
[[nodiscard]] inline const Vec3d& face_corner(const Mesh& m, std::uint32_t k, int j) {
  return m.vertices[m.leaf_indices[k][std::size_t(j)]];
}
}  // namespace detail

}  // namespace raycert
