#include "raycert/shapes/mesh_io.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "raycert/core/error.h"
#include "raycert/shapes/mesh_text_impl.h"

namespace raycert {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// ---------------------------------------------------------------------------------------
// Text: lines and their blank-separated tokens

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

// The lines of a text, numbered from 1; `comment` (if not 0) starts a comment to the end
// of the line.
class Lines {
 public:
  Lines(std::string_view text, char comment) : text_(text), comment_(comment) {}
  // The next line with a token (its tokens), or false at the end.
  bool next(std::vector<std::string_view>& tokens) {
    while (pos_ < text_.size()) {
      const std::size_t e = std::min(text_.find('\n', pos_), text_.size());
      std::string_view line = text_.substr(pos_, e - pos_);
      pos_ = e + 1;
      ++line_;
      if (comment_ != 0)
        if (const std::size_t c = line.find(comment_); c != std::string_view::npos) line = line.substr(0, c);
      tokens = split(line);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  [[nodiscard]] long line() const { return line_; }

 private:
  std::string_view text_;
  char comment_;
  std::size_t pos_ = 0;
  long line_ = 0;
};

bool equals_nocase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// Room for at most what `bytes` bytes can hold, so a huge declared count cannot exhaust memory.
std::size_t reserve_for(std::uint64_t declared, std::size_t bytes, std::size_t min_bytes_each) {
  return std::size_t(std::min<std::uint64_t>(declared, bytes / std::max<std::size_t>(min_bytes_each, 1) + 1));
}

Mesh finish(std::vector<Vec3d> vertices, std::vector<Tri> indices, DegeneratePolicy degenerate,
            const std::string& name, std::vector<std::uint32_t>& origin,
            const std::function<std::string(std::uint32_t)>& where_origin) {
  std::vector<std::uint32_t> dropped = detail::check_triangles(
      vertices, indices, degenerate, name, [&](std::size_t k) { return where_origin(origin[k]); });
  std::vector<std::uint32_t>().swap(origin);  // not resident while the BVH is built
  return detail::assemble_mesh(std::move(vertices), std::move(indices), std::move(dropped));
}

std::uint32_t clamp32(long n) { return std::uint32_t(std::min<long>(n, UINT32_MAX)); }

// ---------------------------------------------------------------------------------------
// OFF

Mesh off(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  Lines lines(bytes, '#');
  std::vector<std::string_view> tok;
  auto at = [&](long line) { return name + ":" + std::to_string(line); };
  auto fail = [&](const std::string& msg) -> void { throw InputError(at(lines.line()), msg); };
  if (!lines.next(tok)) throw InputError(name, "empty file (no OFF header)");
  const std::string_view head = tok[0];
  {
    std::string_view p = head;
    if (p.size() < 3 || p.substr(p.size() - 3) != "OFF") fail("expected the header 'OFF', got '" + detail::shown_token(head) + "'");
    p.remove_suffix(3);
    if (p.starts_with("ST")) p.remove_prefix(2);
    if (p.starts_with("C")) p.remove_prefix(1);
    if (p.starts_with("N")) p.remove_prefix(1);
    if (p.starts_with("4") || p.starts_with("n"))
      fail("'" + detail::shown_token(head) + "': 4-dimensional and n-dimensional OFF are not supported");
    if (!p.empty()) fail("expected the header 'OFF' (with the optional prefixes ST, C, N), got '" + detail::shown_token(head) + "'");
  }
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if (!counts.empty() && counts[0] == "BINARY") fail("binary OFF is not supported");
  if (counts.empty()) {
    if (!lines.next(tok)) throw InputError(name, "the file ends before the counts (vertices faces edges)");
    counts = tok;
  }
  long nv = 0, nf = 0, ne = 0;
  if (counts.size() < 2 || counts.size() > 3 || !detail::parse_long(counts[0], nv) || !detail::parse_long(counts[1], nf) ||
      (counts.size() == 3 && !detail::parse_long(counts[2], ne)) || nv < 0 || nf < 0 || ne < 0)
    fail("expected the counts 'vertices faces edges' (integers ≥ 0)");
  if (nv > long(UINT32_MAX)) fail("more than 2^32 - 1 vertices");
  std::vector<Vec3d> vs;
  vs.reserve(reserve_for(std::uint64_t(nv), bytes.size(), 6));
  for (long i = 0; i < nv; ++i) {
    if (!lines.next(tok))
      throw InputError(name, "the file ends after " + std::to_string(i) + " of the " + std::to_string(nv) +
                                 " vertices the header declares");
    if (tok.size() < 3) fail("vertex " + std::to_string(i) + ": expected x y z, got " + std::to_string(tok.size()) + " values");
    Vec3d v;
    for (std::size_t c = 0; c < tok.size(); ++c) {
      double x = 0;
      if (!detail::parse_double(tok[c], x)) fail("vertex " + std::to_string(i) + ": malformed number '" + detail::shown_token(tok[c]) + "'");
      if (c < 3) {
        if (!std::isfinite(x)) fail("vertex " + std::to_string(i) + ": coordinate " + std::to_string(c) + " is not finite");
        v[int(c)] = x;
      }
    }
    vs.push_back(v);
  }
  std::vector<Tri> tris;
  std::vector<std::uint32_t> line_of;
  tris.reserve(reserve_for(std::uint64_t(nf), bytes.size(), 8));
  for (long f = 0; f < nf; ++f) {
    if (!lines.next(tok))
      throw InputError(name, "the file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
                                 " faces the header declares");
    const std::string fs = "face " + std::to_string(f) + ": ";
    long n = 0;
    if (!detail::parse_long(tok[0], n) || n < 0) fail(fs + "expected its vertex count, got '" + detail::shown_token(tok[0]) + "'");
    if (n < 3) fail(fs + "a face needs at least 3 vertices, got " + std::to_string(n));
    if (long(tok.size()) < n + 1)
      fail(fs + "declares " + std::to_string(n) + " vertices, the line has " + std::to_string(tok.size() - 1));
    std::vector<std::uint32_t> face;
    for (long m = 1; m <= n; ++m) {
      long ix = 0;
      if (!detail::parse_long(tok[std::size_t(m)], ix)) fail(fs + "malformed vertex index '" + detail::shown_token(tok[std::size_t(m)]) + "'");
      if (ix < 0 || ix >= nv)
        fail(fs + "vertex index " + std::to_string(ix) + " out of range (" + std::to_string(nv) + " vertices)");
      face.push_back(std::uint32_t(ix));
    }
    for (std::size_t c = std::size_t(n) + 1; c < tok.size(); ++c) {  // a colour
      double x = 0;
      if (!detail::parse_double(tok[c], x)) fail(fs + "malformed number '" + detail::shown_token(tok[c]) + "' after the vertex indices");
    }
    for (std::size_t m = 1; m + 1 < face.size(); ++m) {
      tris.push_back({face[0], face[m], face[m + 1]});
      line_of.push_back(clamp32(lines.line()));
    }
  }
  if (lines.next(tok))
    fail("unexpected content after the " + std::to_string(nf) + " faces the header declares ('" + detail::shown_token(tok[0]) + "')");
  return finish(std::move(vs), std::move(tris), degenerate, name, line_of, [&](std::uint32_t l) { return at(l); });
}

// ---------------------------------------------------------------------------------------
// PLY

enum class PlyType : unsigned char { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<PlyType> ply_type(std::string_view s) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},  {"uint8", PlyType::u8},
      {"short", PlyType::i16},  {"int16", PlyType::i16},   {"ushort", PlyType::u16}, {"uint16", PlyType::u16},
      {"int", PlyType::i32},    {"int32", PlyType::i32},   {"uint", PlyType::u32},  {"uint32", PlyType::u32},
      {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64}, {"float64", PlyType::f64}};
  for (const auto& [n, t] : names)
    if (s == n) return t;
  return std::nullopt;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}

bool ply_integer(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count{}, value{};  // count: a list's length type
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

enum class PlyFormat : unsigned char { ascii, little, big };

// The values of a PLY body, one at a time, each as a double (every PLY scalar type is
// exactly a double).
class PlyValues {
 public:
  PlyValues(std::string_view body, std::size_t body_offset, long body_line, PlyFormat f, const std::string& name)
      : body_(body), offset_(body_offset), lines_(body, 0), format_(f), name_(name), line_(body_line) {}

  // `what()`: "vertex 17, property 'y'" for messages (built only for one).
  template <class What>
  double read(PlyType t, const What& what) {
    if (format_ == PlyFormat::ascii) return read_text(t, what);
    const std::size_t n = ply_size(t);
    if (body_.size() - pos_ < n)
      throw InputError(name_, "truncated at byte " + std::to_string(offset_ + body_.size()) + ": " + what() + " needs " +
                                  std::to_string(n) + " bytes at byte " + std::to_string(offset_ + pos_));
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if ((format_ == PlyFormat::big) == (std::endian::native == std::endian::little)) std::reverse(b, b + n);
    switch (t) {
      case PlyType::i8: return double(std::int8_t(b[0]));
      case PlyType::u8: return double(b[0]);
      case PlyType::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::f32: { float v; std::memcpy(&v, b, 4); return double(v); }  // exact
      case PlyType::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
  // After the last element: nothing may remain.
  void expect_end() {
    if (format_ != PlyFormat::ascii) {
      if (pos_ != body_.size())
        throw InputError(name_, std::to_string(body_.size() - pos_) + " bytes after the last element (at byte " +
                                    std::to_string(offset_ + pos_) + ")");
      return;
    }
    if (next_ < tokens_.size() || lines_.next(tokens_))
      throw InputError(here(), "unexpected content after the last element ('" +
                                   detail::shown_token(tokens_[next_ < tokens_.size() ? next_ : 0]) + "')");
  }
  // Where the reader is, for an element's message: the line in ASCII, the file in binary.
  [[nodiscard]] std::string here() const {
    return format_ == PlyFormat::ascii ? name_ + ":" + std::to_string(line_ + lines_.line() - 1) : name_;
  }

 private:
  template <class What>
  double read_text(PlyType t, const What& what) {
    if (next_ == tokens_.size()) {
      if (!lines_.next(tokens_)) throw InputError(name_, "the file ends in " + what());
      next_ = 0;
    }
    const std::string_view tok = tokens_[next_++];
    double v = 0;
    if (ply_integer(t)) {
      long n = 0;
      if (!detail::parse_long(tok, n)) throw InputError(here(), what() + ": expected an integer, got '" + detail::shown_token(tok) + "'");
      const auto [lo, hi] = range(t);
      if (n < lo || n > hi)
        throw InputError(here(), what() + ": " + std::string(tok) + " is out of the range of its type");
      return double(n);
    }
    if (!detail::parse_double(tok, v)) throw InputError(here(), what() + ": malformed number '" + detail::shown_token(tok) + "'");
    return v;  // strtod's double, never rounded through float (a float property too)
  }
  static std::pair<long, long> range(PlyType t) {
    switch (t) {
      case PlyType::i8: return {-128, 127};
      case PlyType::u8: return {0, 255};
      case PlyType::i16: return {-32768, 32767};
      case PlyType::u16: return {0, 65535};
      case PlyType::i32: return {INT32_MIN, INT32_MAX};
      default: return {0, long(UINT32_MAX)};
    }
  }

  std::string_view body_;
  std::size_t offset_, pos_ = 0;
  Lines lines_;
  std::vector<std::string_view> tokens_;
  std::size_t next_ = 0;
  PlyFormat format_;
  const std::string& name_;
  long line_;  // the body's first line
};

Mesh ply(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  // header: lines up to end_header
  std::size_t pos = 0;
  long line = 0;
  auto next_line = [&](std::string_view& out) {
    if (pos >= bytes.size()) return false;
    const std::size_t e = std::min(bytes.find('\n', pos), bytes.size());
    out = bytes.substr(pos, e - pos);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos = std::min(e + 1, bytes.size());
    ++line;
    return true;
  };
  auto fail = [&](const std::string& msg) -> void { throw InputError(name + ":" + std::to_string(line), msg); };
  std::string_view l;
  if (!next_line(l) || l != "ply") throw InputError(name + ":1", "expected 'ply' (not a PLY file)");
  std::optional<PlyFormat> format;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (!ended && next_line(l)) {
    const auto t = split(l);
    if (t.empty()) continue;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() != 3) fail("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (t[1] == "ascii") format = PlyFormat::ascii;
      else if (t[1] == "binary_little_endian") format = PlyFormat::little;
      else if (t[1] == "binary_big_endian") format = PlyFormat::big;
      else fail("unknown format '" + detail::shown_token(t[1]) + "'");
      if (t[2] != "1.0") fail("unsupported PLY version '" + detail::shown_token(t[2]) + "' (1.0 is)");
    } else if (t[0] == "element") {
      long n = 0;
      if (t.size() != 3 || !detail::parse_long(t[2], n) || n < 0) fail("expected 'element <name> <count>'");
      for (const PlyElement& e : elements)
        if (e.name == t[1]) fail("element '" + detail::shown_token(t[1]) + "' declared twice");
      elements.push_back({std::string(t[1]), std::uint64_t(n), {}});
    } else if (t[0] == "property") {
      if (elements.empty()) fail("a property before any element");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        const auto c = ply_type(t[2]), v = ply_type(t[3]);
        if (!c || !ply_integer(*c)) fail("a list's length type must be an integer type, got '" + detail::shown_token(t[2]) + "'");
        if (!v) fail("unknown property type '" + detail::shown_token(t[3]) + "'");
        p = {std::string(t[4]), true, *c, *v};
      } else if (t.size() == 3) {
        const auto v = ply_type(t[1]);
        if (!v) fail("unknown property type '" + detail::shown_token(t[1]) + "'");
        p = {std::string(t[2]), false, {}, *v};
      } else {
        fail("expected 'property <type> <name>' or 'property list <type> <type> <name>'");
      }
      elements.back().props.push_back(p);
    } else if (t[0] == "end_header") {
      ended = true;
    } else {
      fail("unknown header line '" + detail::shown_token(t[0]) + "'");
    }
  }
  if (!ended) throw InputError(name, "the header has no end_header");
  if (!format) throw InputError(name, "the header has no format line");
  // the vertex and face elements and their properties
  const PlyElement* ve = nullptr;
  const PlyElement* fe = nullptr;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") ve = &e;
    if (e.name == "face") fe = &e;
  }
  if (!ve) throw InputError(name, "no element 'vertex'");
  if (!fe) throw InputError(name, "no element 'face' (a point cloud has no triangles)");
  if (ve->count > UINT32_MAX) throw InputError(name, "more than 2^32 - 1 vertices");
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < ve->props.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (ve->props[i].name == std::string(1, char('x' + c))) {
        if (ve->props[i].list) throw InputError(name, "vertex property '" + ve->props[i].name + "' is a list");
        xyz[c] = int(i);
      }
  for (int c = 0; c < 3; ++c)
    if (xyz[c] < 0) throw InputError(name, std::string("the vertex element has no property '") + char('x' + c) + "'");
  int fi = -1;
  for (std::size_t i = 0; i < fe->props.size(); ++i)
    if (fe->props[i].name == "vertex_indices" || fe->props[i].name == "vertex_index") {
      if (fi >= 0) throw InputError(name, "the face element has both vertex_indices and vertex_index");
      fi = int(i);
    }
  if (fi < 0) throw InputError(name, "the face element has no list property 'vertex_indices'");
  if (!fe->props[std::size_t(fi)].list || !ply_integer(fe->props[std::size_t(fi)].value))
    throw InputError(name, "the face property '" + fe->props[std::size_t(fi)].name + "' must be a list of integers");

  PlyValues in(bytes.substr(pos), pos, line + 1, *format, name);
  std::vector<Vec3d> vs;
  vs.reserve(reserve_for(ve->count, bytes.size() - pos, 6));
  std::vector<Tri> tris;
  std::vector<std::uint32_t> face_of;
  std::vector<std::uint32_t> face;
  for (const PlyElement& e : elements) {
    const bool is_v = &e == ve, is_f = &e == fe;
    for (std::uint64_t k = 0; k < e.count; ++k) {
      auto el = [&] { return e.name + " " + std::to_string(k); };
      Vec3d v;
      face.clear();
      for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
        const PlyProperty& p = e.props[pi];
        auto what = [&] { return el() + ", property '" + p.name + "'"; };
        if (!p.list) {
          const double x = in.read(p.value, what);
          if (is_v)
            for (int c = 0; c < 3; ++c)
              if (int(pi) == xyz[c]) {
                if (!std::isfinite(x)) throw InputError(in.here(), el() + ": coordinate " + std::to_string(c) + " is not finite");
                v[c] = x;
              }
          continue;
        }
        const double n = in.read(p.count, [&] { return what() + " (its length)"; });
        if (n < 0) throw InputError(in.here(), what() + ": negative list length " + std::to_string(long(n)));
        const bool indices = is_f && int(pi) == fi;
        if (indices && n < 3) throw InputError(in.here(), el() + ": a face needs at least 3 vertices, got " + std::to_string(long(n)));
        for (long m = 0; m < long(n); ++m) {
          const double x = in.read(p.value, [&] { return what() + " (item " + std::to_string(m) + ")"; });
          if (!indices) continue;
          if (x < 0 || x >= double(ve->count))
            throw InputError(in.here(), el() + ": vertex index " + std::to_string(long(x)) + " out of range (" +
                                            std::to_string(ve->count) + " vertices)");
          face.push_back(std::uint32_t(x));
        }
      }
      if (is_v) vs.push_back(v);
      if (is_f) {
        if (k > UINT32_MAX) throw InputError(name, "more than 2^32 - 1 faces");
        for (std::size_t m = 1; m + 1 < face.size(); ++m) {
          tris.push_back({face[0], face[m], face[m + 1]});
          face_of.push_back(std::uint32_t(k));
        }
      }
    }
  }
  in.expect_end();
  return finish(std::move(vs), std::move(tris), degenerate, name, face_of,
                [&](std::uint32_t f) { return name + ": face " + std::to_string(f); });
}

