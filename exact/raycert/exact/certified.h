// The certified tier: the double-double filter of raycert::certified::filter decides
// almost every ray; what it cannot decide (hit or miss, an edge, t against tmin/tmax,
// the rounding of t or of [u,v]) goes to the exact tier. The answer is the exact
// classification and the correctly rounded t. Stats counts the fallbacks.
#pragma once

#include <optional>

#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/triangle.h"

namespace raycert::certified {

struct Stats {
  long long rays = 0;
  long long fallbacks = 0;
};

[[nodiscard]] std::optional<Hit> intersect(const Plane& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q, Stats* st = nullptr);
[[nodiscard]] std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q, Stats* st = nullptr);

}  // namespace raycert::certified
