// Bounding-volume hierarchy over axis-aligned boxes, and the slab tests that cull it.
//
// Box [lo, hi] (closed). The ray meets it within [tmin, tmax] iff
//   max(tmin, tnear_x, tnear_y, tnear_z) ≤ min(tmax, tfar_x, tfar_y, tfar_z),
// tnear_i, tfar_i the sorted (lo_i − P0_i)/p1_i, (hi_i − P0_i)/p1_i; when p1_i = 0 the slab
// is the whole line if lo_i ≤ P0_i ≤ hi_i, else empty.
// Build: binned surface-area heuristic (12 bins on the centroids; a node visit is costed
// as two primitive tests, since the walk waits on memory more than on arithmetic), leaves
// of at most bvh_leaf_size primitives, flattened depth first (the first child of an interior node is
// the next node). Boxes are min/max of the exact double vertex coordinates, so they are
// exact: a primitive lies in its box in every tier.
// fast: the plain slab test with 1/p1 (no promise). robust, certified, exact: the
// conservative slab test below, which never rejects a box that exact arithmetic says the
// ray meets within [tmin, tmax] (derivation in docs/guarantees.md and at slab_lower).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "raycert/core/fp_constants.h"
#include "raycert/core/ray.h"
#include "raycert/core/vec3.h"