// ---------------------------------------------------------------------------------------
// STL

// Corners equal as points share a vertex (−0 and +0 are one point).
class Welder {
 public:
  std::uint32_t at(Vec3d p) {
    for (int i = 0; i < 3; ++i)
      if (p[i] == 0) p[i] = 0;  // −0 → +0
    auto [it, added] = index_.try_emplace(Key{p.x, p.y, p.z}, std::uint32_t(vertices.size()));
    if (added) vertices.push_back(p);
    return it->second;
  }
  std::vector<Vec3d> vertices;

 private:
  struct Key {
    double x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (double d : {k.x, k.y, k.z}) h = (h ^ std::bit_cast<std::uint64_t>(d)) * 0xff51afd7ed558ccdULL;
      return std::size_t(h ^ (h >> 32));
    }
  };
  std::unordered_map<Key, std::uint32_t, Hash> index_;
};

std::uint32_t le32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(p[i]);
  return v;
}

Mesh stl_binary(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  const std::uint32_t n = le32(bytes.data() + 80);
  Welder w;
  std::vector<Tri> tris;
  tris.reserve(n);
  std::vector<std::uint32_t> facet;
  facet.reserve(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    const char* rec = bytes.data() + 84 + 50 * std::size_t(k);
    Tri t{};
    for (int c = 0; c < 3; ++c) {
      Vec3d p;
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t u = le32(rec + 12 + 12 * c + 4 * i);
        const double x = double(std::bit_cast<float>(u));  // exact
        if (!std::isfinite(x))
          throw InputError(name, "facet " + std::to_string(k) + " (byte " + std::to_string(84 + 50 * std::size_t(k)) +
                                     "): vertex " + std::to_string(c) + " coordinate " + std::to_string(i) +
                                     " is not finite");
        p[i] = x;
      }
      t[std::size_t(c)] = w.at(p);
    }
    tris.push_back(t);
    facet.push_back(k);
  }
  return finish(std::move(w.vertices), std::move(tris), degenerate, name, facet, [&](std::uint32_t k) {
    return name + ": facet " + std::to_string(k) + " (byte " + std::to_string(84 + 50 * std::size_t(k)) + ")";
  });
}

