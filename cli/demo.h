// raycert demo: trace a built-in scene with hard rays in every tier and print how each
// tier agrees with exact. The README's main command.
#pragma once

#include <cstdint>

namespace raycert::cli {

struct DemoOptions {
  std::uint64_t seed = 1;
  long rays_per_set = 20000;
};

int run_demo(const DemoOptions& opt);

}  // namespace raycert::cli
