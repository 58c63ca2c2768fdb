// The BVH: its structure, and the conservative slab test against the exact box test in
// rationals.
#include <gtest/gtest.h>

#include <gmpxx.h>

#include <cmath>
#include <limits>
#include <set>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/accel/bvh.h"

namespace raycert {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Does the ray meet the closed box within [tmin, tmax]? Every double taken exactly.
bool exact_meets(const Aabb& b, const Ray& r) {
  mpq_class lo(r.tmin), hi;
  bool hi_inf = std::isinf(r.tmax);
  if (!hi_inf) hi = r.tmax;
  for (int i = 0; i < 3; ++i) {
    const mpq_class o(r.origin[i]), l(b.lo[i]), h(b.hi[i]);
    if (r.dir[i] == 0) {
      if (o < l || h < o) return false;
      continue;
    }
    const mpq_class d(r.dir[i]);
    mpq_class t0 = (l - o) / d, t1 = (h - o) / d;
    if (d < 0) swap(t0, t1);
    if (t0 > lo) lo = t0;
    if (hi_inf || t1 < hi) hi = t1;
    hi_inf = false;
  }
  return hi_inf || lo <= hi;
}

bool in_range(const Aabb& b) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(b.lo[i]) <= slab_range && std::abs(b.hi[i]) <= slab_range)) return false;
  return true;
}

bool conservative(const Aabb& b, const Ray& r) {
  double tn = 0;
  return slab_conservative(b, slab_ray(r, in_range(b)), r.tmin, r.tmax, tn);
}

bool plain(const Aabb& b, const Ray& r) {
  Vec3d inv;
  for (int i = 0; i < 3; ++i) inv[i] = 1 / r.dir[i];
  double tn = 0;
  return slab_plain(b.lo, b.hi, r.origin, inv, r.tmin, r.tmax, tn);
}

// A ray towards a corner, an edge point or a face point of the box (or grazing a face
// plane with a zero direction component), with the interval ending or starting at the
// target's t = 1 or one ulp away, the whole thing scaled by 2^e.
Ray boundary_ray(test::Rng& rng, const Aabb& b, double scale) {
  Vec3d target;
  for (int i = 0; i < 3; ++i) target[i] = rng.integer(0, 1) ? b.hi[i] : b.lo[i];
  const int kind = rng.integer(0, 3);
  if (kind >= 1) {  // slide along one axis (edge) or two (face)
    for (int k = 0; k < kind && k < 2; ++k) {
      const int i = rng.integer(0, 2);
      target[i] = b.lo[i] + (b.hi[i] - b.lo[i]) * (rng.integer(0, 16) / 16.0);
    }
  }
  Vec3d origin;
  for (int i = 0; i < 3; ++i) {
    const double w = b.hi[i] - b.lo[i];
    origin[i] = b.lo[i] + w * (rng.integer(-24, 40) / 16.0) + (rng.integer(0, 3) == 0 ? rng.uniform(-w, w) : 0);
  }
  Vec3d dir = target - origin;
  if (kind == 3) {  // grazing: the origin in a face plane, that component of p1 zero
    const int i = rng.integer(0, 2);
    origin[i] = target[i];
    dir[i] = rng.integer(0, 1) ? 0.0 : -0.0;
  }
  if (dir.x == 0 && dir.y == 0 && dir.z == 0) dir.x = scale;
  Ray r{origin, dir, 0, inf};
  const double one_minus = 1 - 0x1p-53, one_plus = 1 + 0x1p-52;
  switch (rng.integer(0, 5)) {
    case 0: r.tmax = 1; break;
    case 1: r.tmax = one_minus; break;
    case 2: r.tmin = 1; break;
    case 3: r.tmin = one_plus; break;
    case 4: r.tmin = -2; r.tmax = one_minus; break;
    default: break;
  }
  return r;
}

TEST(Bvh, ConservativeSlabNeverRejectsWhatExactAccepts) {
  test::Rng rng(811);
  long accepted = 0, plain_wrong = 0;
  for (long n = 0; n < 200000; ++n) {
    // boxes at scales 2^[-40, 40], dyadic corners, sometimes flat in one axis
    const double s = std::ldexp(1.0, rng.integer(-40, 40));
    Aabb b;
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = s * rng.integer(-64, 64) / 8;
      b.hi[i] = rng.integer(0, 9) == 0 ? b.lo[i] : b.lo[i] + s * rng.integer(1, 64) / 8;
    }
    const Ray r = boundary_ray(rng, b, s);
    const bool ex = exact_meets(b, r);
    if (ex) {
      ++accepted;
      ASSERT_TRUE(conservative(b, r)) << test::describe(r);
      if (!plain(b, r)) ++plain_wrong;
    }
  }
  RecordProperty("plain_slab_wrong_rejections", std::to_string(plain_wrong));
  // the rays are hard: the plain slab test rejects some that the box meets
  EXPECT_GT(plain_wrong, 100);
  EXPECT_GT(accepted, 50000);
}

