// The clipped interval of a convex solid (SEED-NOTES §7): [tin, tout] ⊂ [tmin, tmax] with
// the planes that set its ends, and from it the first hit (the entry, or from inside the
// exit) and mode all's enter/leave. What the convex polyhedron and the box (and, in CSG,
// every interval) share; each solid computes its own clip (intersect/convex_polyhedron.h,
// box.h).
#pragma once

#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"

namespace raycert::fast {

// The clipped interval [tin, tout] and the planes that set its ends (−1: tmin/tmax).
template <class T>
struct Clip {
  T tin, tout;
  long kin = -1, kout = -1;
  long on_face = -1;  // the ray lies in this face's plane: every point of [tin, tout] is on the boundary
};

template <class T>
[[nodiscard]] std::optional<HitT<T>> solid_hit(const Clip<T>& c, const std::vector<Vec3<T>>& unit_normal,
                                               const RayT<T>& r, Query q, long* prim) {
  long k = c.kin;
  T t = c.tin;
  bool in_face = false;
  if (c.on_face >= 0) {  // the ray lies in a face: the first point of the overlap
    k = c.on_face;
    in_face = true;
  } else if (k < 0) {  // origin inside: the first boundary point is the exit
    if (c.kout < 0) return std::nullopt;
    k = c.kout;
    t = c.tout;
  }
  HitT<T> h;
  h.t = t;
  h.degenerate = in_face;
  h.has = out::t;
  if (prim) *prim = k;
  if (q.wants(out::point)) { h.point = r.origin + t * r.dir; h.has |= out::point; }
  if (q.wants(out::normal)) { h.normal = unit_normal[std::size_t(k)]; h.has |= out::normal; }
  return h;
}

// Mode all for the solids: enter/leave (or one touch) and whether P(tmin) is inside.
template <class T>
[[nodiscard]] Crossings solid_crossings(const std::optional<Clip<T>>& c, const std::vector<Vec3<T>>& unit_normal,
                                        const RayT<T>& r, Query q) {
  Crossings x;
  x.solid = true;
  if (!c) return x;
  x.inside_at_tmin = c->kin < 0;
  auto add = [&](T t, long k, EventKind kind) {
    Event e;
    e.hit.t = double(t);
    e.hit.has = out::t;
    if (q.wants(out::point)) { e.hit.point = Vec3d(r.origin + t * r.dir); e.hit.has |= out::point; }
    if (q.wants(out::normal)) { e.hit.normal = Vec3d(unit_normal[std::size_t(k)]); e.hit.has |= out::normal; }
    e.kind = kind;
    e.prim = k;
    x.events.push_back(e);
  };
  if (c->on_face >= 0) {  // along a face: one touch at the first point of the overlap
    add(c->tin, c->on_face, EventKind::touch);
    return x;
  }
  if (c->kin >= 0 && c->kout >= 0 && !(c->tin < c->tout)) {
    add(c->tin, c->kin, EventKind::touch);
    return x;
  }
  if (c->kin >= 0) add(c->tin, c->kin, EventKind::enter);
  if (c->kout >= 0) add(c->tout, c->kout, EventKind::leave);
  return x;
}

}  // namespace raycert::fast
