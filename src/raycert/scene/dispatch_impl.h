// The per-shape dispatch every tier's object queries share (internal: src/raycert/scene/
// trace.cpp and exact/raycert/exact/trace.cpp). Which entry points a shape has is read off
// the tiers by requires-expressions, never from a list of types.
#pragma once

#include <algorithm>
#include <optional>

#include "raycert/scene/shape.h"

namespace raycert::dispatch {

// The fast tier's prepared data of shape S (FastData's alternative shape_index<S>).
template <class S>
const auto& fast_data(const FastData& fd) {
  return std::get<shape_index<S>>(fd);
}

// What the fast tier intersects: the prepared data, or the view that data built on first
// use gives of the shape (a mesh: fast::MeshLazy::view).
template <class S, class F>
decltype(auto) fast_view(const S& s, const F& f) {
  if constexpr (requires { f.view(s); }) return f.view(s);
  else return (f);
}

template <class S>
std::optional<Hit> fast_hit(const S& s, const FastData& fd, const Ray& r, Query q, long* prim) {
  decltype(auto) f = fast_view(s, fast_data<S>(fd));
  return fast::intersect(f, r, q, prim);
}

template <class S>
std::optional<Hit> robust_hit(const S& s, const Ray& r, Query q, long* prim) {
  return robust::intersect(s, r, q, prim);
}

// fast mode all: the shape's own event list where it has one; a family of planes as each
// plane's crossing in order; a polyhedron's clip interval as enter/leave; a surface met
// once at most as its first hit.
template <class S>
Crossings fast_crossings(const S& s, const FastData& fd, const Ray& r, Query q) {
  decltype(auto) f = fast_view(s, fast_data<S>(fd));
  if constexpr (requires { fast::crossings(f, r, q); }) {
    return fast::crossings(f, r, q);
  } else if constexpr (std::is_same_v<S, ParallelPlanes>) {
    Crossings x;
    for (std::size_t i = 0; i < s.d.size(); ++i) {
      fast::ParallelPlanesT<double> single{f.n, f.unit_normal, {f.d[i]}};
      if (auto h = fast::intersect(single, r, q)) x.events.push_back({*h, EventKind::cross, long(i)});
    }
    std::stable_sort(x.events.begin(), x.events.end(), [](const Event& a, const Event& b) { return a.hit.t < b.hit.t; });
    return x;
  } else if constexpr (requires { fast::clip(f, r); }) {
    return fast::solid_crossings(fast::clip(f, r), f.unit_normal, r, q);
  } else {
    return single_crossing(fast_hit(s, fd, r, Query{Mode::first, q.outputs | out::t}, nullptr));
  }
}

}  // namespace raycert::dispatch
