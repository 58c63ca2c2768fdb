// One entry point for every tier and shape, and the scene-level queries (fast and robust
// are raycert::floating's, src/raycert/scene/trace.h; certified and exact are here).
// first: the nearest hit at or after tmin; ties at the same exact t go to the lower
// object index, then the lower prim (certified and exact compare the exact t's when the
// rounded ones tie). any: the first object found that is hit. all: every crossing of
// every object, sorted by t, and for each solid whether P(tmin) lies inside it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"
#include "raycert/scene/trace.h"

namespace raycert {

// `prim`: the triangle of a mesh, the plane of a family, the face of a solid (else −1).
[[nodiscard]] std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier,
                                           certified::Stats* st = nullptr, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st = nullptr);

[[nodiscard]] std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier,
                                                  certified::Stats* st = nullptr);

[[nodiscard]] SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier,
                                    certified::Stats* st = nullptr);

// --- many rays at once -------------------------------------------------------------------
// The batch entry points that `raycert trace`, `raycert validate`, the fuzzer, `raycert
// costs` and the Python module use. Ray i's answer is the one-ray query's, bit for bit;
// what is resolved once per span instead of once per ray is the object's kind (CSG,
// transformed, or which shape), the tier, and the work counters.
//
// intersect(o, rays[i], q, tier, st, &prims[i]) into out[i]. `prims`, `fell_back`: empty,
// or one per ray (fell_back[i] = 1 when certified asked exact for ray i).
void intersect_batch(const Object& o, std::span<const Ray> rays, Query q, Tier tier, std::span<std::optional<Hit>> out,
                     certified::Stats* st = nullptr, std::span<long> prims = {}, std::span<std::uint8_t> fell_back = {});

// trace_first(s, rays[i], q, tier) into out[i], on `threads` threads (0: every core) over
// blocks of rays; a scene of one object goes through intersect_batch. `st` receives the
// sum of every thread's counts.
void trace_first_batch(const Scene& s, std::span<const Ray> rays, Query q, Tier tier,
                       std::span<std::optional<SceneHit>> out, int threads = 1, certified::Stats* st = nullptr,
                       std::span<std::uint8_t> fell_back = {});

}  // namespace raycert
