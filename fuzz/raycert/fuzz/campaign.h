// A precision-fuzzing campaign: every family × generator of families.h, `rays` rays each,
// fired at each subject (our fast, robust and certified tiers, or a user's plug-in) and
// judged against exact, ray by ray.
//
// Per ray, one class (every ray in exactly one, in this order of precedence):
//   rejected          the ray is not valid input (NaN or ∞ in origin or direction, …):
//                     raycert::validate refuses it before any tier runs
//   error             the subject raised an exception on a valid ray
//   nan_inf           the subject's hit has a non-finite t or point
//   undecided         exact's first answer, or the subject's, is an unresolved root of an
//                     implicit surface (Hit::undecided): neither agreement nor disagreement
//   degenerate        exactly degenerate for exact: the first hit on an edge or vertex,
//                     tangent, or the ray lying in the surface, or a touch among its events
//                     (`degenerate_agree` counts those where the subject's hit/miss agreed)
//   false_hit, false_miss
//   wrong_root_count  hit/miss agree, the numbers of events in mode all differ
//   wrong_first_root  both hit, and the subject's t is nearer another exact event than the first
//   agree             otherwise
// and, where both hit with finite outputs: the ulp distance of t from exact's (histogram;
// bits of error = log2(1 + ulp)), the largest ulp distance of a point coordinate from the
// correctly rounded exact point, the point's distance from the surface — measured along
// exact's unit normal n* from the exact point P*, |(P − P*)·n*| in rationals: the distance
// to the tangent plane at the exact hit, the distance from the surface to first order
// (exact for planar shapes up to the rounding of P* and n*) — the angle between the
// normals, and the larger [u,v] error.
//
// Seeding is by counter: block b (16 rays, one shape) of a family and generator is drawn
// from mix(seed, family, generator, b) alone, so threads and shards (--shard i/N takes the
// blocks b ≡ i mod N) draw disjoint shares of one campaign, and every count and histogram
// adds: merged shards equal the unsharded run.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "raycert/exact/trace.h"
#include "raycert/fuzz/histogram.h"

namespace raycert::fuzz {

enum class RayClass : std::uint8_t {
  agree,
  false_hit,
  false_miss,
  wrong_root_count,
  wrong_first_root,
  nan_inf,
  error,
  degenerate,
  rejected,
  undecided
};
inline constexpr int class_count = 10;
[[nodiscard]] const char* class_name(RayClass c);
[[nodiscard]] std::optional<RayClass> parse_class(const std::string& s);

// Whom we judge: one of our tiers, or a function standing for a user's plug-in (which
// answers first-hit queries only; it returns false for a shape it does not handle).
struct Subject {
  std::string name;
  std::optional<Tier> tier;
  std::function<std::optional<Hit>(const Object&, const Ray&, Query)> call;  // plug-in
  std::function<bool(const Object&)> supports;                               // plug-in
};
[[nodiscard]] Subject tier_subject(Tier t);

struct RayVerdict {
  RayClass cls = RayClass::agree;
  bool degenerate_agree = false;
  bool both_hit = false;  // metrics below are set
  std::uint64_t t_ulp = 0, point_ulp = 0;
  std::optional<double> point_distance;  // from the surface: |(P − P*)·n*| (below)
  std::optional<double> normal_angle, uv_error;
};

// The subject's answers for one ray, computed apart from judging so that they can be timed.
struct Answer {
  std::optional<Hit> first;
  std::optional<std::size_t> events;  // mode all, our tiers only
  bool threw = false;
};
[[nodiscard]] Answer ask(const Subject& s, const Object& o, const Ray& r, certified::Stats* st);
// The class and metrics of an answer against exact (recomputed: never stored).
[[nodiscard]] RayVerdict judge(const Object& o, const Ray& r, const Answer& a);

struct RunStats {  // one family × subject × generator
  std::string family, subject, generator;
  std::uint64_t rays = 0, degenerate_agree = 0, fallbacks = 0;
  std::array<std::uint64_t, class_count> classes{};
  UlpHistogram t_ulp, point_ulp;
  LogHistogram point_distance, normal_angle, uv_error;
  double seconds = 0;  // in the subject's first-hit calls
  void merge(const RunStats& o);
  // rays the subject got wrong: every class but agree and rejected, and the degenerate
  // rays whose hit/miss differed from exact's
  [[nodiscard]] std::uint64_t disagreements() const;
  // rays hit by both whose t differs from exact's correctly rounded t by one ulp or more,
  // exactly degenerate rays (tangent double roots, edges) included: for certified, whose t
  // is promised correctly rounded, each is a disagreement too
  [[nodiscard]] std::uint64_t t_differs() const { return t_ulp.n - t_ulp.count[0]; }
  // the rays a subject was asked: every ray but the invalid ones (rejected before any tier)
  [[nodiscard]] std::uint64_t judged() const { return rays - classes[std::size_t(RayClass::rejected)]; }
  // the disagreements a subject answers for: certified's t as well
  [[nodiscard]] std::uint64_t strict_disagreements() const {
    return disagreements() + (subject == "certified" ? t_differs() : 0);
  }
};

// One of the worst rays of a run, to be written as a reproducer.
struct Worst {
  std::string family, generator, subject;
  Object object;
  Ray ray;
  RayVerdict verdict;
  std::uint64_t block = 0, index = 0;
};

struct Options {
  std::uint64_t seed = 1;
  long rays = 2000;  // per family × generator
  int threads = 0;   // 0: all cores
  int shard = 0, shards = 1;
  std::vector<std::string> families;    // empty: all
  std::vector<std::string> generators;  // empty: all
  int worst = 3;                        // per run
  bool progress = true;
};

struct Results {
  Options options;
  std::vector<RunStats> runs;
  std::vector<Worst> worst;
  std::string version;  // of the raycert that ran it (read_results_json; empty: this one)
  std::string source;   // the file it was read from, for messages (empty: this run)
};

// "i/N" with 0 ≤ i < N, nothing else (no sign, no suffix); throws InputError(field).
void parse_shard(const std::string& text, int& shard, int& shards, const std::string& field);

[[nodiscard]] Results run_campaign(const Options& opt, const std::vector<Subject>& subjects);

// The order of badness of a verdict (for the worst cases): class first, then t's ulp.
[[nodiscard]] std::pair<int, std::uint64_t> badness(const RayVerdict& v);

}  // namespace raycert::fuzz
