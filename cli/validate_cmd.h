// raycert validate: judge another tracer's first hits against the exact answer
// (docs/validate.md), and the replay of its reproducers.
#pragma once

#include <string>

namespace raycert::cli {

struct ValidateOptions {
  std::string scene, rays, hits, out, repro;
  std::string hits_format = "csv";  // csv or embree
  std::string precision = "float64", against = "seen";
  double tol_ulp = 4;
  double tol_angle = -1, tol_uv = -1;  // < 0: the precision's default
  std::string normal_sign = "oriented";  // or "any"
  int threads = 0;                     // 0: all cores
  int worst = 10;
};
int run_validate(const ValidateOptions& opt);

// Re-judges the rays of a validation reproducer file; 0 when every verdict is the recorded one.
int replay_validate(const std::string& file);

}  // namespace raycert::cli