// The four-child node's tests on the same hard rays: each child's bit is the scalar test's
// answer on that child's float box (dyadic boxes with few bits: the float box is the
// double box), so the vector code never rejects what exact arithmetic accepts; the plain
// one decides as slab_plain does, entry included.
TEST(Bvh, FourChildTestsAreTheScalarTestsOnEachChild) {
  test::Rng rng(812);
  long accepted = 0, short_path = 0, general_path = 0;  // slab4_conservative's two paths
  for (long n = 0; n < 50000; ++n) {
    const double s = std::ldexp(1.0, rng.integer(-40, 40));
    Aabb boxes[4];
    Bvh4Node node{};
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 3; ++i) {
        boxes[j].lo[i] = s * rng.integer(-64, 64) / 8;
        boxes[j].hi[i] = rng.integer(0, 9) == 0 ? boxes[j].lo[i] : boxes[j].lo[i] + s * rng.integer(1, 64) / 8;
        node.lo[i][j] = float(boxes[j].lo[i]);
        node.hi[i][j] = float(boxes[j].hi[i]);
        ASSERT_EQ(double(node.lo[i][j]), boxes[j].lo[i]);
        ASSERT_EQ(double(node.hi[i][j]), boxes[j].hi[i]);
      }
      node.child[j] = std::uint32_t(j);
      node.count[j] = 1;
    }
    const int empty = rng.integer(0, 7);  // sometimes an empty slot, which never passes
    if (empty < 4) node.child[empty] = UINT32_MAX;
    const Ray r = boundary_ray(rng, boxes[rng.integer(0, 3)], s);
    const SlabRay sr = slab_ray(r, true);
    ++(sr.all_recip && r.tmin >= 0 ? short_path : general_path);
    Vec3d inv;
    for (int i = 0; i < 3; ++i) inv[i] = 1 / r.dir[i];
    double tc[4], tp[4];
    const unsigned mc = slab4_conservative(node, sr, r.tmin, r.tmax, tc);
    const unsigned mp = slab4_plain(node, r.origin, inv, r.tmin, r.tmax, tp);
    for (int j = 0; j < 4; ++j) {
      if (j == empty) {
        EXPECT_FALSE(mc >> j & 1);
        EXPECT_FALSE(mp >> j & 1);
        continue;
      }
      double t1 = 0, t2 = 0;
      const bool c = slab_conservative(boxes[j], sr, r.tmin, r.tmax, t1);
      const bool p = slab_plain(boxes[j].lo, boxes[j].hi, r.origin, inv, r.tmin, r.tmax, t2);
      ASSERT_EQ(bool(mc >> j & 1), c) << test::describe(r);
      ASSERT_EQ(bool(mp >> j & 1), p) << test::describe(r);
      if (c) EXPECT_EQ(tc[j], t1);
      if (p) EXPECT_EQ(tp[j], t2);
      if (exact_meets(boxes[j], r)) {
        ++accepted;
        ASSERT_TRUE(mc >> j & 1) << test::describe(r);
      }
    }
  }
  EXPECT_GT(accepted, 20000);
  EXPECT_GT(short_path, 15000);
  EXPECT_GT(general_path, 10000);
}

// The BVH over a mesh's triangle boxes with its binary nodes (a mesh frees its own once
// the four-child nodes are made): the same build, so the same tree.
Bvh tree_of(const Mesh& m) {
  std::vector<Aabb> boxes;
  for (std::size_t k = 0; k < m.triangle_count(); ++k) boxes.push_back(bounds(m.corner(k, 0), m.corner(k, 1), m.corner(k, 2)));
  Bvh b = build_bvh(boxes);
  EXPECT_EQ(b.prims, m.bvh.prims);
  return b;
}

// The four-child nodes hold the binary tree: every primitive once, each child's float box
// holding its double box.
TEST(Bvh, FourChildNodesHoldTheBinaryTree) {
  const Mesh m = sets::bumpy_mesh(6);
  const Bvh& b = m.bvh;
  ASSERT_FALSE(b.quads.empty());
  std::vector<int> seen(b.prims.size(), 0);
  std::vector<std::uint32_t> todo{0};
  long nodes = 0;
  while (!todo.empty()) {
    const Bvh4Node& q = b.quads[todo.back()];
    todo.pop_back();
    ++nodes;
    for (int j = 0; j < 4; ++j) {
      if (q.child[j] == UINT32_MAX) continue;
      if (q.count[j] == 0) {
        todo.push_back(q.child[j]);
        continue;
      }
      for (std::uint32_t k = q.child[j]; k < q.child[j] + q.count[j]; ++k) {
        ++seen[k];
        const std::uint32_t p = b.prims[k];
        for (int c = 0; c < 3; ++c)
          for (int i = 0; i < 3; ++i) {
            EXPECT_LE(double(q.lo[i][j]), m.corner(p, c)[i]);
            EXPECT_GE(double(q.hi[i][j]), m.corner(p, c)[i]);
          }
      }
    }
  }
  EXPECT_EQ(nodes, long(b.quads.size()));
  for (int x : seen) EXPECT_EQ(x, 1);
}

