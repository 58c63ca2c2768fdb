#include "raycert/accel/bvh.h"

#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#ifdef __AVX2__
#include <immintrin.h>
#endif
#include <functional>

namespace raycert {
namespace {

constexpr int bins = 12;
// Below this depth the binned SAH chooses; from it on, the object median does, so the
// depth stays below 64 + log2(2^32) and traversal's fixed stack of 128 suffices.
constexpr int sah_depth_limit = 64;

Aabb empty_box() {
  const double inf = std::numeric_limits<double>::infinity();
  return {{inf, inf, inf}, {-inf, -inf, -inf}};
}

void grow(Aabb& a, const Aabb& b) {
  for (int i = 0; i < 3; ++i) {
    a.lo[i] = std::min(a.lo[i], b.lo[i]);
    a.hi[i] = std::max(a.hi[i], b.hi[i]);
  }
}

void grow(Aabb& a, const Vec3d& p) {
  for (int i = 0; i < 3; ++i) {
    a.lo[i] = std::min(a.lo[i], p[i]);
    a.hi[i] = std::max(a.hi[i], p[i]);
  }
}

double half_area(const Aabb& a) {  // a heuristic: rounding does not matter
  const Vec3d e = a.hi - a.lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

Vec3d centroid(const Aabb& a) { return 0.5 * a.lo + 0.5 * a.hi; }  // halves first: no overflow

struct Task {
  std::uint32_t begin, end;
  std::uint32_t parent;  // the interior node whose second child this is, or UINT32_MAX
  int depth;
};

// Splits prims[begin, end) and returns the middle, or `begin` to make a leaf.
std::uint32_t split(std::vector<std::uint32_t>& prims, const std::vector<Aabb>& boxes, const Task& t,
                    const Aabb& box) {
  const std::uint32_t n = t.end - t.begin;
  Aabb cb = empty_box();
  for (std::uint32_t k = t.begin; k < t.end; ++k) grow(cb, centroid(boxes[prims[k]]));
  const Vec3d ext = cb.hi - cb.lo;
  const int axis = largest_axis(ext);
  auto median = [&] {
    const std::uint32_t mid = t.begin + n / 2;
    std::nth_element(prims.begin() + t.begin, prims.begin() + mid, prims.begin() + t.end,
                     [&](std::uint32_t a, std::uint32_t b) { return centroid(boxes[a])[axis] < centroid(boxes[b])[axis]; });
    return mid;
  };
  if (!(ext[axis] > 0)) return n <= bvh_leaf_size ? t.begin : median();  // all centroids coincide
  if (t.depth >= sah_depth_limit) return n <= bvh_leaf_size ? t.begin : median();
  // binned SAH on the largest centroid axis
  auto bin_of = [&](std::uint32_t p) {
    const int b = int(bins * ((centroid(boxes[p])[axis] - cb.lo[axis]) / ext[axis]));
    return std::clamp(b, 0, bins - 1);
  };
  std::array<Aabb, bins> bb;
  std::array<std::uint32_t, bins> count{};
  bb.fill(empty_box());
  for (std::uint32_t k = t.begin; k < t.end; ++k) {
    const int b = bin_of(prims[k]);
    ++count[std::size_t(b)];
    grow(bb[std::size_t(b)], boxes[prims[k]]);
  }
  // cost of splitting after bin s: bvh_visit_cost + (A_L·n_L + A_R·n_R)/A, against n for a leaf
  std::array<double, bins - 1> left_cost{};
  Aabb acc = empty_box();
  std::uint32_t nl = 0;
  for (int s = 0; s < bins - 1; ++s) {
    grow(acc, bb[std::size_t(s)]);
    nl += count[std::size_t(s)];
    left_cost[std::size_t(s)] = nl ? half_area(acc) * nl : 0;
  }
  acc = empty_box();
  std::uint32_t nr = 0;
  double best = std::numeric_limits<double>::infinity();
  int best_s = -1;
  for (int s = bins - 2; s >= 0; --s) {
    grow(acc, bb[std::size_t(s) + 1]);
    nr += count[std::size_t(s) + 1];
    if (nr == 0 || nr == n) continue;
    const double c = left_cost[std::size_t(s)] + half_area(acc) * nr;
    if (c < best) {
      best = c;
      best_s = s;
    }
  }
  const double area = half_area(box);
  const double split_cost = area > 0 ? bvh_visit_cost + best / area : double(n);
  if (n <= bvh_leaf_size && !(split_cost < double(n))) return t.begin;
  if (best_s < 0) return median();
  const auto mid = std::partition(prims.begin() + t.begin, prims.begin() + t.end,
                                  [&](std::uint32_t p) { return bin_of(p) <= best_s; });
  return std::uint32_t(mid - prims.begin());
}

}  // namespace

namespace {

// The tree without its boxes: each node's (index, count) as in BvhNode, depth first.
struct Link {
  std::uint32_t index = 0, count = 0;
};

void build_links(const std::vector<Aabb>& boxes, Bvh& bvh, std::vector<Link>& links) {
  assert(!boxes.empty());
  bvh.prims.resize(boxes.size());
  for (std::uint32_t k = 0; k < bvh.prims.size(); ++k) bvh.prims[k] = k;
  for (const Aabb& b : boxes)
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(b.lo[i]) <= slab_range && std::abs(b.hi[i]) <= slab_range)) bvh.boxes_in_slab_range = false;
  // at most 2n − 1 nodes, filled in place (pages of the reserve never written are never resident)
  links.reserve(2 * boxes.size() - 1);
  // depth first with an explicit stack: the first child is popped right after its parent
  std::vector<Task> todo{{0, std::uint32_t(boxes.size()), UINT32_MAX, 0}};
  while (!todo.empty()) {
    const Task t = todo.back();
    todo.pop_back();
    const auto self = std::uint32_t(links.size());
    if (t.parent != UINT32_MAX) links[t.parent].index = self;
    Aabb box = empty_box();
    for (std::uint32_t k = t.begin; k < t.end; ++k) grow(box, boxes[bvh.prims[k]]);
    const std::uint32_t mid = split(bvh.prims, boxes, t, box);
    if (mid == t.begin) {
      links.push_back({t.begin, t.end - t.begin});
      continue;
    }
    links.push_back({0, 0});
    todo.push_back({mid, t.end, self, t.depth + 1});  // second child, patched when popped
    todo.push_back({t.begin, mid, UINT32_MAX, t.depth + 1});
  }
}

// The nodes from the links, with their exact boxes: a leaf's from its primitives', an
// interior node's from its children's (both follow it in depth-first order, so a
// backward pass sees them first). The same boxes as grown during the build (min and max
// are exact and do not depend on the order).
template <class BoxOf>
void add_boxes(const std::vector<Link>& links, Bvh& bvh, BoxOf&& box_of) {
  bvh.nodes.resize(links.size());
  for (std::size_t i = links.size(); i-- > 0;) {
    BvhNode& n = bvh.nodes[i];
    n.index = links[i].index;
    n.count = links[i].count;
    n.box = empty_box();
    if (n.count > 0) {
      for (std::uint32_t k = n.index; k < n.index + n.count; ++k) grow(n.box, box_of(bvh.prims[k]));
    } else {
      grow(n.box, bvh.nodes[i + 1].box);
      grow(n.box, bvh.nodes[n.index].box);
    }
  }
}

}  // namespace

