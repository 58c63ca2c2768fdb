// Embree 3 (Debian's libembree-dev) as a peer in `raycert costs`: its rtcIntersect1 in the
// default and the robust scene mode, on the families whose objects it can hold (an
// untransformed triangle or mesh). Embree stores float vertices and traces float rays: the
// inputs are rounded to float as a renderer's would be, and its answers are judged against
// exact on the doubles, like every other row. Built only when CMake finds Embree
// (RAYCERT_WITH_EMBREE); Embree stays out of the libraries.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/scene/shape.h"
#include "raycert/sets/polyhedral_sets.h"

namespace raycert::cli::embree_peer {

// Embree's version, as its headers give it
[[nodiscard]] std::string version();
// "embree_default" or "embree_robust"
[[nodiscard]] std::string name(bool robust);
[[nodiscard]] bool supports(const Object& o);
// The first hit (t only), from a scene built for this call.
[[nodiscard]] std::optional<Hit> first_hit(const Object& o, const Ray& r, bool robust);
// ns per ray over the items, every object's scene built before the clock starts; the
// median of `repeats` passes. NaN when the items are not all Embree's.
[[nodiscard]] double time_ns(const sets::ObjectSet& s, const std::vector<std::size_t>& items, bool robust, int repeats);

}  // namespace raycert::cli::embree_peer
