#include "raycert/accel/bvh.h"

#include <array>
#include <cassert>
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
  // cost of splitting after bin s: 1 + (A_L·n_L + A_R·n_R)/A, against n for a leaf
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
  const double split_cost = area > 0 ? 1 + best / area : double(n);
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
  return bvh;
}

Bvh build_bvh(std::vector<Aabb>&& boxes, const std::function<Aabb(std::uint32_t)>& box_of) {
  Bvh bvh;
  std::vector<Link> links;
  build_links(boxes, bvh, links);
  std::vector<Aabb>().swap(boxes);  // freed before the nodes are allocated
  add_boxes(links, bvh, box_of);
  return bvh;
}

}  // namespace raycert
