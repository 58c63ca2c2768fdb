#include "demo.h"

#include <cstdio>

namespace raycert::cli {
int run_demo(const DemoOptions&) {
  std::puts("demo: not yet");
  return 0;
}
}  // namespace raycert::cli
