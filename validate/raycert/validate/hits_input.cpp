#include "raycert/validate/hits_input.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <string_view>

#include "raycert/core/error.h"

namespace raycert::validation {

namespace {

constexpr std::string_view column_names[] = {"ray", "hit", "t", "object", "prim", "px", "py",
                                             "pz",  "nx",  "ny", "nz", "u", "v"};

// Thrown inside a row: the column and the message, caught into ClaimRow::error.
struct RowError {
  std::string column, message;
};

}  // namespace

HitsCsvReader::HitsCsvReader(std::istream& in, std::string filename, const Judge& judge)
    : in_(in), file_(std::move(filename)), judge_(judge) {
  for (int& c : col_) c = -1;
  const auto fail = [&](const std::string& m) { throw InputError(file_ + ":1", m); };
  if (!std::getline(in_, buf_)) fail("empty file; expected a header such as 'ray,hit,t,object,prim,px,py,pz,nx,ny,nz,u,v'");
  line_ = 1;
  if (!buf_.empty() && buf_.back() == '\r') buf_.pop_back();
  if (buf_.rfind("\xEF\xBB\xBF", 0) == 0) buf_.erase(0, 3);
  if (const std::string e = split_csv_row(buf_, fields_, nfields_); !e.empty()) fail("header: " + e);
  for (std::size_t i = 0; i < nfields_; ++i) {
    int k = 0;
    while (k < ncols && column_names[k] != fields_[i]) ++k;
    if (k == ncols) fail("header: unknown column '" + shown_text(fields_[i]) + "' (the hits file has ray,hit,t,object,prim,px,py,pz,nx,ny,nz,u,v)");
    if (col_[k] >= 0) fail("header: column '" + fields_[i] + "' twice");
    col_[k] = int(i);
  }
  for (int k : {int(ray), int(hit), int(t)})
    if (col_[k] < 0) fail("header: missing column '" + std::string(column_names[k]) + "'");
  for (auto [a, b] : {std::pair{px, pz}, std::pair{nx, nz}, std::pair{u, v}})
    for (int k = a; k <= b; ++k)
      if ((col_[k] < 0) != (col_[a] < 0))
        fail("header: columns " + std::string(column_names[a]) + " … " + std::string(column_names[b]) + " go together");
}

bool HitsCsvReader::next(ClaimRow& row) {
  // blank lines (a trailing newline or two) carry no row
  do {
    if (!std::getline(in_, buf_)) {
      if (in_.bad()) throw InputError(file_, "read error");
      return false;
    }
    ++line_;
    if (!buf_.empty() && buf_.back() == '\r') buf_.pop_back();
  } while (buf_.empty());
  row = ClaimRow{};
  row.line = line_;
  const auto field = [&](Col c) -> const std::string& {
    static const std::string none;
    return col_[c] >= 0 ? fields_[std::size_t(col_[c])] : none;
  };
  try {
    std::size_t count = 0;
    if (const std::string e = split_csv_row(buf_, fields_, count); !e.empty()) throw RowError{"", e};
    if (count > std::size_t(col_[ray])) row.ray = fields_[std::size_t(col_[ray])];
    if (count != nfields_)
      throw RowError{"", "expected " + std::to_string(nfields_) + " fields, got " + std::to_string(count)};
    if (row.ray.empty()) throw RowError{"ray", "empty ray id"};
    Claim c;
    const std::string& h = field(hit);
    if (h == "0") c.hit = false;
    else if (h == "1") c.hit = true;
    else if (h == "u") throw RowError{"hit", "'u' (raycert's undecided root of an implicit surface) is no claim to judge"};
    else throw RowError{"hit", "expected 0 or 1, got '" + shown_text(h) + "'"};
    const auto number = [&](Col k) {
      double x = 0;
      if (const std::string e = read_csv_number(field(k), x); !e.empty()) throw RowError{std::string(column_names[k]), e};
      if (!std::isfinite(x)) throw RowError{std::string(column_names[k]), "not finite '" + shown_text(field(k)) + "'"};
      return x;
    };
    // a group of columns: all empty (not given) or all numbers
    const auto group = [&](Col a, Col b) {
      int given = 0;
      for (int k = a; k <= b; ++k) given += col_[k] >= 0 && !field(Col(k)).empty();
      if (given == 0) return false;
      if (given != b - a + 1)
        throw RowError{std::string(column_names[a]) + "…" + std::string(column_names[b]), "some given, some empty"};
      return true;
    };
    if (c.hit) {
      c.t = number(t);
      if (!field(object).empty()) {
        c.object = judge_.object_index(field(object));
        if (!c.object) throw RowError{"object", "'" + shown_text(field(object)) + "' is not in the scene"};
      }
      if (!field(prim).empty()) {
        const std::string& s = field(prim);
        char* end = nullptr;
        errno = 0;
        const long long p = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || s[0] == '-' || s[0] == '+' || end != s.c_str() + s.size() || errno == ERANGE)
          throw RowError{"prim", "expected a whole number ≥ 0, got '" + shown_text(s) + "'"};
        const Scene& sc = judge_.scene();
        const std::size_t obj = c.object.value_or(0);
        if ((c.object || sc.objects.size() == 1) && !sc.objects[obj].is_csg())
          if (const auto* m = std::get_if<Mesh>(&sc.objects[obj].shape); m && std::size_t(p) >= m->triangle_count())
            throw RowError{"prim", std::to_string(p) + " out of range (the mesh has " +
                                       std::to_string(m->triangle_count()) + " triangles)"};
        c.prim = long(p);
      }
      if (group(px, pz)) c.point = Vec3d{number(px), number(py), number(pz)};
      if (group(nx, nz)) c.normal = Vec3d{number(nx), number(ny), number(nz)};
      if (group(u, v)) c.uv = std::array<double, 2>{number(u), number(v)};
    }
    row.claim = c;
  } catch (const RowError& e) {
    row.error = file_ + ":" + std::to_string(line_) + (e.column.empty() ? "" : ": " + e.column) + ": " + e.message;
  }
  return true;
}