// The four-child nodes are the collapse of least surface-area cost: on the bumpy mesh
// (whose binary tree has many nodes with two leaves) no node's children are worse placed
// than in the collapse that splits the child of largest area until there are four (the
// collapse before this one). Costs as the collapse counts them: bvh_visit_cost·area for a
// node, count·area for a leaf, over every child of every node; both on the float boxes.
double half_area_of(const Vec3d& lo, const Vec3d& hi) {
  const Vec3d e = hi - lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}
float below(double x) {
  float f = float(x);
  return double(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float above(double x) { return -below(-x); }

TEST(Bvh, FourChildNodesAreTheCollapseOfLeastCost) {
  const Mesh m = sets::bumpy_mesh(12);
  const Bvh b = tree_of(m);
  double ours = 0;
  long leaf_prims = 0;
  for (const Bvh4Node& q : b.quads)
    for (int j = 0; j < 4; ++j) {
      if (q.child[j] == UINT32_MAX) continue;
      const double a = half_area_of({q.lo[0][j], q.lo[1][j], q.lo[2][j]}, {q.hi[0][j], q.hi[1][j], q.hi[2][j]});
      ours += q.count[j] > 0 ? a * q.count[j] : a * bvh_visit_cost;
      EXPECT_LE(q.count[j], quad_leaf_max);
      leaf_prims += q.count[j];
    }
  EXPECT_EQ(leaf_prims, long(b.prims.size()));
  // the greedy collapse, from the binary nodes
  const auto& nodes = b.nodes;
  auto area = [&](std::uint32_t k) {
    const Aabb& x = nodes[k].box;
    return half_area_of({below(x.lo.x), below(x.lo.y), below(x.lo.z)}, {above(x.hi.x), above(x.hi.y), above(x.hi.z)});
  };
  double greedy = 0;
  long greedy_nodes = 0;
  std::vector<std::uint32_t> todo{0};
  while (!todo.empty()) {
    const std::uint32_t k = todo.back();
    todo.pop_back();
    ++greedy_nodes;
    std::vector<std::uint32_t> kids{k + 1, nodes[k].index};
    while (kids.size() < 4) {
      int best = -1;
      for (int j = 0; j < int(kids.size()); ++j)
        if (nodes[kids[j]].count == 0 && (best < 0 || area(kids[j]) > area(kids[best]))) best = j;
      if (best < 0) break;
      const std::uint32_t c = kids[best];
      kids[best] = c + 1;
      kids.push_back(nodes[c].index);
    }
    for (std::uint32_t c : kids) {
      if (nodes[c].count > 0) {
        greedy += area(c) * nodes[c].count;
      } else {
        greedy += area(c) * bvh_visit_cost;
        todo.push_back(c);
      }
    }
  }
  RecordProperty("cost_over_greedy", std::to_string(ours / greedy));
  EXPECT_LE(ours, greedy * (1 + 1e-6));  // float boxes perturb the areas the collapse weighed
  EXPECT_LT(ours, 0.99 * greedy);        // and here it is strictly better
  EXPECT_LT(long(b.quads.size()), greedy_nodes);
}

TEST(Bvh, ConservativeSlabCullsWhatIsClearlyMissed) {
  // generic rays against boxes: the widening (a few ulps) almost never keeps a box the
  // ray misses exactly
  test::Rng rng(814);
  long rejected = 0, kept = 0;
  for (long n = 0; n < 100000; ++n) {
    Aabb b;
    for (int i = 0; i < 3; ++i) {
      const double a = rng.uniform(-1, 1), c = rng.uniform(-1, 1);
      b.lo[i] = std::min(a, c);
      b.hi[i] = std::max(a, c);
    }
    const Ray r{rng.in_box(-3, 3), rng.direction(), rng.uniform(-1, 1), rng.uniform(1, 4)};
    const bool ex = exact_meets(b, r), co = conservative(b, r);
    ASSERT_TRUE(co || !ex);
    if (!ex) ++rejected;
    if (!ex && co) ++kept;
  }
  EXPECT_GT(rejected, 20000);
  EXPECT_LT(kept, 10);
}

TEST(Bvh, ConservativeSlabAtTheEndsOfTheRange) {
  // subnormal and huge components, infinite products, underflowing ones, flat boxes,
  // origins beyond slab_range: never a wrong rejection
  test::Rng rng(812);
  const double tiny[] = {0x1p-1074, 0x1p-1060, 0x1p-1022, 0x1.8p-1023, 0x1p-600};
  const double huge[] = {0x1p1023, 0x1.fffffffffffffp1023, 0x1p1021, 0x1p600};
  auto pick = [&](int which) {
    switch (which) {
      case 0: return tiny[rng.integer(0, 4)] * (rng.integer(0, 1) ? 1 : -1);
      case 1: return huge[rng.integer(0, 3)] * (rng.integer(0, 1) ? 1 : -1);
      case 2: return double(rng.integer(-3, 3));
      default: return rng.uniform(-1, 1);
    }
  };
  long accepted = 0;
  for (long n = 0; n < 100000; ++n) {
    Aabb b;
    for (int i = 0; i < 3; ++i) {
      const double a = pick(rng.integer(0, 3)), c = pick(rng.integer(0, 3));
      b.lo[i] = std::min(a, c);
      b.hi[i] = std::max(a, c);
    }
    Ray r{{pick(rng.integer(0, 3)), pick(rng.integer(0, 3)), pick(rng.integer(0, 3))},
          {pick(rng.integer(0, 3)), pick(rng.integer(0, 3)), pick(rng.integer(0, 3))}};
    if (r.dir.x == 0 && r.dir.y == 0 && r.dir.z == 0) continue;
    if (rng.integer(0, 1)) r.tmin = pick(rng.integer(0, 3));
    if (rng.integer(0, 1)) r.tmax = std::max(r.tmin, pick(rng.integer(0, 3)));
    if (exact_meets(b, r)) {
      ++accepted;
      ASSERT_TRUE(conservative(b, r)) << test::describe(r) << std::hexfloat << " box " << b.lo.x << " " << b.lo.y
                                      << " " << b.lo.z << " / " << b.hi.x << " " << b.hi.y << " " << b.hi.z;
    }
  }
  EXPECT_GT(accepted, 3000);
}

TEST(Bvh, LeavesHoldEveryPrimitiveOnceInBoxesThatContainIt) {
  const Mesh m = sets::random_mesh(813, 5000);
  const Bvh bvh = tree_of(m);
  std::multiset<std::uint32_t> seen;
  // walk the tree: each child's box lies in its parent's, each leaf's triangles in its box
  std::vector<std::pair<std::uint32_t, Aabb>> todo{{0, bvh.nodes[0].box}};
  long leaves = 0;
  while (!todo.empty()) {
    auto [i, parent] = todo.back();
    todo.pop_back();
    const BvhNode& n = bvh.nodes[i];
    for (int a = 0; a < 3; ++a) {
      ASSERT_LE(parent.lo[a], n.box.lo[a]);
      ASSERT_LE(n.box.hi[a], parent.hi[a]);
    }
    if (n.count == 0) {
      ASSERT_GT(n.index, i + 1);
      todo.push_back({i + 1, n.box});
      todo.push_back({n.index, n.box});
      continue;
    }
    ++leaves;
    ASSERT_LE(n.count, bvh_leaf_size);
    for (std::uint32_t k = n.index; k < n.index + n.count; ++k) {
      const std::uint32_t p = bvh.prims[k];
      seen.insert(p);
      const Aabb tb = bounds(m.corner(p, 0), m.corner(p, 1), m.corner(p, 2));
      for (int a = 0; a < 3; ++a) {
        ASSERT_LE(n.box.lo[a], tb.lo[a]);
        ASSERT_LE(tb.hi[a], n.box.hi[a]);
      }
    }
  }
  ASSERT_EQ(seen.size(), m.triangle_count());
  for (std::uint32_t p = 0; p < m.triangle_count(); ++p) EXPECT_EQ(seen.count(p), 1u) << p;
  EXPECT_EQ(long(bvh.nodes.size()), 2 * leaves - 1);
}

TEST(Bvh, ManyEqualCentroidsStillGiveSmallLeaves) {
  // 1000 boxes with the same centroid: the median split keeps leaves ≤ 4
  std::vector<Aabb> boxes;
  for (int k = 0; k < 1000; ++k) boxes.push_back({{-1.0 - k, -1, -1}, {1.0 + k, 1, 1}});
  const Bvh bvh = build_bvh(boxes);
  for (const BvhNode& n : bvh.nodes) EXPECT_LE(n.count, bvh_leaf_size);
  EXPECT_EQ(bvh.prims.size(), boxes.size());
}

}  // namespace
}  // namespace raycert