namespace raycert {

struct Aabb {
  Vec3d lo, hi;
};

inline constexpr std::uint32_t bvh_leaf_size = 4;
// A leaf of the four-child nodes: a binary subtree of at most this many primitives.
inline constexpr std::uint32_t quad_leaf_max = 8;
// The cost of a node visit in primitive tests, for the build's SAH and the four-child
// collapse. 1 is the textbook's; the walk waits on memory (a node is a cache miss, a
// leaf's faces are contiguous), and 2 gave 35% fewer binary nodes on the bumpy
// 97,200-triangle mesh (61,173 against 94,053), with fast 1.07× and robust 1.11× faster in
// an interleaved minimum of 11 passes (docs/notes.md).
inline constexpr double bvh_visit_cost = 2;

// 56 bytes.
struct BvhNode {
  Aabb box;
  std::uint32_t index = 0;  // leaf: first entry in Bvh::prims; interior: the second child
  std::uint32_t count = 0;  // leaf: number of primitives (1 … bvh_leaf_size); interior: 0
};

// The same tree with four children a node: the collapse of the binary tree of least
// surface-area cost (each child a binary subtree, as a node or — up to quad_leaf_max
// primitives — one leaf of the subtree's range of prims; depth first), the children's
// boxes as floats rounded outwards, so each holds its double box, by coordinate, so that
// one vector test reads all four, in two cache lines. A ray's path meets half as many
// nodes as in the binary tree, each read at once; a walk over it culls a subset of what
// the binary walk culls, never more (the float boxes contain the double ones, and a
// merged leaf's box holds its binary leaves'), so the conservative test below keeps its
// guarantee on it.
struct alignas(64) Bvh4Node {
  float lo[3][4], hi[3][4];  // [axis][child]
  std::uint32_t child[4];    // interior: a Bvh4Node; leaf: its first entry in prims; empty: UINT32_MAX
  std::uint32_t count[4];    // leaf: its primitives; interior or empty: 0
};
static_assert(sizeof(Bvh4Node) == 128);

struct Bvh {
  std::vector<BvhNode> nodes;         // nodes[0] is the root (a mesh frees them: its walks read quads)
  std::vector<std::uint32_t> prims;   // primitive indices; each leaf is a range of them
  std::vector<Bvh4Node> quads;        // the same tree, four children a node; quads[0] is the root
  Aabb box{};                         // the root's box (exact: min/max of the primitives' boxes)
  bool boxes_in_slab_range = true;    // every box coordinate |x| ≤ slab_range (see below)
};

// Child j's box: its float bounds as doubles.
[[nodiscard]] inline Aabb child_box(const Bvh4Node& n, int j) {
  return {{n.lo[0][j], n.lo[1][j], n.lo[2][j]}, {n.hi[0][j], n.hi[1][j], n.hi[2][j]}};
}
// The bits of the children j that are not empty and for which `met(j)` holds: a node's
// children tested one by one (where no vector test serves).
template <class Met>
[[nodiscard]] unsigned children_met(const Bvh4Node& n, Met&& met) {
  unsigned bits = 0;
  for (int j = 0; j < 4; ++j)
    if (n.child[j] != UINT32_MAX && met(j)) bits |= 1u << j;
  return bits;
}

// The four-child nodes of a binary tree (build_bvh makes them; for a tree built otherwise).
[[nodiscard]] std::vector<Bvh4Node> quad_nodes(std::span<const BvhNode> nodes);

// Builds over the primitives' boxes (primitive k has boxes[k]); needs at least one box.
// The tree is built first as links (8 bytes a node) and the nodes with their boxes
// allocated after, of the exact size (a mesh of 10^6 triangles has about 1.03·10^6 nodes).
[[nodiscard]] Bvh build_bvh(const std::vector<Aabb>& boxes);
// The same tree, for a large mesh: `boxes` is freed once the tree is known and before
// the nodes are allocated, and `box_of(k)` gives primitive k's box again for the leaves
// (so the boxes and the nodes are never resident together).
[[nodiscard]] Bvh build_bvh(std::vector<Aabb>&& boxes, const std::function<Aabb(std::uint32_t)>& box_of);

// ---------------------------------------------------------------------------------
// The conservative slab test. Per axis with p1_i ≠ 0, computed t̂ = fl(fl(b − P0_i)·fl(1/p1_i))
// carries three roundings: t̂ = t·(1+δ1)(1+δ2)(1+δ3) with |δk| ≤ u = 2^-53, so
// t̂ = t(1+θ), |θ| ≤ γ3 = 3u/(1−3u) (Higham Lemma 3.1) — as long as nothing overflows or
// underflows. Then t lies between t̂/(1+γ3) and t̂/(1−γ3); both are within the factors
// c_dn = 1 − 6u and c_up = 1 + 6u (= 1 ± 2γ3 rounded, both exact doubles) with room for
// the rounding of the product itself: fl(x·c_dn) ≤ x(1−6u)(1+u) ≤ x/(1+γ3) for x ≥ 0 and
// fl(x·c_up) ≥ x(1+6u)(1−u) ≥ x/(1−γ3). For x < 0 the roles of c_dn and c_up swap.
// Ranges, so that the model holds:
//  - the subtraction: exact when the result is subnormal (Hauser 1996); it cannot
//    overflow when |b|, |P0_i| ≤ slab_range = 2^1021;
//  - the reciprocal: relative error u only when 1/p1_i is a finite normal double;
//    otherwise (|p1_i| < 2^-1022·… or > 2^1022) the axis is skipped, i.e. its slab is taken
//    as the whole line — a superset, so still conservative; the same for |P0_i| > slab_range;
//  - the product: underflow adds an absolute error ≤ 2^-1075 instead of δ3; with the two
//    relative errors on a result below 2^-1022 this is |t − t̂| < 2^-1072, covered by
//    subtracting (adding) slab_tiny = 2^-1072, exact there; elsewhere fl(a − slab_tiny) ≤ a;
//  - overflow gives ±inf: t̂ = +inf means |t| ≥ DBL_MAX/(1+γ3), so clamping to DBL_MAX
//    before widening keeps a lower bound; likewise −inf for an upper bound.
// Then lower(t̂) ≤ t ≤ upper(t̂) for every slab end, and the box passes when
// max(tmin, lower(tnear_i)) ≤ min(tmax, upper(tfar_i)): if exact arithmetic accepts, the
// left side is ≤ max(tmin, tnear_i) ≤ min(tmax, tfar_i) ≤ the right side.
inline constexpr double slab_range = 0x1p1021;
inline constexpr double slab_tiny = 0x1p-1072;
inline constexpr double slab_c_dn = 1 - 6 * fp::unit_roundoff;
inline constexpr double slab_c_up = 1 + 6 * fp::unit_roundoff;

[[nodiscard]] inline double slab_lower(double x) {
  x = std::min(x, std::numeric_limits<double>::max());
  return x * (x >= 0 ? slab_c_dn : slab_c_up) - slab_tiny;
}
[[nodiscard]] inline double slab_upper(double x) {
  x = std::max(x, -std::numeric_limits<double>::max());
  return x * (x >= 0 ? slab_c_up : slab_c_dn) + slab_tiny;
}

// Per-ray data of the conservative test.
struct SlabRay {
  enum Axis : std::uint8_t { zero, recip, skip };
  Vec3d origin, inv;
  Axis axis[3] = {skip, skip, skip};
  bool all_recip = false;  // every axis `recip` (slab4_conservative's short path when tmin ≥ 0)
};

[[nodiscard]] inline SlabRay slab_ray(const Ray& r, bool boxes_in_slab_range) {
  SlabRay s;
  s.origin = r.origin;
  for (int i = 0; i < 3; ++i) {
    if (r.dir[i] == 0) {  // ±0: the exact comparison lo ≤ P0 ≤ hi decides
      s.axis[i] = SlabRay::zero;
      continue;
    }
    s.inv[i] = 1 / r.dir[i];
    const bool inv_ok = std::isfinite(s.inv[i]) && std::abs(s.inv[i]) >= std::numeric_limits<double>::min();
    s.axis[i] = inv_ok && boxes_in_slab_range && std::abs(r.origin[i]) <= slab_range ? SlabRay::recip : SlabRay::skip;
  }
  s.all_recip = s.axis[0] == SlabRay::recip && s.axis[1] == SlabRay::recip && s.axis[2] == SlabRay::recip;
  return s;
}

// Whether the box may meet the ray within [tmin, tmax]; never false when it does exactly.
// `tnear` receives a lower bound of the exact entry (for near-first ordering).
[[nodiscard]] inline bool slab_conservative(const Aabb& b, const SlabRay& s, double tmin, double tmax,
                                            double& tnear) {
  double lo = tmin, hi = tmax;
  for (int i = 0; i < 3; ++i) {
    switch (s.axis[i]) {
      case SlabRay::zero:
        if (s.origin[i] < b.lo[i] || b.hi[i] < s.origin[i]) return false;
        break;
      case SlabRay::recip: {
        double t0 = (b.lo[i] - s.origin[i]) * s.inv[i], t1 = (b.hi[i] - s.origin[i]) * s.inv[i];
        if (s.inv[i] < 0) std::swap(t0, t1);
        lo = std::max(lo, slab_lower(t0));
        hi = std::min(hi, slab_upper(t1));
        break;
      }
      case SlabRay::skip: break;
    }
  }
  tnear = lo;
  return lo <= hi;
}

// ---------------------------------------------------------------------------------
// The conservative slab test for a ray known only within bounds (a world ray mapped into
// a transformed object's space: certified's bounded ray, exact's rational ray): each
// coordinate of the exact origin lies in [olo_i, ohi_i] and of the exact direction in
// [dlo_i, dhi_i] (doubles). For t ≥ 0, some ray of that family meets the slab
// lo_i ≤ x_i ≤ hi_i at t iff
//   olo_i + t·dlo_i ≤ hi_i   and   ohi_i + t·dhi_i ≥ lo_i,
// two linear conditions on t; the exact ray is one of the family, so the t's where it
// meets the box within [tmin, tmax] satisfy both on every axis. Each condition t·d ≤ a
// (t·d ≥ a) with a = fl(b − o) (whose sign is exact) is: for d = ±0 a sign test of a; else
// a bound t ≤ a/d or t ≥ a/d, computed as a·fl(1/d) and widened by slab_lower/upper as in
// the point test above, under the same range conditions (a condition outside them is
// dropped: a superset). For t ≤ 0 the same on the mirrored family (−d, t' = −t), in
// which [dlo, dhi] becomes [−dhi, −dlo]. An axis whose direction interval contains 0 culls
// only when the origin interval lies outside the slab, as it must.
struct IntervalSlabRay {
  Vec3d olo, ohi, dlo, dhi, inv_lo, inv_hi;  // inv_lo = 1/dlo, inv_hi = 1/dhi where usable
  SlabRay::Axis dir_lo[3] = {SlabRay::skip, SlabRay::skip, SlabRay::skip};
  SlabRay::Axis dir_hi[3] = {SlabRay::skip, SlabRay::skip, SlabRay::skip};
  bool org_lo[3] = {false, false, false}, org_hi[3] = {false, false, false};  // |o| ≤ slab_range
};

// From the enclosures (non-finite ends drop the conditions that use them).
[[nodiscard]] inline IntervalSlabRay interval_slab_ray(const Vec3d& olo, const Vec3d& ohi, const Vec3d& dlo,
                                                       const Vec3d& dhi, bool boxes_in_slab_range) {
  IntervalSlabRay s;
  s.olo = olo;
  s.ohi = ohi;
  s.dlo = dlo;
  s.dhi = dhi;
  auto kind = [&](double d, double& inv) {
    if (!std::isfinite(d)) return SlabRay::skip;
    if (d == 0) return SlabRay::zero;
    inv = 1 / d;
    const bool ok = std::isfinite(inv) && std::abs(inv) >= std::numeric_limits<double>::min();
    return ok && boxes_in_slab_range ? SlabRay::recip : SlabRay::skip;
  };
  for (int i = 0; i < 3; ++i) {
    s.dir_lo[i] = kind(dlo[i], s.inv_lo[i]);
    s.dir_hi[i] = kind(dhi[i], s.inv_hi[i]);
    s.org_lo[i] = std::abs(olo[i]) <= slab_range;  // false for ±inf and NaN
    s.org_hi[i] = std::abs(ohi[i]) <= slab_range;
  }
  return s;
}

namespace detail {
// The condition t·d ≤ a (le) or t·d ≥ a (!le) for t ≥ 0 narrows [lo, hi]; false: empty.
inline bool slab_condition(bool le, double a, double d, double inv, SlabRay::Axis kind, bool org_ok, double& lo,
                           double& hi) {
  if (!org_ok || kind == SlabRay::skip) return true;  // dropped: a superset
  if (kind == SlabRay::zero) return le ? !(a < 0) : !(a > 0);
  const double x = a * inv;
  if ((d > 0) == le) hi = std::min(hi, slab_upper(x));
  else lo = std::max(lo, slab_lower(x));
  return true;
}

// The family's meeting with the box for t in [t0, t1], t0 ≥ 0; `mirror`: the family
// (o, −d). On success [lo, hi] encloses every such t.
inline bool slab_interval_half(const Aabb& b, const IntervalSlabRay& s, bool mirror, double t0, double t1,
                               double& lo, double& hi) {
  lo = t0;
  hi = t1;
  for (int i = 0; i < 3; ++i) {
    // mirrored: [dlo, dhi] → [−dhi, −dlo], 1/(−d) = −(1/d) exactly
    const double dl = mirror ? -s.dhi[i] : s.dlo[i], dh = mirror ? -s.dlo[i] : s.dhi[i];
    const double il = mirror ? -s.inv_hi[i] : s.inv_lo[i], ih = mirror ? -s.inv_lo[i] : s.inv_hi[i];
    const SlabRay::Axis kl = mirror ? s.dir_hi[i] : s.dir_lo[i], kh = mirror ? s.dir_lo[i] : s.dir_hi[i];
    // olo + t·dl ≤ hi_box  ⟺  t·dl ≤ hi_box − olo;  ohi + t·dh ≥ lo_box  ⟺  t·dh ≥ lo_box − ohi
    if (!slab_condition(true, b.hi[i] - s.olo[i], dl, il, kl, s.org_lo[i], lo, hi)) return false;
    if (!slab_condition(false, b.lo[i] - s.ohi[i], dh, ih, kh, s.org_hi[i], lo, hi)) return false;
  }
  return lo <= hi;
}
}  // namespace detail

// Whether the box may meet the exact ray within [tmin, tmax] (tmin, tmax: bounds below
// and above the exact ones); never false when it does. `tnear`: a lower bound of the entry.
[[nodiscard]] inline bool slab_interval(const Aabb& b, const IntervalSlabRay& s, double tmin, double tmax,
                                        double& tnear) {
  bool pass = false;
  double lo, hi;
  if (tmin < 0 && detail::slab_interval_half(b, s, true, std::max(0.0, -tmax), -tmin, lo, hi)) {
    pass = true;
    tnear = -hi;  // hi bounds t' = −t from above
  }
  if (!(tmax < 0) && detail::slab_interval_half(b, s, false, std::max(0.0, tmin), tmax, lo, hi)) {
    if (!pass) tnear = lo;
    pass = true;
  }
  return pass;
}

// The plain slab test of the fast tier, generic in T (1/p1 = ±inf on a zero component;
// a NaN from 0·inf leaves the bound unchanged). No promise near the box's boundary.
template <class T>
[[nodiscard]] bool slab_plain(const Vec3<T>& lo_box, const Vec3<T>& hi_box, const Vec3<T>& origin,
                              const Vec3<T>& inv, T tmin, T tmax, T& tnear) {
  T lo = tmin, hi = tmax;
  for (int i = 0; i < 3; ++i) {
    T t0 = (lo_box[i] - origin[i]) * inv[i], t1 = (hi_box[i] - origin[i]) * inv[i];
    if (t1 < t0) std::swap(t0, t1);
    if (lo < t0) lo = t0;
    if (t1 < hi) hi = t1;
  }
  tnear = lo;
  return !(hi < lo);
}

// The plain test of four children (slab_plain's operations and comparisons, NaN
// included, on the float boxes taken as doubles): bit j says child j may be met, tn[j]
// its entry. Empty children never pass.
[[nodiscard]] unsigned slab4_plain(const Bvh4Node& n, const Vec3d& origin, const Vec3d& inv, double tmin, double tmax,
                                   double tn[4]);
// The conservative test of four children: slab_conservative's operations on each child's
// float box (which holds its double box), so never false for a child whose box the ray
// meets in exact arithmetic within [tmin, tmax]; tn[j] a lower bound of its entry.
// With every axis `recip` and tmin ≥ 0 (most rays) a shorter path gives the same bits and
// entries: the sign of each computed t̂ is the exact t's (fl(b − P0) and fl(1/p1_i) keep
// their signs), so a negative t̂ at an entry loses to tmin ≥ 0 whichever factor widens it,
// a negative normal t̂ at an exit rejects the box whichever factor widens it (the exact exit
// is negative too), and a subnormal t̂ is unchanged by either factor (x·(1 ± 6u) rounds
// back to x); both factors can then be fixed: c_dn at entries, c_up at exits.
[[nodiscard]] unsigned slab4_conservative(const Bvh4Node& n, const SlabRay& s, double tmin, double tmax, double tn[4]);

// Near-first traversal of four-child nodes (`quads`, root quads[0]). `test(node, tn)`
// returns the bits of the children that may be met and their entries in tn[4];
// `live(tnear)` whether a deferred child is still worth visiting; `leaf(first, count)`
// visits a leaf's range of prims and returns true to stop; `defer_leaf(first)` is told of
// a leaf put off (to prefetch what it reads). The met children are visited nearest first,
// the others deferred with their entries, a deferred node prefetched.
// `Scalar`: the entries' type (the fast tier's scalar; double for the others).
template <class Scalar = double, class Test, class Live, class Leaf, class DeferLeaf>
void traverse4_near_first(const Bvh4Node* quads, Scalar tmin, Test&& test, Live&& live, Leaf&& leaf,
                          DeferLeaf&& defer_leaf) {
  struct Entry {
    std::uint32_t child, count;
    Scalar tnear;
  };
  Entry stack[3 * 128 + 4];  // each node pushes at most three; the depth stays below 128
  int top = 0;
  Entry e{0, 0, tmin};  // the root
  for (;;) {
    if (e.count > 0) {
      if (leaf(e.child, e.count)) return;
    } else {
      const Bvh4Node& n = quads[e.child];
      Scalar tn[4];
      unsigned met = test(n, tn);
      if (met != 0 && (met & (met - 1)) == 0) {  // one child met (two nodes in three, on the bumpy mesh)
        const int j = __builtin_ctz(met);
        e = Entry{n.child[j], n.count[j], tn[j]};
        continue;
      }
      if (met != 0) {
        Entry hit[4];  // the met children, nearest first (insertion sort of at most four)
        int k = 0;
        for (; met != 0; met &= met - 1) {
          const int j = __builtin_ctz(met);
          const Entry x{n.child[j], n.count[j], tn[j]};
          int i = k++;
          for (; i > 0 && x.tnear < hit[i - 1].tnear; --i) hit[i] = hit[i - 1];
          hit[i] = x;
        }
        for (int i = k - 1; i > 0; --i) {
          stack[top++] = hit[i];
          if (hit[i].count > 0) defer_leaf(hit[i].child);
          else __builtin_prefetch(&quads[hit[i].child]);
        }
        e = hit[0];
        continue;
      }
    }
    for (;;) {  // the next deferred child still live
      if (top == 0) return;
      e = stack[--top];
      if (live(e.tnear)) break;
    }
  }
}

// Near-first traversal. `test(node, tnear)` says whether a node's box may be met (and
// its entry); `live(tnear)` whether a deferred node is still worth visiting (the caller
// shrinks its tmax as hits come in); `leaf(node)` visits a leaf and returns true to stop.
template <class Node, class Scalar, class Test, class Live, class Leaf>
void traverse_near_first(std::span<const Node> nodes, Test&& test, Live&& live, Leaf&& leaf) {
  struct Entry {
    std::uint32_t node;
    Scalar tnear;
  };
  Entry stack[128];
  int top = 0;
  Scalar tn{};
  if (nodes.empty() || !test(nodes[0], tn)) return;
  std::uint32_t cur = 0;
  for (;;) {
    const Node& n = nodes[cur];
    if (n.count > 0) {
      if (leaf(n)) return;
    } else {
      const std::uint32_t a = cur + 1, b = n.index;
      Scalar ta{}, tb{};
      const bool ha = test(nodes[a], ta), hb = test(nodes[b], tb);
      if (ha && hb) {
        const bool a_first = !(tb < ta);
        stack[top++] = a_first ? Entry{b, tb} : Entry{a, ta};
        cur = a_first ? a : b;
        continue;
      }
      if (ha || hb) {
        cur = ha ? a : b;
        continue;
      }
    }
    // pop the next deferred node that is still live
    for (;;) {
      if (top == 0) return;
      const Entry e = stack[--top];
      if (live(e.tnear)) {
        cur = e.node;
        break;
      }
    }
  }
}

}  // namespace raycert