Mesh stl_ascii(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  Lines lines(bytes, 0);
  std::vector<std::string_view> tok;
  auto at = [&](long l) { return name + ":" + std::to_string(l); };
  auto fail = [&](const std::string& msg) -> void { throw InputError(at(lines.line()), msg); };
  auto is = [&](std::string_view k) { return equals_nocase(tok[0], k); };
  auto expect = [&](std::string_view k, const char* context) {
    if (!lines.next(tok)) throw InputError(name, std::string("the file ends ") + context + " (expected '" + std::string(k) + "')");
    if (!is(k)) fail("expected '" + std::string(k) + "', got '" + detail::shown_token(tok[0]) + "'");
  };
  Welder w;
  std::vector<Tri> tris;
  std::vector<std::uint32_t> line_of;
  bool any_solid = false;
  while (lines.next(tok)) {
    if (!is("solid")) fail("expected 'solid', got '" + detail::shown_token(tok[0]) + "'");
    any_solid = true;
    for (;;) {
      if (!lines.next(tok)) throw InputError(name, "the file ends inside a solid (no 'endsolid')");
      if (is("endsolid")) break;
      if (!is("facet")) fail("expected 'facet' or 'endsolid', got '" + detail::shown_token(tok[0]) + "'");
      const long facet_line = lines.line();
      if (tok.size() != 5 || !equals_nocase(tok[1], "normal")) fail("expected 'facet normal nx ny nz'");
      for (int i = 2; i < 5; ++i) {
        double x = 0;
        if (!detail::parse_double(tok[std::size_t(i)], x)) fail("malformed number '" + detail::shown_token(tok[std::size_t(i)]) + "'");
      }
      expect("outer", "inside a facet");
      if (tok.size() != 2 || !equals_nocase(tok[1], "loop")) fail("expected 'outer loop'");
      std::vector<std::uint32_t> loop;
      for (;;) {
        if (!lines.next(tok)) throw InputError(name, "the file ends inside a facet's loop (no 'endloop')");
        if (is("endloop")) break;
        if (!is("vertex")) fail("expected 'vertex' or 'endloop', got '" + detail::shown_token(tok[0]) + "'");
        if (tok.size() != 4) fail("expected 'vertex x y z'");
        Vec3d p;
        for (int i = 0; i < 3; ++i) {
          double x = 0;
          if (!detail::parse_double(tok[std::size_t(i) + 1], x)) fail("malformed number '" + detail::shown_token(tok[std::size_t(i) + 1]) + "'");
          if (!std::isfinite(x)) fail("vertex coordinate " + std::to_string(i) + " is not finite");
          p[i] = x;
        }
        if (w.vertices.size() == UINT32_MAX) fail("more than 2^32 - 1 vertices");
        loop.push_back(w.at(p));
      }
      if (loop.size() < 3) fail("a facet needs at least 3 vertices, got " + std::to_string(loop.size()));
      expect("endfacet", "inside a facet");
      for (std::size_t m = 1; m + 1 < loop.size(); ++m) {
        tris.push_back({loop[0], loop[m], loop[m + 1]});
        line_of.push_back(clamp32(facet_line));
      }
    }
  }
  if (!any_solid) throw InputError(name, "empty file (no 'solid')");
  return finish(std::move(w.vertices), std::move(tris), degenerate, name, line_of,
                [&](std::uint32_t l) { return at(l); });
}

}  // namespace