Bvh build_bvh(const std::vector<Aabb>& boxes) {
  Bvh bvh;
  std::vector<Link> links;
  build_links(boxes, bvh, links);
  add_boxes(links, bvh, [&](std::uint32_t p) -> const Aabb& { return boxes[p]; });
  bvh.quads = quad_nodes(bvh.nodes);
  bvh.box = bvh.nodes[0].box;
  return bvh;
}

Bvh build_bvh(std::vector<Aabb>&& boxes, const std::function<Aabb(std::uint32_t)>& box_of) {
  Bvh bvh;
  std::vector<Link> links;
  build_links(boxes, bvh, links);
  std::vector<Aabb>().swap(boxes);  // freed before the nodes are allocated
  add_boxes(links, bvh, box_of);
  bvh.quads = quad_nodes(bvh.nodes);
  bvh.box = bvh.nodes[0].box;
  return bvh;
}

namespace {
// x's box ends as floats rounded outwards (beyond the floats: the infinities)
float float_below(double x) {
  if (!(x >= -double(std::numeric_limits<float>::max()))) return -INFINITY;
  if (x > double(std::numeric_limits<float>::max())) return std::numeric_limits<float>::max();
  float f = float(x);
  if (double(f) > x) f = std::nextafter(f, -INFINITY);
  return f;
}
float float_above(double x) { return -float_below(-x); }
}  // namespace

