// The message of the InputError a call throws, for tests of error messages.
#pragma once

#include <string>

#include "raycert/core/error.h"

namespace raycert::test {

// `f()`'s InputError message, or "(no error)" when it throws none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace raycert::test
