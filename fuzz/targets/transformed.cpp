// libFuzzer target transformed: any shape of the other geometry targets under a 4×4
// affine transform (object → world; the last row 0 0 0 1 unless the flag asks for a raw
// one, which make_transform rejects unless it is exactly 0 0 0 1).
// Input: family (byte%5: planar, polygon, polyhedral, mesh, quadric), the shape in that
// family's layout, the transform (decode_shapes.h), then up to max_rays rays
// (fuzz_input.h). Oracle (oracle.h): certified equals exact bit for bit in mode first
// (t, point), on hit or miss in mode any; no tier crashes.
#include <cstddef>
#include <cstdint>

#include "decode_shapes.h"
#include "oracle.h"

namespace {

raycert::Shape decode_any(raycert::fuzz::FuzzInput& in) {
  using namespace raycert::fuzz;
  switch (in.byte() % 5) {
    case 0: return decode_planar(in);
    case 1: return decode_polygon(in);
    case 2: return decode_polyhedral(in);
    case 3: return decode_mesh(in);
    default: return decode_quadric(in);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return raycert::fuzz::run_shape_target(data, size, decode_any, /*transformed=*/true);
}
