// Internal to exact/ (not installed): the one 256-bit MPFR normalisation behind every exact
// unit vector (unit_vector for rationals, unit_of for quadratic-field numbers).
#pragma once

#include <mpfr.h>

#include "raycert/core/vec3.h"

namespace raycert::exact {

// c/|c|, the squares summed, the root and the quotients at c's precision, each component
// then rounded to the nearest double; c is left divided.
[[nodiscard]] Vec3d round_unit(mpfr_t (&c)[3]);

}  // namespace raycert::exact