std::optional<MeshFormat> mesh_format_of(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return std::nullopt;
  const std::string_view ext = std::string_view(path).substr(dot + 1);
  if (equals_nocase(ext, "obj")) return MeshFormat::obj;
  if (equals_nocase(ext, "off")) return MeshFormat::off;
  if (equals_nocase(ext, "ply")) return MeshFormat::ply;
  if (equals_nocase(ext, "stl")) return MeshFormat::stl;
  return std::nullopt;
}

Mesh parse_off(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  return off(bytes, name, degenerate);
}

Mesh parse_ply(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  return ply(bytes, name, degenerate);
}

Mesh parse_stl(std::string_view bytes, const std::string& name, DegeneratePolicy degenerate) {
  const std::size_t size = bytes.size();
  if (size >= 84) {
    const std::uint64_t n = le32(bytes.data() + 80), want = 84 + 50 * n;
    if (want == size) return stl_binary(bytes, name, degenerate);
    // ASCII: begins with "solid" and has no NUL byte in its first 84 (a binary header may
    // begin with "solid" too; its count is then wrong)
    std::size_t i = 0;
    while (i < size && is_blank(bytes[i])) ++i;
    const bool text = bytes.substr(i, 5) == "solid" && bytes.substr(0, 84).find('\0') == std::string_view::npos;
    if (text) return stl_ascii(bytes, name, degenerate);
    if (size < want)
      throw InputError(name, "truncated at byte " + std::to_string(size) + ": the binary STL header declares " +
                                 std::to_string(n) + " triangles, which need 84 + 50·" + std::to_string(n) + " = " +
                                 std::to_string(want) + " bytes");
    throw InputError(name, "the binary STL header declares " + std::to_string(n) + " triangles (84 + 50·" +
                               std::to_string(n) + " = " + std::to_string(want) + " bytes), the file has " +
                               std::to_string(size) + " bytes");
  }
  std::size_t i = 0;
  while (i < size && is_blank(bytes[i])) ++i;
  if (bytes.substr(i, 5) == "solid") return stl_ascii(bytes, name, degenerate);
  throw InputError(name, "truncated at byte " + std::to_string(size) +
                             ": a binary STL needs an 84-byte header (and the file does not begin with 'solid')");
}

Mesh read_mesh_file(const std::string& path, DegeneratePolicy degenerate) {
  const auto f = mesh_format_of(path);
  if (!f) throw InputError(path, "unknown mesh format (the extension must be .obj, .off, .ply or .stl)");
  if (*f == MeshFormat::obj) return read_obj(path, degenerate);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");
  switch (*f) {
    case MeshFormat::off: return parse_off(bytes, path, degenerate);
    case MeshFormat::ply: return parse_ply(bytes, path, degenerate);
    default: return parse_stl(bytes, path, degenerate);
  }
}

}  // namespace raycert
