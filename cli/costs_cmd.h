// raycert costs: what accuracy costs in time, per primitive and tier, in one run — the
// cost table docs/ACCURACY.md and its Pareto plot (docs/pictures.md).
#pragma once

#include <string>
#include <vector>

namespace raycert::cli {

struct CostsOptions {
  bool quick = false;
  std::string out = "docs/ACCURACY.md";
  std::string pictures = "docs/pictures";
  std::vector<std::string> families;  // empty: every family
  int threads = 0;                    // for the accuracy campaign; timing is on one thread
  bool quiet = false;
};
int run_costs(const CostsOptions& opt, const std::string& command_line);

}  // namespace raycert::cli
