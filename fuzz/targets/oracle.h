// The oracle of the geometry targets: for every decoded ray that raycert::validate
// accepts (at most max_rays per input), through the scene-level raycert::intersect,
//   mode first, outputs t|point: certified must equal exact bit for bit — hit or miss,
//     t, the point's coordinates and the degenerate flag (tests/support/compare.h
//     same_hit compares the same fields);
//   mode any: certified and exact must agree on hit or miss (any hit in [tmin, tmax]
//     will do, so t is not compared);
//   fast and robust run on both queries and must not crash; their answers are not checked.
// With RAYCERT_FUZZ_VERBOSE set in the environment, every decoded shape, ray and answer is
// printed (to see what an input decodes to: fuzz_<target>_replay FILE).
// A disagreement prints the shape, the transform and the ray in hexfloat with both
// answers, then traps (libFuzzer saves the input). An exception out of a tier on a
// validated ray is not caught: it is a finding too.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "decode_shapes.h"
#include "fuzz_input.h"
#include "raycert/exact/trace.h"
#include "raycert/scene/scene_io.h"

namespace raycert::fuzz {

// Rays per input: each costs an exact query or two, and an input is one fuzzer execution.
inline constexpr int max_rays = 8;

namespace detail {

inline void print(const char* name, double d) { std::fprintf(stderr, " %s=%a", name, d); }
inline void print(const char* name, const Vec3d& v) {
  std::fprintf(stderr, " %s=(%a, %a, %a)", name, v.x, v.y, v.z);
}

inline void print_hit(const char* tier, const std::optional<Hit>& h) {
  if (!h) {
    std::fprintf(stderr, "%s: miss\n", tier);
    return;
  }
  std::fprintf(stderr, "%s: hit t=%a point=(%a, %a, %a) degenerate=%d\n", tier, h->t, h->point.x, h->point.y,
               h->point.z, int(h->degenerate));
}

inline bool verbose() {
  static const bool v = std::getenv("RAYCERT_FUZZ_VERBOSE") != nullptr;
  return v;
}

inline void print_ray(const Ray& r) {
  std::fprintf(stderr, "ray:");
  print("origin", r.origin);
  print("dir", r.dir);
  print("tmin", r.tmin);
  print("tmax", r.tmax);
  std::fprintf(stderr, "\n");
}

// The object as the scene file writes it (every double a hexfloat; the registry's
// write_json), so a finding can be replayed with `raycert trace`.
inline void print_object(const Object& o) { std::fprintf(stderr, "object %s\n", object_json(o).c_str()); }

[[noreturn]] inline void report(const Object& o, const Ray& r, Query q, const std::optional<Hit>& certified,
                                const std::optional<Hit>& exact, const char* what) {
  std::fprintf(stderr, "certified != exact (%s), mode %s\n", what, mode_name(q.mode).c_str());
  print_object(o);
  print_ray(r);
  print_hit("certified", certified);
  print_hit("exact", exact);
  std::fflush(stderr);
  __builtin_trap();
}

[[nodiscard]] inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// What differs between certified's and exact's answer, or nullptr.
[[nodiscard]] inline const char* difference(const std::optional<Hit>& c, const std::optional<Hit>& e, Query q) {
  if (c.has_value() != e.has_value()) return c ? "certified hits, exact misses" : "certified misses, exact hits";
  if (!c || q.mode == Mode::any) return nullptr;
  if (!same_bits(c->t, e->t)) return "t";
  if (c->degenerate != e->degenerate) return "degenerate flag";
  if (q.wants(out::point))
    for (int i = 0; i < 3; ++i)
      if (!same_bits(c->point[i], e->point[i])) return "point";
  return nullptr;
}

}  // namespace detail

// Every tier on one ray; traps when certified and exact disagree.
inline void check_ray(const Object& o, const Ray& r) {
  constexpr Query queries[] = {{Mode::first, out::t | out::point}, {Mode::any, out::t}};
  for (const Query q : queries) {
    (void)intersect(o, r, q, Tier::fast);
    (void)intersect(o, r, q, Tier::robust);
    const std::optional<Hit> c = intersect(o, r, q, Tier::certified);
    const std::optional<Hit> e = intersect(o, r, q, Tier::exact);
    if (detail::verbose()) {
      std::fprintf(stderr, "mode %s\n", mode_name(q.mode).c_str());
      detail::print_hit("certified", c);
      detail::print_hit("exact", e);
    }
    if (const char* what = detail::difference(c, e, q)) detail::report(o, r, q, c, e, what);
  }
}

// The rest of the input as rays, each checked against `o`.
inline void check_rays(const Object& o, FuzzInput& in) {
  for (int k = 0; k < max_rays && !in.empty(); ++k) {
    const Ray r = in.ray();
    try {
      validate(r);
    } catch (const InputError& e) {
      if (detail::verbose()) std::fprintf(stderr, "skipped: %s\n", e.what());
      continue;
    }
    if (detail::verbose()) detail::print_ray(r);
    check_ray(o, r);
  }
}

// The body of a geometry target: the shape from `decode` (skipped when its constructor
// throws InputError), with a transform after it when `transformed`, then the rays.
template <class Decode>
int run_shape_target(const std::uint8_t* data, std::size_t size, Decode decode, bool transformed = false) {
  FuzzInput in(data, size);
  std::optional<Object> o;
  try {
    Shape shape = decode(in);
    std::optional<Transform> t;
    if (transformed) t = decode_transform(in);
    o = make_object("fuzz", std::move(shape), std::move(t));
  } catch (const InputError& e) {
    if (detail::verbose()) std::fprintf(stderr, "no shape: %s\n", e.what());
    return 0;
  }
  if (detail::verbose()) detail::print_object(*o);
  check_rays(*o, in);
  return 0;
}

}  // namespace raycert::fuzz
