// Judging another tracer's first hits against the exact answer (docs/validate.md).
//
// A claim is what the other tracer said about one ray: hit or miss, its t and, where it
// gave them, the object, the prim (the triangle of a mesh), the point, the normal and
// [u,v]. The reference is the certified tier's first hit (exact classification, the
// correctly rounded t; it runs exact itself where its filter cannot decide), asked only for
// the outputs the claim has.
//
// One verdict per ray, the first that applies:
//   malformed           the claim could not be read (or the ray, rounded to the tracer's
//                       precision, is not a valid ray)
//   degenerate_agree,   the ray meets the scene exactly through an edge or a vertex,
//   degenerate_differs  tangentially, lying in a surface, or at one t on two objects or
//                       prims: several answers are legitimate (below); the claim is one of
//                       them, or it is a miss where the ray crosses the surface (a leak). A
//                       hit there with its t, object or prim beyond every legitimate one is
//                       t_off, wrong_object or wrong_prim, as on any ray
//   false_hit           exact misses, the claim hits
//   false_miss          exact hits, the claim misses
//   wrong_object        the claim names another object, which the ray does not meet at t
//   wrong_prim          the claim names another prim of the right object
//   t_off               t more than tol_ulp ulps (in the tracer's precision) from exact's
//   point_off           the point more than tol_ulp ulps of its scale from exact's
//   normal_off          the normal more than tol_angle from exact's (the shape's geometric
//                       normal: outward on solids, by the winding (V1 − V0) × (V2 − V0) on
//                       triangles); with `normal_as_line`, up to sign, for tracers that turn
//                       it towards the ray
//   uv_off              u or v more than tol_uv from exact's
//   agree
// Legitimate answers on a degenerate ray. Exact's events (mode all, one per contact, each
// `touch` or a crossing: docs/guarantees.md) are grouped by t. A tracer may take any
// leading group of touches as a miss: so a hit at the t of any group up to and including
// the first with a crossing, on an object (and prim) the ray meets at that t, is legitimate,
// and so is a miss when every group is a touch. A miss where the ray crosses the surface
// (a ray from inside a closed mesh through an edge) is not: that is a leak. On degenerate
// rays the normal and [u,v] are not judged (they differ between the triangles at an edge).
//
// Precision: a float32 tracer's t is judged in float ulps. With `against seen` the scene
// and the rays are rounded to float32 first (what such a tracer saw) and exact answers for
// those inputs; with `against given`, for the inputs as written.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/scene/scene_io.h"
#include "raycert/scene/shape.h"
#include "raycert/scene/trace.h"

namespace raycert::validation {

enum class Verdict : std::uint8_t {
  agree,
  t_off,
  false_hit,
  false_miss,
  wrong_object,
  wrong_prim,
  point_off,
  normal_off,
  uv_off,
  degenerate_agree,
  degenerate_differs,
  malformed,
};
inline constexpr int verdict_count = 12;
[[nodiscard]] const char* verdict_name(Verdict v);
[[nodiscard]] constexpr bool is_agreement(Verdict v) { return v == Verdict::agree || v == Verdict::degenerate_agree; }

enum class Against : std::uint8_t { seen, given };
[[nodiscard]] Precision parse_precision(const std::string& s);  // InputError("--precision")
[[nodiscard]] Against parse_against(const std::string& s);      // InputError("--against")
[[nodiscard]] const char* precision_name(Precision p);
[[nodiscard]] const char* against_name(Against a);

// What the other tracer said about one ray. `object` is an index into the scene.
struct Claim {
  bool hit = false;
  double t = 0;
  std::optional<std::size_t> object;
  std::optional<long> prim;
  std::optional<Vec3d> point, normal;
  std::optional<std::array<double, 2>> uv;
};

struct Options {
  Precision precision = Precision::float64;
  Against against = Against::seen;
  double tol_ulp = 4;                                         // t and point, in the tracer's ulps
  double tol_angle_deg = std::numeric_limits<double>::quiet_NaN();  // NaN: the default below
  double tol_uv = std::numeric_limits<double>::quiet_NaN();         // NaN: the default below
  bool normal_as_line = false;  // judge the normal up to sign
  // The defaults scale with the precision's ε: 1024ε radians and 1024ε in u and v
  // (float32: 0.007°, 1.2e-4; float64: 1.3e-11°, 2.3e-13).
  [[nodiscard]] double angle_tolerance_deg() const;
  [[nodiscard]] double uv_tolerance() const;
};

// One ray's verdict and the measurements behind it (NaN where not measured).
struct Judgement {
  Verdict verdict = Verdict::malformed;
  std::optional<SceneHit> exact;  // the exact first hit (certified's), if judged
  double t_ulp = std::numeric_limits<double>::quiet_NaN();  // to the nearest legitimate t
  double point_ulp = std::numeric_limits<double>::quiet_NaN();
  double angle_deg = std::numeric_limits<double>::quiet_NaN();
  double uv_err = std::numeric_limits<double>::quiet_NaN();
  bool fell_back = false;  // certified asked exact for this ray
  std::string note;        // why a claim is malformed
};

// The ray as the tracer saw it: rounded to `p` (float32: each coordinate to nearest).
[[nodiscard]] Ray rounded(const Ray& r, Precision p);

// Judges claims against one scene (already read with the precision `against seen` asks
// for). Thread-safe: judge() may run on several threads at once.
class Judge {
 public:
  Judge(const Scene& scene, Options opt);
  // `ray` as written in the rays file; it is rounded here when `against seen`.
  [[nodiscard]] Judgement judge(const Ray& ray, const Claim& c) const;
  // judge(rays[i], *claims[i]) into out[i] for every i, the reference hits through the batch
  // entry point (raycert/exact/trace.h); a null claim leaves out[i] a default Judgement.
  void judge_batch(std::span<const Ray> rays, std::span<const Claim* const> claims, std::span<Judgement> out) const;
  // The scene index of an object id, if it exists.
  [[nodiscard]] std::optional<std::size_t> object_index(std::string_view id) const;
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] const Options& options() const { return opt_; }

 private:
  // Whether the ray meets object `obj` (its triangle `prim`, for a mesh) at exactly `t`.
  [[nodiscard]] bool meets_at(const Ray& r, std::size_t obj, std::optional<long> prim, double t) const;
  [[nodiscard]] Judgement judge_with(const Ray& r, const Claim& c, const std::optional<SceneHit>& h, bool fell_back) const;
  [[nodiscard]] double t_ulp(double claimed, double exact) const;
  void judge_outputs(const Ray& r, const Claim& c, const SceneHit& h, Judgement& j) const;
  const Scene& scene_;
  Options opt_;
  std::vector<std::pair<std::string_view, std::size_t>> ids_;  // sorted by id
};

// Counts and the ulp histogram of t, for the summary table.
struct Summary {
  std::array<long long, verdict_count> counts{};
  // t_ulp histogram over the hits judged for t: bin 0 holds 0, bin k ≥ 1 holds
  // [2^(k−1), 2^k); the last bin everything from 2^(bins−2) up
  static constexpr int bins = 34;
  std::array<long long, bins> t_ulp_hist{};
  long long rays = 0, fell_back = 0, missing = 0, extra = 0;
  void add(const Judgement& j);
  [[nodiscard]] long long disagreements() const;  // every verdict but agree and degenerate_agree
};

}  // namespace raycert::validation