std::vector<Bvh4Node> quad_nodes(std::span<const BvhNode> nodes) {
  std::vector<Bvh4Node> out;
  if (nodes.empty()) return out;
  const auto nn = std::uint32_t(nodes.size());
  auto half_area = [&](std::uint32_t b) {
    const Vec3d e = nodes[b].box.hi - nodes[b].box.lo;
    return e.x * e.y + e.y * e.z + e.z * e.x;
  };
  // The collapse of least cost (surface area heuristic, costs in triangle tests as in the
  // build): for a binary node b and w = 1 … 4, the least cost of b's subtree as at most w
  // children of a four-child node — b itself as one child (a leaf of all its primitives,
  // if at most quad_leaf_max, or a node), or a split: its first child's subtree as at most
  // k children and its second's as at most w − k. A node costs bvh_visit_cost·area(b) plus its
  // best split into at most 4, a leaf area(b)·count. Solved in one post-order pass (depth
  // below 128) that keeps only each node's choices, 2 bytes, so that it adds little to
  // the peak of the build: the costs live on the recursion's frames.
  struct Sub {
    float cost[3];       // [w − 1], w = 1 … 3 (a parent gives a child at most 3)
    std::uint32_t count; // primitives, saturated at quad_leaf_max + 1
  };
  // bits 0–5: the first child's share k of the best split into w = 2, 3, 4 (2 bits each);
  // bits 6–7: b as one child is the best for at most w = 2, 3; bit 8: b as one child is a leaf
  std::vector<std::uint16_t> choice(nn);
  auto k_of = [&](std::uint32_t b, int w) { return (choice[b] >> (2 * (w - 2))) & 3; };
  auto self_of = [&](std::uint32_t b, int w) { return w == 1 || ((choice[b] >> (4 + w)) & 1) != 0; };
  auto is_leaf = [&](std::uint32_t b) { return ((choice[b] >> 8) & 1) != 0; };
  auto solve = [&](auto&& self, std::uint32_t b) -> Sub {
    const auto a = float(half_area(b));
    if (nodes[b].count > 0) {
      choice[b] = 3 << 6 | 1 << 8;
      const float c = a * float(nodes[b].count);
      return {{c, c, c}, std::min(nodes[b].count, quad_leaf_max + 1)};
    }
    const Sub l = self(self, b + 1), r = self(self, nodes[b].index);
    std::uint16_t ch = 0;
    float split[5];
    for (int w = 2; w <= 4; ++w) {  // non-increasing in w, as the children's costs are
      split[w] = std::numeric_limits<float>::infinity();
      int best_k = 1;
      for (int k = std::max(1, w - 3); k <= std::min(3, w - 1); ++k)
        if (const float c = l.cost[k - 1] + r.cost[w - k - 1]; c < split[w]) {
          split[w] = c;
          best_k = k;
        }
      ch = std::uint16_t(ch | best_k << (2 * (w - 2)));
    }
    Sub x{{}, std::min(l.count + r.count, quad_leaf_max + 1)};
    const float as_node = a * float(bvh_visit_cost) + split[4];
    const bool leaf = x.count <= quad_leaf_max && a * float(x.count) <= as_node;
    x.cost[0] = leaf ? a * float(x.count) : as_node;
    for (int w = 2; w <= 3; ++w) {
      const bool one = x.cost[0] <= split[w];
      if (one) ch = std::uint16_t(ch | 1 << (4 + w));
      x.cost[w - 1] = one ? x.cost[0] : split[w];
    }
    choice[b] = std::uint16_t(ch | (leaf ? 1 << 8 : 0));
    return x;
  };
  (void)solve(solve, 0);
  // The children of a node for interior b: its best split into at most w, each part
  // either one child or split further.
  auto split_into = [&](auto&& self, std::uint32_t b, int w, std::uint32_t* kids, int& n) -> void {
    const int k = k_of(b, w);
    for (const auto& [c, wc] : {std::pair{b + 1, k}, std::pair{nodes[b].index, w - k}}) {
      if (nodes[c].count > 0 || self_of(c, wc)) kids[n++] = c;
      else self(self, c, wc, kids, n);
    }
  };
  // A subtree's range of prims as a leaf: from its first leaf to its last (depth first).
  auto range = [&](std::uint32_t b, std::uint32_t& first, std::uint32_t& count) {
    std::uint32_t f = b, l = b;
    while (nodes[f].count == 0) f = f + 1;
    while (nodes[l].count == 0) l = nodes[l].index;
    first = nodes[f].index;
    count = nodes[l].index + nodes[l].count - first;
  };
  auto put = [&](Bvh4Node& q, int j, std::uint32_t b) {
    for (int i = 0; i < 3; ++i) {
      q.lo[i][j] = float_below(nodes[b].box.lo[i]);
      q.hi[i][j] = float_above(nodes[b].box.hi[i]);
    }
  };
  auto empty = [](Bvh4Node& q, int j) {
    for (int i = 0; i < 3; ++i) {
      q.lo[i][j] = INFINITY;
      q.hi[i][j] = -INFINITY;
    }
    q.child[j] = UINT32_MAX;
    q.count[j] = 0;
  };
  // the exact count first: the vector is kept as long as the mesh
  auto count = [&](auto&& self, std::uint32_t b) -> std::size_t {
    std::uint32_t kids[4];
    int n = 0;
    split_into(split_into, b, 4, kids, n);
    std::size_t c = 1;
    for (int j = 0; j < n; ++j)
      if (!is_leaf(kids[j])) c += self(self, kids[j]);
    return c;
  };
  out.reserve(is_leaf(0) ? 1 : count(count, 0));
  out.emplace_back();
  if (is_leaf(0)) {  // the whole tree is one leaf: one node holding it
    put(out[0], 0, 0);
    range(0, out[0].child[0], out[0].count[0]);
    for (int j = 1; j < 4; ++j) empty(out[0], j);
    return out;
  }
  // depth first with an explicit stack: (binary interior node, the quad node made for it)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> todo{{0, 0}};
  while (!todo.empty()) {
    const auto [b, qi] = todo.back();
    todo.pop_back();
    std::uint32_t kids[4];
    int n = 0;
    split_into(split_into, b, 4, kids, n);
    std::pair<std::uint32_t, std::uint32_t> later[4];
    int nl = 0;
    for (int j = 0; j < 4; ++j) {
      if (j >= n) {
        empty(out[qi], j);
        continue;
      }
      put(out[qi], j, kids[j]);
      if (is_leaf(kids[j])) {
        range(kids[j], out[qi].child[j], out[qi].count[j]);
      } else {
        out[qi].child[j] = std::uint32_t(out.size());
        out[qi].count[j] = 0;
        later[nl++] = {kids[j], std::uint32_t(out.size())};
        out.emplace_back();
      }
    }
    // the first interior child is walked next (depth first: it follows its parent soon)
    for (int i = nl - 1; i >= 0; --i) todo.push_back(later[i]);
  }
  return out;
}

