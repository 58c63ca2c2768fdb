// The raw-byte decoder shared by the libFuzzer targets.
//   raw_double  the next 8 bytes as an IEEE-754 bit pattern (memcpy, host byte order:
//               little-endian on x86-64), so NaN, ±Inf, subnormals and ±0 all occur;
//   byte        the next byte, for choices (kind, count, flags);
//   past the end every read gives zero bytes, so any input decodes to something.
// A ray is one control byte, then origin and direction (6 doubles), then tmin when bit 0
// of the control byte is set (else 0) and tmax when bit 1 is set (else +inf); raycert's
// validate decides whether it is a ray at all (invalid rays are skipped by the caller).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "raycert/core/ray.h"
#include "raycert/core/vec3.h"

namespace raycert::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  [[nodiscard]] bool empty() const { return pos_ >= size_; }

  [[nodiscard]] std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  [[nodiscard]] double raw_double() {
    // the first n bytes of the pattern; the rest stay zero at the end of the input
    unsigned char b[sizeof(double)] = {};
    const std::size_t n = std::min(sizeof b, size_ - std::min(pos_, size_));
    if (n > 0) std::memcpy(b, data_ + pos_, n);
    pos_ += n;
    double d;
    std::memcpy(&d, b, sizeof d);
    return d;
  }

  // x, y, z in that order (a braced list is evaluated left to right)
  [[nodiscard]] Vec3d vec3() { return {raw_double(), raw_double(), raw_double()}; }

  // A coordinate on the integer grid −128 … 127 (one signed byte): shared edges and
  // vertices that rays from the seeds hit exactly.
  [[nodiscard]] Vec3d grid_vec3() { return {grid(), grid(), grid()}; }
  [[nodiscard]] double grid() { return static_cast<std::int8_t>(byte()); }

  [[nodiscard]] Ray ray() {
    const std::uint8_t control = byte();
    Ray r;
    r.origin = vec3();
    r.dir = vec3();
    r.tmin = (control & 1u) ? raw_double() : 0.0;
    r.tmax = (control & 2u) ? raw_double() : std::numeric_limits<double>::infinity();
    return r;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace raycert::fuzz
