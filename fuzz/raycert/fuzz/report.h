// What a campaign writes and reads back:
//   results.json   {"raycert_fuzz": 1, version, commit, compiler, flags, seed, rays, shard,
//                   counts by class, runs: [{family, subject, generator, rays, classes,
//                   degenerate_agree, fallbacks, seconds, t_ulp, point_ulp, normal_angle,
//                   uv_error}]}; each histogram as its non-empty bins [[bin, count], …]
//                   with n, max and p50/p99/p99.9 read from the bins (docs/fuzzing.md)
//   summary        Markdown on the terminal: one row per family × generator × subject
//   reproducers    JSON lines, one worst ray each: family, generator, subject, the verdict
//                  (class, t_ulp, point_ulp), the object (scene_io's object_json) and the
//                  ray, every double a hexfloat string; `raycert replay FILE` re-runs them
// merge: runs with the same family, subject and generator add (counts and histograms);
// the campaigns must have the same seed and rays per generator. Timing adds too (it is
// the one field that differs between a merged and an unsharded run).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "raycert/fuzz/campaign.h"

namespace raycert::fuzz {

void write_results_json(const Results& r, std::ostream& out);
// Throws InputError naming the file and the field.
[[nodiscard]] Results read_results_json(std::istream& in, const std::string& filename);
[[nodiscard]] Results merge(const std::vector<Results>& parts);

void write_summary(const Results& r, std::ostream& out);
// The terminal's table: per family and subject (every generator together) the rays, the
// wrong classifications, the degenerate rays classified as exact did, p99 and max ulp of
// t, ns per ray and certified's fallback rate; the full table is summary.md's.
void write_compact_summary(const Results& r, std::ostream& out);

struct Reproducer {
  std::string family, generator, subject;
  Object object;
  Ray ray;
  RayClass cls = RayClass::agree;
  std::uint64_t t_ulp = 0, point_ulp = 0;
  long line = 0;
};
void write_reproducers(const Results& r, std::ostream& out);
// Throws InputError naming the file, the line and the field.
[[nodiscard]] std::vector<Reproducer> read_reproducers(std::istream& in, const std::string& filename);

// The build: version, commit, compiler, flags.
struct BuildInfo {
  std::string version, commit, compiler, flags;
};
[[nodiscard]] BuildInfo build_info();
// The commit the build was made from (git's short hash, "-dirty" when tracked files
// differed from it, "unknown" outside a checkout), stamped at build time: cmake/commit.cmake.
[[nodiscard]] const char* build_commit();

}  // namespace raycert::fuzz