unsigned slab4_plain(const Bvh4Node& n, const Vec3d& o, const Vec3d& inv, double tmin, double tmax, double tn[4]) {
#ifdef __AVX2__
  __m256d lo = _mm256_set1_pd(tmin), hi = _mm256_set1_pd(tmax);
  for (int i = 0; i < 3; ++i) {
    const __m256d oi = _mm256_set1_pd(o[i]), vi = _mm256_set1_pd(inv[i]);
    const __m256d t0 = _mm256_mul_pd(_mm256_sub_pd(_mm256_cvtps_pd(_mm_load_ps(n.lo[i])), oi), vi);
    const __m256d t1 = _mm256_mul_pd(_mm256_sub_pd(_mm256_cvtps_pd(_mm_load_ps(n.hi[i])), oi), vi);
    // slab_plain: if (t1 < t0) swap; if (lo < t0) lo = t0; if (t1 < hi) hi = t1 — min_pd(a, b)
    // is a < b ? a : b and max_pd(a, b) is a > b ? a : b, NaN giving b, as the branches do
    const __m256d near = _mm256_min_pd(t1, t0), far = _mm256_max_pd(t0, t1);
    lo = _mm256_max_pd(near, lo);
    hi = _mm256_min_pd(far, hi);
  }
  _mm256_storeu_pd(tn, lo);
  unsigned met = unsigned(_mm256_movemask_pd(_mm256_cmp_pd(hi, lo, _CMP_NLT_UQ)));
  // empty slots: their box (+inf, −inf) can pass where a direction component is 0 (NaN ends)
  for (int j = 0; j < 4; ++j)
    if (n.child[j] == UINT32_MAX) met &= ~(1u << j);
  return met;
#else
  return children_met(n, [&](int j) {
    const Aabb b = child_box(n, j);
    return slab_plain(b.lo, b.hi, o, inv, tmin, tmax, tn[j]);
  });
#endif
}


