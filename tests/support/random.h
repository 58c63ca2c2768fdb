// The tests draw from the project's one seeded generator (sets/raycert/sets/rng.h): uniform
// and log-uniform magnitudes, points, directions.
#pragma once

#include "raycert/sets/rng.h"

namespace raycert::test {

using Rng = sets::Rng;

}  // namespace raycert::test
