// The other tracer's answers, as raycert validate reads them (docs/validate.md):
//   hits CSV     the hits file of docs/formats.md: a header naming `ray`, `hit`, `t` and
//                any of object, prim, px,py,pz, nx,ny,nz, u,v (in any order); empty fields
//                are not judged;
//   embree       binary records in the order of the rays file: Embree 3's RTCRayHit
//                (80 bytes, float32) or its float64 twin (144 bytes, the same fields as
//                doubles; layout in docs/validate.md). geomID is the scene's object index,
//                RTC_INVALID_GEOMETRY_ID (0xFFFFFFFF) a miss, tfar the hit's t, Ng the
//                normal, primID the triangle of a mesh, u, v its barycentrics.
// A row or record that cannot be read is returned as malformed (no claim) with its
// position; only a header that cannot be read is an InputError: every ray gets a verdict.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "raycert/validate/validate.h"

namespace raycert::validation {

struct ClaimRow {
  std::string ray;              // the ray id (CSV); empty for a binary record
  long line = 0;                // CSV line (the header is line 1), or binary record index
  std::optional<Claim> claim;   // none: malformed
  std::string error;            // where and why: "hits.csv:7: t: not a number 'x'"
  std::optional<Ray> record_ray;  // embree: the ray stored in the record (org, dir, tnear)
};

class HitsCsvReader {
 public:
  // Reads and checks the header (InputError on a missing or unknown column).
  HitsCsvReader(std::istream& in, std::string filename, const Judge& judge);
  // false at the end of the file; a malformed row comes back with claim = none.
  [[nodiscard]] bool next(ClaimRow& row);

 private:
  enum Col { ray, hit, t, object, prim, px, py, pz, nx, ny, nz, u, v, ncols };
  std::istream& in_;
  std::string file_;
  const Judge& judge_;
  long line_ = 0;
  int col_[ncols];  // field index of each column, −1 if absent
  std::size_t nfields_ = 0;
  std::string buf_;
  std::vector<std::string> fields_;
};

class EmbreeHitsReader {
 public:
  static constexpr std::size_t record_size_float32 = 80, record_size_float64 = 144;
  EmbreeHitsReader(std::istream& in, std::string filename, Precision p, const Judge& judge);
  [[nodiscard]] bool next(ClaimRow& row);
  [[nodiscard]] std::size_t record_size() const { return size_; }

 private:
  std::istream& in_;
  std::string file_;
  Precision precision_;
  const Judge& judge_;
  std::size_t size_;
  long index_ = 0;
  std::vector<unsigned char> rec_;
};

}  // namespace raycert::validation