unsigned slab4_conservative(const Bvh4Node& n, const SlabRay& s, double tmin, double tmax, double tn[4]) {
#ifdef __AVX2__
  unsigned met = children_met(n, [](int) { return true; });
  __m256d lo = _mm256_set1_pd(tmin), hi = _mm256_set1_pd(tmax);
  const __m256d dmax = _mm256_set1_pd(std::numeric_limits<double>::max()), zero = _mm256_setzero_pd();
  const __m256d c_dn = _mm256_set1_pd(slab_c_dn), c_up = _mm256_set1_pd(slab_c_up), tiny = _mm256_set1_pd(slab_tiny);
  if (s.all_recip && tmin >= 0) {  // the short path (bvh.h): no zero or skipped axis, no sign-dependent factor
    const __m256d mdmax = _mm256_sub_pd(zero, dmax);
    for (int i = 0; i < 3; ++i) {
      const bool neg = s.inv[i] < 0;
      const __m256d bn = _mm256_cvtps_pd(_mm_load_ps(neg ? n.hi[i] : n.lo[i]));
      const __m256d bf = _mm256_cvtps_pd(_mm_load_ps(neg ? n.lo[i] : n.hi[i]));
      const __m256d oi = _mm256_set1_pd(s.origin[i]), vi = _mm256_set1_pd(s.inv[i]);
      const __m256d t0 = _mm256_min_pd(_mm256_mul_pd(_mm256_sub_pd(bn, oi), vi), dmax);
      const __m256d t1 = _mm256_max_pd(_mm256_mul_pd(_mm256_sub_pd(bf, oi), vi), mdmax);
      lo = _mm256_max_pd(lo, _mm256_sub_pd(_mm256_mul_pd(t0, c_dn), tiny));
      hi = _mm256_min_pd(hi, _mm256_add_pd(_mm256_mul_pd(t1, c_up), tiny));
    }
    _mm256_storeu_pd(tn, lo);
    return met & unsigned(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OQ)));
  }
  for (int i = 0; i < 3; ++i) {
    const __m256d bl = _mm256_cvtps_pd(_mm_load_ps(n.lo[i])), bh = _mm256_cvtps_pd(_mm_load_ps(n.hi[i]));
    const __m256d oi = _mm256_set1_pd(s.origin[i]);
    switch (s.axis[i]) {
      case SlabRay::zero:  // lo ≤ P0 ≤ hi, exactly
        met &= unsigned(_mm256_movemask_pd(_mm256_and_pd(_mm256_cmp_pd(bl, oi, _CMP_LE_OQ), _mm256_cmp_pd(oi, bh, _CMP_LE_OQ))));
        break;
      case SlabRay::recip: {
        const __m256d vi = _mm256_set1_pd(s.inv[i]);
        __m256d t0 = _mm256_mul_pd(_mm256_sub_pd(bl, oi), vi), t1 = _mm256_mul_pd(_mm256_sub_pd(bh, oi), vi);
        if (s.inv[i] < 0) std::swap(t0, t1);
        // slab_lower(t0): min(t0, DBL_MAX)·(t0 ≥ 0 ? c_dn : c_up) − tiny; slab_upper(t1) mirrored
        const __m256d x0 = _mm256_min_pd(t0, dmax), x1 = _mm256_max_pd(t1, _mm256_sub_pd(zero, dmax));
        const __m256d f0 = _mm256_blendv_pd(c_up, c_dn, _mm256_cmp_pd(x0, zero, _CMP_GE_OQ));
        const __m256d f1 = _mm256_blendv_pd(c_dn, c_up, _mm256_cmp_pd(x1, zero, _CMP_GE_OQ));
        lo = _mm256_max_pd(lo, _mm256_sub_pd(_mm256_mul_pd(x0, f0), tiny));
        hi = _mm256_min_pd(hi, _mm256_add_pd(_mm256_mul_pd(x1, f1), tiny));
        break;
      }
      case SlabRay::skip: break;
    }
  }
  _mm256_storeu_pd(tn, lo);
  return met & unsigned(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OQ)));
#else
  return children_met(n, [&](int j) { return slab_conservative(child_box(n, j), s, tmin, tmax, tn[j]); });
#endif
}

}  // namespace raycert
