// raycert fuzz, replay and merge (docs/fuzzing.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace raycert::cli {

struct FuzzOptions {
  std::uint64_t seed = 1;
  long rays = 2000;
  int threads = 0;
  std::string shard = "0/1";
  std::vector<std::string> families, generators;
  std::string tiers = "fast,robust,certified";
  std::string plugin;
  std::string out_dir = "fuzz-out";
  int worst = 3;
  bool quiet = false;
};
int run_fuzz(const FuzzOptions& opt);

struct ReplayOptions {
  std::vector<std::string> files;
  std::string plugin;
  bool regress = false;
};
int run_replay(const ReplayOptions& opt);

struct MergeOptions {
  std::vector<std::string> files;
  std::string out = "merged.json";
};
int run_merge(const MergeOptions& opt);

}  // namespace raycert::cli
