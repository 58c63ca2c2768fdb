// CSG on the ray's event lists (SEED-NOTES §17; Roth, "Ray casting for modeling solids",
// Computer Graphics and Image Processing 18(2), 1982): each child's events (enter, leave,
// touch) and whether P(tmin) lies in it are merged in order of t, the children's
// inside-states updated event by event and the CSG's state read off them:
//   union: in any child; intersection: in every child; difference: in the first child and
//   in none of the others.
// The sets are regularised (Requicha, "Representations for rigid solids", ACM Computing
// Surveys 12(4), 1980: the closure of the interior): events at one t form one group (the
// tier decides which t's are equal: doubles in fast and robust, exact values in exact), and
// the CSG has an event there only where its state differs before and after the group — so
// a face two children share inside a union is no boundary, a cube minus a cube sharing a
// face keeps that face, and an intersection of two solids that only touch is empty. A
// group in which a child only touches (a tangency, or its enter and leave at one t) is a
// touch of the CSG when flipping that child's state would flip the CSG's.
// An event of a subtracted child (a difference's second child on) has its normal flipped.
// A CSG event's prim is the leaf it came from: the primitives under the CSG object numbered
// depth first from 0.
#pragma once

#include <cstddef>
#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/scene/shape.h"

namespace raycert::csg {

// Whether the CSG of `op` holds a point lying in exactly the children marked in `in`.
[[nodiscard]] bool inside(CsgOp op, const std::vector<char>& in);

// A child's event, tagged with the child; its prim is the CSG's leaf number.
struct Tagged {
  std::size_t child = 0;
  Event e;
};

struct Combined {
  Crossings x;                    // solid; enter, leave and touch events
  std::vector<std::size_t> from;  // for each event of x: its index in `sorted`
};

// `sorted`: every child's events in order of t (a child's own events in their order);
// group[k]: the group of sorted[k], non-decreasing, equal for equal t.
[[nodiscard]] Combined combine(CsgOp op, const std::vector<char>& inside_at_tmin, const std::vector<Tagged>& sorted,
                               const std::vector<std::size_t>& group);

// The children's events tagged, their prims made leaf numbers (child c's leaves start at
// the sum of the leaves before it), in the children's order; not sorted.
[[nodiscard]] std::vector<Tagged> tag(const Csg& c, const std::vector<Crossings>& children);

// Sorted by t in doubles (stable: equal t keeps the children's order), grouped by equal t.
struct Ordered {
  std::vector<Tagged> sorted;
  std::vector<std::size_t> group;
  std::vector<std::size_t> index;  // sorted[k] is tag()'s element index[k]
};
// `compare(a, b)`: the sign of t_a − t_b for tag()'s elements a, b (the tier's notion of
// equal t: doubles in fast, robust and certified, exact values in exact).
template <class Compare>
[[nodiscard]] Ordered order_by(const std::vector<Tagged>& tagged, Compare&& compare) {
  Ordered o;
  o.index.resize(tagged.size());
  for (std::size_t k = 0; k < o.index.size(); ++k) o.index[k] = k;
  std::stable_sort(o.index.begin(), o.index.end(), [&](std::size_t a, std::size_t b) { return compare(a, b) < 0; });
  o.sorted.reserve(tagged.size());
  o.group.reserve(tagged.size());
  for (std::size_t k = 0; k < o.index.size(); ++k) {
    o.sorted.push_back(tagged[o.index[k]]);
    const bool same = k > 0 && compare(o.index[k], o.index[k - 1]) == 0;
    o.group.push_back(k == 0 ? 0 : o.group[k - 1] + (same ? 0 : 1));
  }
  return o;
}
[[nodiscard]] Ordered order_by_t(std::vector<Tagged> tagged);

// A child that settles the CSG as empty on this ray whatever the others do: the first
// child of a difference, or any child of an intersection, with no event and P(tmin)
// outside it. The tiers stop evaluating children there.
[[nodiscard]] inline bool settles_empty(CsgOp op, std::size_t child, const Crossings& x) {
  return (op == CsgOp::intersection || (op == CsgOp::difference && child == 0)) && x.events.empty() &&
         !x.inside_at_tmin;
}

// Whether the ray may meet the CSG's box within [tmin, tmax] (the conservative slab test
// of accel/bvh.h: never false when exact arithmetic says it does); true without a box.
[[nodiscard]] bool may_meet(const Csg& c, const Ray& r);

// The children's event lists in order, each with `origin` (where each event lies in its
// leaf's own list), stopping at a child that settles the CSG empty. `child(o)` gives
// {Crossings, origin} for child object o.
struct Gathered {
  std::vector<Crossings> xs;
  std::vector<std::size_t> origin;  // in tag() order
  std::vector<char> in;             // inside at tmin, per child
  bool settled_empty = false;
};
template <class ChildFn>
[[nodiscard]] Gathered gather(const Csg& c, ChildFn&& child) {
  Gathered g;
  for (std::size_t i = 0; i < c.children.size(); ++i) {
    auto [x, origin] = child(c.children[i]);
    if (settles_empty(c.op, i, x)) {
      g.settled_empty = true;
      return g;
    }
    g.in.push_back(x.inside_at_tmin ? 1 : 0);
    g.origin.insert(g.origin.end(), origin.begin(), origin.end());
    g.xs.push_back(std::move(x));
  }
  return g;
}

// 0, 1, …, n − 1: a leaf's own events' origin.
[[nodiscard]] inline std::vector<std::size_t> identity_origin(std::size_t n) {
  std::vector<std::size_t> o(n);
  for (std::size_t k = 0; k < n; ++k) o[k] = k;
  return o;
}

// The CSG's crossings when a child settled it empty.
[[nodiscard]] inline Crossings empty_crossings() {
  Crossings x;
  x.solid = true;
  return x;
}

// mode first and any: the first event (the first boundary point at or after tmin).
[[nodiscard]] std::optional<Hit> first_hit(const Crossings& x, long* prim);

// The primitive numbered `leaf` under a CSG object (depth first), and whether an event of
// it reaches the top with its normal flipped (it lies under an odd number of subtracted
// children). Mode first asks its children for t only and this leaf again for the outputs.
struct Leaf {
  const Object* object = nullptr;
  bool flipped = false;
};
[[nodiscard]] Leaf leaf_at(const Object& csg_object, std::size_t leaf);

// Where each event of a merge came from in its leaf's own event list: `origin` gives it for
// tag()'s elements (children in order, each child's events in order), `from` and the sort
// permutation `index` pick the merge's.
[[nodiscard]] std::vector<std::size_t> merged_origin(const std::vector<std::size_t>& origin,
                                                     const std::vector<std::size_t>& index,
                                                     const std::vector<std::size_t>& from);

// The query the children are asked: mode all, with t.
[[nodiscard]] inline Query child_query(Query q) { return Query{Mode::all, q.outputs | out::t}; }

}  // namespace raycert::csg
