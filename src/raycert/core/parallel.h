// Work on several threads whose exceptions reach the caller: run_on_threads(n, f) calls
// f(0) on this thread and f(1) … f(n − 1) on their own, waits for every one, then rethrows
// the first exception any of them threw. A throw in a bare std::thread would end the
// process (std::terminate), and a throw on this thread before the others are joined too.
#pragma once

#include <exception>
#include <thread>
#include <vector>

namespace raycert {

template <class F>
void run_on_threads(int threads, F&& f) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads < 1 ? 1 : threads));
  const auto guarded = [&](int k) {
    try {
      f(k);
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(guarded, k);
  guarded(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace raycert