EmbreeHitsReader::EmbreeHitsReader(std::istream& in, std::string filename, Precision p, const Judge& judge)
    : in_(in), file_(std::move(filename)), precision_(p), judge_(judge),
      size_(p == Precision::float32 ? record_size_float32 : record_size_float64), rec_(size_) {}

namespace {
template <class F>
F load(const unsigned char* p) {
  F x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
}  // namespace

bool EmbreeHitsReader::next(ClaimRow& row) {
  in_.read(reinterpret_cast<char*>(rec_.data()), std::streamsize(size_));
  const auto got = std::size_t(in_.gcount());
  if (got == 0) return false;
  row = ClaimRow{};
  row.line = index_;
  const std::size_t offset = std::size_t(index_) * size_;
  ++index_;
  const std::string where = file_ + ": record " + std::to_string(index_ - 1) + " (byte offset " + std::to_string(offset) + ")";
  if (got < size_) {
    row.error = where + ": truncated: " + std::to_string(got) + " of " + std::to_string(size_) + " bytes";
    return true;
  }
  // The fields of RTCRayHit, or of its float64 twin at the twin's offsets.
  const bool f32 = precision_ == Precision::float32;
  const unsigned char* r = rec_.data();
  const auto real = [&](std::size_t k32, std::size_t k64) {
    return f32 ? double(load<float>(r + k32)) : load<double>(r + k64);
  };
  const auto word = [&](std::size_t k32, std::size_t k64) { return load<std::uint32_t>(r + (f32 ? k32 : k64)); };
  Ray ray;
  ray.origin = {real(0, 0), real(4, 8), real(8, 16)};
  ray.tmin = real(12, 24);
  ray.dir = {real(16, 32), real(20, 40), real(24, 48)};
  const double tfar = real(32, 64);
  row.record_ray = ray;
  const Vec3d ng{real(48, 88), real(52, 96), real(56, 104)};
  const double u = real(60, 112), v = real(64, 120);
  const std::uint32_t prim = word(68, 128), geom = word(72, 132);
  Claim c;
  if (geom != 0xFFFFFFFFu) {
    const Scene& sc = judge_.scene();
    if (geom >= sc.objects.size()) {
      row.error = where + ": geomID " + std::to_string(geom) + " is not an object index (the scene has " +
                  std::to_string(sc.objects.size()) + ")";
      return true;
    }
    if (!std::isfinite(tfar)) {
      row.error = where + ": tfar of a hit is not finite";
      return true;
    }
    c.hit = true;
    c.t = tfar;
    c.object = geom;
    const Object& o = sc.objects[geom];
    const bool mesh = !o.is_csg() && std::holds_alternative<Mesh>(o.shape);
    const bool triangle = !o.is_csg() && std::holds_alternative<Triangle>(o.shape);
    if (mesh) {
      if (prim >= std::get<Mesh>(o.shape).triangle_count()) {
        row.error = where + ": primID " + std::to_string(prim) + " out of range (the mesh has " +
                    std::to_string(std::get<Mesh>(o.shape).triangle_count()) + " triangles)";
        return true;
      }
      c.prim = long(prim);
    }
    if (std::isfinite(ng.x) && std::isfinite(ng.y) && std::isfinite(ng.z) && !(ng.x == 0 && ng.y == 0 && ng.z == 0))
      c.normal = ng;
    // Embree's u, v are a triangle's barycentrics, ours too (X = V0 + u·(V1 − V0) + v·(V2 − V0))
    if ((mesh || triangle) && std::isfinite(u) && std::isfinite(v)) c.uv = std::array<double, 2>{u, v};
  }
  row.claim = c;
  return true;
}

}  // namespace raycert::validation
