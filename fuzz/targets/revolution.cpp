// libFuzzer target revolution: the surface of revolution (a piecewise cubic Bézier profile).
// Input: the shape (decode_shapes.h, decode_revolution), then up to max_rays rays
// (fuzz_input.h). Oracle (oracle.h): certified equals exact bit for bit in mode first (t,
// point), on hit or miss in mode any; no tier crashes.
#include <cstddef>
#include <cstdint>

#include "decode_shapes.h"
#include "oracle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return raycert::fuzz::run_shape_target(data, size, raycert::fuzz::decode_revolution);
}
