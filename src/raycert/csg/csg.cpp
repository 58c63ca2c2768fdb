// The merge of csg.h.
#include "raycert/csg/csg.h"

#include <algorithm>
#include <cmath>

#include "raycert/accel/bvh.h"

namespace raycert::csg {

bool inside(CsgOp op, const std::vector<char>& in) {
  switch (op) {
    case CsgOp::union_: return std::any_of(in.begin(), in.end(), [](char b) { return b != 0; });
    case CsgOp::intersection: return std::all_of(in.begin(), in.end(), [](char b) { return b != 0; });
    case CsgOp::difference:
      return !in.empty() && in[0] != 0 && std::none_of(in.begin() + 1, in.end(), [](char b) { return b != 0; });
  }
  return false;
}

namespace {

Event from_child(CsgOp op, const Tagged& t, EventKind kind) {
  Event e = t.e;
  e.kind = kind;
  if (op == CsgOp::difference && t.child > 0 && (e.hit.has & out::normal)) e.hit.normal = -e.hit.normal;
  return e;
}

}  // namespace

Combined combine(CsgOp op, const std::vector<char>& inside_at_tmin, const std::vector<Tagged>& sorted,
                 const std::vector<std::size_t>& group) {
  Combined out;
  out.x.solid = true;
  std::vector<char> state = inside_at_tmin;
  bool cur = inside(op, state);
  out.x.inside_at_tmin = cur;
  std::vector<char> before;
  for (std::size_t a = 0; a < sorted.size();) {
    std::size_t b = a;
    while (b < sorted.size() && group[b] == group[a]) ++b;
    before = state;
    for (std::size_t k = a; k < b; ++k) {
      const Tagged& t = sorted[k];
      if (t.e.kind == EventKind::enter) state[t.child] = 1;
      else if (t.e.kind == EventKind::leave) state[t.child] = 0;
    }
    const bool after = inside(op, state);
    if (after != cur) {
      // the event of a child whose change alone flips the CSG, else of any child that changed
      std::size_t pick = b;
      for (std::size_t k = a; k < b && pick == b; ++k) {
        const std::size_t c = sorted[k].child;
        if (state[c] == before[c]) continue;
        std::vector<char> one = before;
        one[c] = state[c];
        if (inside(op, one) != cur) pick = k;
      }
      for (std::size_t k = a; k < b && pick == b; ++k)
        if (state[sorted[k].child] != before[sorted[k].child]) pick = k;
      if (pick == b) pick = a;
      out.x.events.push_back(from_child(op, sorted[pick], after ? EventKind::enter : EventKind::leave));
      out.from.push_back(pick);
    } else {
      // a child met here without a change of its own: a touch of the CSG where flipping it
      // would flip the CSG
      for (std::size_t k = a; k < b; ++k) {
        const std::size_t c = sorted[k].child;
        if (state[c] != before[c]) continue;
        std::vector<char> flip = state;
        flip[c] = !flip[c];
        if (inside(op, flip) != after) {
          out.x.events.push_back(from_child(op, sorted[k], EventKind::touch));
          out.from.push_back(k);
          break;
        }
      }
    }
    cur = after;
    a = b;
  }
  return out;
}

std::vector<Tagged> tag(const Csg& c, const std::vector<Crossings>& children) {
  std::vector<Tagged> all;
  std::size_t leaf = 0;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const bool nested = c.children[i].is_csg();
    for (const Event& e : children[i].events) {
      Tagged t{i, e};
      t.e.prim = long(leaf) + (nested ? e.prim : 0);
      all.push_back(t);
    }
    leaf += nested ? c.children[i].csg->leaves : 1;
  }
  return all;
}

Ordered order_by_t(std::vector<Tagged> tagged) {
  return order_by(tagged, [&tagged](std::size_t a, std::size_t b) {
    const double ta = tagged[a].e.hit.t, tb = tagged[b].e.hit.t;
    return ta < tb ? -1 : (tb < ta ? 1 : 0);
  });
}

bool may_meet(const Csg& c, const Ray& r) {
  if (!c.bounded) return true;
  const Aabb b{c.box_lo, c.box_hi};
  const bool in_range = std::abs(b.lo.x) <= slab_range && std::abs(b.lo.y) <= slab_range &&
                        std::abs(b.lo.z) <= slab_range && std::abs(b.hi.x) <= slab_range &&
                        std::abs(b.hi.y) <= slab_range && std::abs(b.hi.z) <= slab_range;
  double tnear = 0;
  return slab_conservative(b, slab_ray(r, in_range), r.tmin, r.tmax, tnear);
}

Leaf leaf_at(const Object& csg_object, std::size_t leaf) {
  Leaf out{&csg_object, false};
  while (out.object->is_csg()) {
    const Csg& c = *out.object->csg;
    std::size_t i = 0;
    for (; i < c.children.size(); ++i) {
      const std::size_t n = c.children[i].is_csg() ? c.children[i].csg->leaves : 1;
      if (leaf < n) break;
      leaf -= n;
    }
    if (i == c.children.size()) return {};  // (out of range: not a leaf of this object)
    if (c.op == CsgOp::difference && i > 0) out.flipped = !out.flipped;
    out.object = &c.children[i];
  }
  return out;
}

std::vector<std::size_t> merged_origin(const std::vector<std::size_t>& origin, const std::vector<std::size_t>& index,
                                       const std::vector<std::size_t>& from) {
  std::vector<std::size_t> out;
  out.reserve(from.size());
  for (std::size_t f : from) out.push_back(origin[index[f]]);
  return out;
}

std::optional<Hit> first_hit(const Crossings& x, long* prim) {
  if (x.events.empty()) return std::nullopt;
  if (prim) *prim = x.events.front().prim;
  return x.events.front().hit;
}

}  // namespace raycert::csg
