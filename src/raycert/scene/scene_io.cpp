#include "raycert/scene/scene_io.h"

#include <cerrno>
#include <charconv>
#include <array>
#include <filesystem>
#include <iostream>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string_view>
#include <unordered_set>
#include <utility>

#include <nlohmann/json.hpp>

#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/scene/scene_index.h"
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/mesh_io.h"
#include "raycert/shapes/triangle.h"

namespace raycert {
namespace {

// ======================================================================================
// Shared helpers
// ======================================================================================

enum class NumberStatus { ok, invalid, out_of_range };

// A mesh file (OBJ, OFF, PLY, STL: shapes/mesh_io.h) in a precision: float32 rounds every
// vertex coordinate to the nearest float, and the rounded mesh is checked again (a
// triangle may collapse, and is dropped or refused by `degenerate`).
// `as_obj`: an OBJ file whatever its extension (the `obj` field), else by the extension.
Mesh read_mesh_in(const std::string& path, Precision precision, DegeneratePolicy degenerate, bool as_obj = false) {
  Mesh m = as_obj ? read_obj(path, degenerate) : read_mesh_file(path, degenerate);
  if (precision == Precision::float64) return m;
  for (Vec3d& v : m.vertices)
    for (int i = 0; i < 3; ++i) v[i] = double(to_float(v[i]));
  return make_mesh(std::move(m.vertices), std::move(m.indices), path + " (rounded to float32)", degenerate);
}

// The note of the triangles a mesh dropped, once, on stderr (DESIGN: a reported prim is
// always the file's index, so the user can find them).
void report_degenerate(const Mesh& m, const std::string& name) {
  if (const std::string r = degenerate_report(m, name); !r.empty()) std::cerr << "raycert: " << r << "\n";
}

// std::strtod on the whole of s (decimal, C99 hexfloat, inf, nan). No leading blanks:
// strtod would skip them, we do not. Overflow to ±inf is out_of_range; underflow to a
// subnormal or zero is the correctly rounded value and is accepted.
NumberStatus parse_double(const std::string& s, double& out) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return NumberStatus::invalid;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return NumberStatus::invalid;  // also catches embedded NULs
  if (errno == ERANGE && std::isinf(v)) return NumberStatus::out_of_range;
  out = v;
  return NumberStatus::ok;
}

// Text from a file, made safe to print inside quotes in a message: control and
// non-ASCII bytes escaped, long text cut.
std::string shown(std::string_view s) {
  constexpr std::size_t max_len = 60;
  std::string r;
  for (std::size_t i = 0; i < s.size() && i < max_len; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      r += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      r += "\\x";
      r += hex[c >> 4];
      r += hex[c & 15];
    }
  }
  if (s.size() > max_len) r += "...";
  return r;
}

// The message of an InputError without its "field: " prefix.
std::string bare_message(const InputError& e) {
  const std::string w = e.what();
  return w.size() >= e.field().size() + 2 ? w.substr(e.field().size() + 2) : w;
}

// ======================================================================================
// Scene: positions
// ======================================================================================

struct Pos {
  long line = 1;
  long col = 1;  // counts bytes
};

// Sits between the stream and nlohmann's lexer (through TrackingIterator). Every byte the
// lexer consumes passes through consume(), which advances line and column and notes where
// the latest tokens began. A SAX callback reads those notes: when nlohmann calls it, the
// lexer has just finished the token (and, after a number, read one byte of lookahead,
// which is never a byte of the number), so
//   start_object/start_array  began at the latest '{' or '['  (open_pos),
//   key/string                began at the latest opening '"' (string_pos),
//   number/true/false/null    began at the latest run of other bytes outside a string
//                             (bare_pos).
class Tracker {
 public:
  using traits = std::char_traits<char>;

  explicit Tracker(std::streambuf* sb) : sb_(sb) {}

  [[nodiscard]] int peek() const { return sb_->sgetc(); }
  [[nodiscard]] bool at_end() const { return peek() == traits::eof(); }

  void consume() {
    const int ci = sb_->sbumpc();
    if (ci == traits::eof()) return;
    const char c = traits::to_char_type(ci);
    const Pos here{line_, col_};
    prev_ = last_;
    last_ = here;
    ++count_;
    if (c == '\0' && !in_string_ && !nul_) nul_ = here;  // nlohmann takes NUL for the end
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    if (in_string_) {
      if (escape_) escape_ = false;
      else if (c == '\\') escape_ = true;
      else if (c == '"') in_string_ = false;
      return;
    }
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    const bool structural = c == '{' || c == '}' || c == '[' || c == ']' || c == ',' || c == ':';
    if (blank || structural || c == '"') {
      in_bare_ = false;
      if (c == '{' || c == '[') open_pos = here;
      if (c == '"') {
        in_string_ = true;
        string_pos = here;
      }
    } else if (!in_bare_) {
      in_bare_ = true;
      bare_pos = here;
      bare_first = c;
    }
  }

  // nlohmann reports an error at "the byte index of the last read character" (1-based;
  // the end of the input counts as one byte). The lexer is at most one byte behind us
  // (one byte of lookahead it gave back), so that byte is our last or second-last.
  [[nodiscard]] Pos position_of_byte(std::size_t index) const {
    if (index > count_) return Pos{line_, col_};  // the end of the input
    if (index + 1 == count_) return prev_;
    return last_;
  }

  // where a NUL byte outside a string was consumed (nlohmann's lexer stops there)
  [[nodiscard]] const std::optional<Pos>& nul() const { return nul_; }
  [[nodiscard]] Pos next_pos() const { return Pos{line_, col_}; }

  Pos open_pos, string_pos, bare_pos;
  char bare_first = 0;

 private:
  std::streambuf* sb_;
  long line_ = 1, col_ = 1;  // of the next byte
  Pos last_, prev_;          // of the last two bytes consumed
  std::size_t count_ = 0;    // bytes consumed
  bool in_string_ = false, escape_ = false, in_bare_ = false;
  std::optional<Pos> nul_;
};

// The input iterator nlohmann reads through: *it is the next byte, ++it consumes it.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  TrackingIterator() = default;  // the end
  explicit TrackingIterator(Tracker* t) : t_(t) {}

  char operator*() const { return Tracker::traits::to_char_type(t_->peek()); }
  TrackingIterator& operator++() {
    t_->consume();
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const TrackingIterator& a, const TrackingIterator& b) { return a.done() == b.done(); }
  friend bool operator!=(const TrackingIterator& a, const TrackingIterator& b) { return !(a == b); }

 private:
  [[nodiscard]] bool done() const { return t_ == nullptr || t_->at_end(); }
  Tracker* t_ = nullptr;
};

// ======================================================================================
// Scene: the positioned tree the SAX events build
// ======================================================================================

struct Member;

struct Node {
  enum class Kind : unsigned char { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  Pos pos;  // where the value begins
  bool boolean = false;
  double number = 0;
  std::string text;  // a string's value
  std::vector<Node> items;
  std::vector<Member> members;  // in file order
};

struct Member {
  std::string key;
  Pos key_pos;  // the key's opening quote
  Node value;
};

bool plain_key(std::string_view k) {
  if (k.empty()) return false;
  for (const char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Paths as in messages: objects[2].vertices[1]; odd keys as ["..."].
std::string key_path(const std::string& parent, std::string_view key) {
  if (!plain_key(key)) return parent + "[\"" + shown(key) + "\"]";
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}
std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string location(const std::string& file, Pos p) {
  return file + ":" + std::to_string(p.line) + ":" + std::to_string(p.col);
}

// field of the InputError: "file:line:col: path", or "file:line:col" at the root.
// A path longer than max_path (deep nesting) keeps its two ends.
std::string located_field(const std::string& file, Pos p, const std::string& path) {
  constexpr std::size_t max_path = 160, keep = 70;
  if (path.empty()) return location(file, p);
  if (path.size() <= max_path) return location(file, p) + ": " + path;
  return location(file, p) + ": " + path.substr(0, keep) + "..." + path.substr(path.size() - keep);
}

// Nested deeper than this is an error: it keeps the tree's recursive destructor shallow.
constexpr std::size_t max_depth = 256;

class TreeBuilder final : public nlohmann::json::json_sax_t {
 public:
  TreeBuilder(Tracker& t, const std::string& file) : tr_(t), file_(file) {}

  bool null() override {
    add(Node::Kind::null, tr_.bare_pos);
    return true;
  }
  bool boolean(bool b) override {
    Node* n = add(Node::Kind::boolean, tr_.bare_pos);
    n->boolean = b;
    return true;
  }
  // int64/uint64 → double rounds to nearest like strtod; only the sign of "-0" is lost
  // on the way, and the tracker still has the token's first byte.
  bool number_integer(number_integer_t v) override {
    return number(v == 0 && tr_.bare_first == '-' ? -0.0 : static_cast<double>(v));
  }
  bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return number(v); }
  bool string(string_t& s) override {
    Node* n = add(Node::Kind::string, tr_.string_pos);
    n->text = std::move(s);
    return true;
  }
  bool binary(binary_t&) override { return true; }  // never produced by the JSON parser

  bool start_object(std::size_t) override { return open(Node::Kind::object); }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override { return open(Node::Kind::array); }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }

  bool key(string_t& k) override {
    Frame& f = stack_.back();
    const Pos p = tr_.string_pos;
    if (!f.keys.insert(k).second) {
      Pos first;
      for (const Member& m : f.node->members)
        if (m.key == k) first = m.key_pos;
      return fail(p, key_path(path(false), k),
                  "duplicate key '" + shown(k) + "' (first at line " + std::to_string(first.line) + ", column " +
                      std::to_string(first.col) + ")");
    }
    f.node->members.push_back(Member{k, p, {}});
    f.pending = true;
    return true;
  }

  bool parse_error(std::size_t byte, const std::string&, const nlohmann::detail::exception& ex) override {
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    std::string msg = ex.what();
    if (!msg.empty() && msg[0] == '[') {
      const auto close = msg.find("] ");
      if (close != std::string::npos) msg.erase(0, close + 2);
    }
    if (msg.rfind("parse error", 0) == 0) {
      const auto colon = msg.find(": ");
      if (colon != std::string::npos) msg.erase(0, colon + 2);
    }
    // A whole token in the wrong place is reported where it begins; a token the lexer
    // rejects, at the byte where it went wrong.
    Pos p = tr_.position_of_byte(byte);
    if (msg.find("- unexpected string literal") != std::string::npos) p = tr_.string_pos;
    else if (msg.find("- unexpected number literal") != std::string::npos || msg.rfind("number overflow", 0) == 0 ||
             msg.find("- unexpected true literal") != std::string::npos ||
             msg.find("- unexpected false literal") != std::string::npos ||
             msg.find("- unexpected null literal") != std::string::npos)
      p = tr_.bare_pos;
    return fail(p, path(true), msg);
  }

  [[nodiscard]] bool failed() const { return failed_; }
  [[noreturn]] void rethrow() const { throw InputError(error_field_, error_msg_); }
  Node& root() { return root_; }

 private:
  struct Frame {
    Node* node;
    std::unordered_set<std::string> keys;  // objects only
    bool pending = false;                  // objects: a key was read, its value not yet
  };

  // The new node goes into the innermost open container. Pointers into a container's
  // vectors stay valid while it is on the stack: only the innermost one grows.
  Node* add(Node::Kind k, Pos p) {
    Node* n = nullptr;
    if (stack_.empty()) {
      n = &root_;
    } else if (Frame& f = stack_.back(); f.node->kind == Node::Kind::array) {
      n = &f.node->items.emplace_back();
    } else {
      n = &f.node->members.back().value;
      f.pending = false;
    }
    n->kind = k;
    n->pos = p;
    return n;
  }
  bool number(double d) {
    Node* n = add(Node::Kind::number, tr_.bare_pos);
    n->number = d;
    return true;
  }
  bool open(Node::Kind k) {
    if (stack_.size() >= max_depth)
      return fail(tr_.open_pos, path(true), "nested deeper than " + std::to_string(max_depth) + " levels");
    stack_.push_back(Frame{add(k, tr_.open_pos), {}, false});
    return true;
  }

  // The path of the innermost container; with `next`, of the value being read in it.
  [[nodiscard]] std::string path(bool next) const {
    std::string p;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      const bool innermost = i + 1 == stack_.size();
      if (innermost && !next) break;
      if (f.node->kind == Node::Kind::array) {
        const std::size_t n = f.node->items.size();
        p = index_path(p, innermost ? n : n - 1);
      } else if (!f.node->members.empty() && (!innermost || f.pending)) {
        p = key_path(p, f.node->members.back().key);
      }
    }
    return p;
  }

  bool fail(Pos p, const std::string& path, const std::string& msg) {
    failed_ = true;
    error_field_ = located_field(file_, p, path);
    error_msg_ = msg;
    return false;
  }

  Tracker& tr_;
  const std::string& file_;
  Node root_;
  std::vector<Frame> stack_;
  bool failed_ = false;
  std::string error_field_, error_msg_;
};

// ======================================================================================
// Scene: from the tree to objects
// ======================================================================================

// Types of DESIGN.md that this reader does not build yet.
constexpr std::string_view unsupported_types[] = {};
// Scene types that are not a registry shape of their own: read into one.
constexpr std::string_view alias_types[] = {"revolution_quadric"};

bool supported_type(const std::string& t) {
  bool known = t == "csg";
  for_each_shape([&](auto type) { known = known || t == ShapeTraits<typename decltype(type)::type>::name; });
  for (const auto a : alias_types) known = known || t == a;
  return known;
}

std::string supported_types() {
  std::string s = shape_names();
  for (const auto a : alias_types) s += ", " + std::string(a);
  s += ", csg";
  return s;
}

std::string describe(const Node& n) {
  switch (n.kind) {
    case Node::Kind::null: return "null";
    case Node::Kind::boolean: return n.boolean ? "true" : "false";
    case Node::Kind::number: return "a number";
    case Node::Kind::string: return "the string \"" + shown(n.text) + "\"";
    case Node::Kind::array: return "an array of " + std::to_string(n.items.size());
    case Node::Kind::object: return "an object";
  }
  return "?";
}

// A string standing for a number: C99 hexfloat, or inf/infinity/nan, with optional sign.
bool numeric_string(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::string_view rest = s.substr(i);
  auto starts_nocase = [&](std::string_view word) {
    if (rest.size() < word.size()) return false;
    for (std::size_t k = 0; k < word.size(); ++k)
      if (std::tolower(static_cast<unsigned char>(rest[k])) != word[k]) return false;
    return true;
  };
  return starts_nocase("0x") || starts_nocase("inf") || starts_nocase("nan");
}

class SceneReader {
 public:
  SceneReader(const std::string& file, const ShapeCheck& check, Precision precision)
      : file_(file), check_(check), float32_(precision == Precision::float32) {}

  Scene read(const Node& root) {
    if (root.kind != Node::Kind::object)
      fail(root.pos, "", "expected a scene object {\"raycert_scene\": 1, \"objects\": [...]}, got " + describe(root));
    only_fields(root, "", {"raycert_scene", "objects"}, "a scene");
    const Member* version = find(root, "raycert_scene");
    if (!version) fail(root.pos, "", "missing field 'raycert_scene' (not a raycert scene file?)");
    if (version->value.kind != Node::Kind::number)
      fail(version->value.pos, "raycert_scene", "expected the format version 1, got " + describe(version->value));
    if (version->value.number != 1)
      fail(version->value.pos, "raycert_scene",
           "unsupported format version " + format_double(version->value.number) + " (this raycert reads version 1)");
    const Member* objects = find(root, "objects");
    if (!objects) fail(root.pos, "", "missing field 'objects'");
    if (objects->value.kind != Node::Kind::array)
      fail(objects->value.pos, "objects", "expected an array of objects, got " + describe(objects->value));

    Scene scene;
    const auto& items = objects->value.items;
    scene.objects.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = index_path("objects", i);
      const Node& n = items[i];
      if (n.kind != Node::Kind::object) fail(n.pos, path, "expected an object, got " + describe(n));
      scene.objects.push_back(object(n, path, object_id(n, path), 0));
    }
    scene.files = std::move(files_);
    if (scene.objects.size() >= scene_index_min_objects) index_scene(scene);
    return scene;
  }

 private:
  [[noreturn]] void fail(Pos p, const std::string& path, const std::string& msg) const {
    throw InputError(located_field(file_, p, path), msg);
  }

  static const Member* find(const Node& obj, std::string_view key) {
    for (const Member& m : obj.members)
      if (m.key == key) return &m;
    return nullptr;
  }

  void only_fields(const Node& obj, const std::string& path, std::initializer_list<std::string_view> allowed,
                   const std::string& what) const {
    for (const Member& m : obj.members) {
      bool ok = false;
      for (const auto a : allowed) ok = ok || m.key == a;
      if (ok) continue;
      std::string list;
      for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(m.key_pos, key_path(path, m.key), "unknown field '" + shown(m.key) + "' in " + what + " (fields: " + list + ")");
    }
  }

  const Node& field(const Node& obj, const std::string& path, std::string_view key) const {
    const Member* m = find(obj, key);
    if (!m) fail(obj.pos, path, "missing field '" + std::string(key) + "'");
    return m->value;
  }

  const Node& string_field(const Node& obj, const std::string& path, std::string_view key) const {
    const Node& n = field(obj, path, key);
    if (n.kind != Node::Kind::string) fail(n.pos, key_path(path, key), "expected a string, got " + describe(n));
    return n;
  }

  double number(const Node& n, const std::string& path) const {
    const double v = number_as_written(n, path);
    return float32_ ? double(to_float(v)) : v;  // to nearest, as a float tracer read it
  }

  double number_as_written(const Node& n, const std::string& path) const {
    if (n.kind == Node::Kind::number) return n.number;
    if (n.kind == Node::Kind::string && numeric_string(n.text)) {
      double v = 0;
      switch (parse_double(n.text, v)) {
        case NumberStatus::ok: return v;
        case NumberStatus::out_of_range: fail(n.pos, path, "out of range \"" + shown(n.text) + "\"");
        case NumberStatus::invalid: break;
      }
      fail(n.pos, path, "not a number \"" + shown(n.text) + "\" (a C99 hexfloat is written like \"0x1.8p+1\")");
    }
    fail(n.pos, path,
         "expected a number (or a hexfloat string like \"0x1.8p+1\", or \"inf\", \"-inf\", \"nan\"), got " +
             describe(n));
  }

  Vec3d vec3(const Node& n, const std::string& path) const {
    if (n.kind != Node::Kind::array || n.items.size() != 3)
      fail(n.pos, path, "expected 3 numbers [x, y, z], got " + describe(n));
    Vec3d v;
    for (int i = 0; i < 3; ++i) v[i] = number(n.items[i], index_path(path, i));
    return v;
  }

  Vec3d vec3_field(const Node& obj, const std::string& path, std::string_view key) const {
    return vec3(field(obj, path, key), key_path(path, key));
  }

  // An object's id: a non-empty string, unique in the scene (CSG children included).
  std::string object_id(const Node& n, const std::string& path) const {
    const Node& id = string_field(n, path, "id");
    if (id.text.empty()) fail(id.pos, key_path(path, "id"), "empty id");
    const auto [it, fresh] = ids_.emplace(id.text, path);
    if (!fresh) fail(id.pos, key_path(path, "id"), "duplicate id '" + shown(id.text) + "' (also " + it->second + ")");
    return id.text;
  }

  Object object(const Node& n, const std::string& path, const std::string& id, int depth) const {
    const Node& type = string_field(n, path, "type");
    const std::string tpath = key_path(path, "type");
    const std::string& t = type.text;
    for (const auto u : unsupported_types)
      if (t == u) fail(type.pos, tpath, "type '" + t + "' is not supported yet");
    if (!supported_type(t)) fail(type.pos, tpath, "unknown type '" + shown(t) + "' (supported: " + supported_types() + ")");
    std::optional<Transform> xf;
    if (const Member* m = find(n, "transform")) {
      xf = transform(m->value, key_path(path, "transform"));
    }
    if (t == "csg") return csg(n, path, id, depth, xf);
    Object o = shape_object(n, path, id, t);
    o.transform = xf;
    return o;
  }

  // {"type": "csg", "op": …, "children": [objects]}; the node's transform multiplies into
  // every child's (M·M_child, rounded), so the children carry the whole transform.
  Object csg(const Node& n, const std::string& path, const std::string& id, int depth,
             const std::optional<Transform>& xf) const {
    only_fields(n, path, {"id", "type", "op", "children", "transform"}, "a csg object");
    if (depth >= max_csg_depth)
      fail(n.pos, path, "csg nested deeper than " + std::to_string(max_csg_depth) + " levels");
    const Node& op = string_field(n, path, "op");
    CsgOp o{};
    if (op.text == "union") o = CsgOp::union_;
    else if (op.text == "intersection") o = CsgOp::intersection;
    else if (op.text == "difference") o = CsgOp::difference;
    else fail(op.pos, key_path(path, "op"), "unknown op '" + shown(op.text) + "' (union, intersection, difference)");
    const std::string cpath = key_path(path, "children");
    const Node& ch = field(n, path, "children");
    if (ch.kind != Node::Kind::array || ch.items.empty())
      fail(ch.pos, cpath, "expected a non-empty array of objects, got " + describe(ch));
    std::vector<Object> children;
    for (std::size_t i = 0; i < ch.items.size(); ++i) {
      const Node& c = ch.items[i];
      const std::string p = index_path(cpath, i);
      if (c.kind != Node::Kind::object) fail(c.pos, p, "expected an object, got " + describe(c));
      Object child = object(c, p, object_id(c, p), depth + 1);
      if (!csg_operand(child))
        fail(string_field(c, p, "type").pos, key_path(p, "type"),
             std::string("a csg child must be a solid (") + csg_solid_names() + ") or csg, got " +
                 object_type_name(child));
      if (xf) {
        try {
          compose_into(child, *xf);
        } catch (const InputError& e) {
          fail(c.pos, p, std::string("with the transform of ") + path + ": " + e.what());
        }
      }
      children.push_back(std::move(child));
    }
    return make_csg(id, o, std::move(children), path);
  }

  // child ← M·child (its transform, or each of its children's)
  static void compose_into(Object& child, const Transform& M) {
    if (child.is_csg()) {
      auto c = std::make_shared<Csg>(*child.csg);
      for (Object& g : c->children) compose_into(g, M);
      c->refresh_bounds();
      child.csg = std::move(c);
      return;
    }
    child.transform = child.transform ? compose(M, *child.transform) : M;
  }

  // A 4×4 row-major matrix: 16 numbers, or 4 rows of 4.
  Transform transform(const Node& n, const std::string& path) const {
    std::array<double, 16> m{};
    if (n.kind == Node::Kind::array && n.items.size() == 16) {
      for (std::size_t k = 0; k < 16; ++k) m[k] = number(n.items[k], index_path(path, k));
    } else if (n.kind == Node::Kind::array && n.items.size() == 4) {
      for (std::size_t i = 0; i < 4; ++i) {
        const Node& row = n.items[i];
        const std::string rpath = index_path(path, i);
        if (row.kind != Node::Kind::array || row.items.size() != 4)
          fail(row.pos, rpath, "expected a row of 4 numbers, got " + describe(row));
        for (std::size_t j = 0; j < 4; ++j) m[4 * i + j] = number(row.items[j], index_path(rpath, j));
      }
    } else {
      fail(n.pos, path, "expected a 4×4 matrix (16 numbers row by row, or 4 rows of 4), got " + describe(n));
    }
    try {
      return make_transform(m, path);
    } catch (const InputError& e) {
      // make_transform names an entry as path[k], k = 4·row + col: point at it, and in the
      // 4-rows form name it path[row][col] as the file writes it
      Pos p = n.pos;
      std::string f = e.field();
      if (f.size() > path.size() && f.rfind(path, 0) == 0) {
        std::size_t k = 16;
        std::from_chars(f.data() + path.size() + 1, f.data() + f.size(), k);
        if (k < 16 && n.items.size() == 16) {
          p = n.items[k].pos;
        } else if (k < 16) {
          p = n.items[k / 4].items[k % 4].pos;
          f = index_path(index_path(path, k / 4), k % 4);
        }
      }
      fail(p, f, bare_message(e));
    }
  }

  std::vector<double> numbers(const Node& n, const std::string& path, const char* what) const {
    if (n.kind != Node::Kind::array || n.items.empty())
      fail(n.pos, path, std::string("expected a non-empty array of ") + what + ", got " + describe(n));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.items.size(); ++i) v.push_back(number(n.items[i], index_path(path, i)));
    return v;
  }

  // An array of at least `min` points [x, y, z].
  std::vector<Vec3d> points(const Node& n, const std::string& path, std::size_t min) const {
    if (n.kind != Node::Kind::array || n.items.size() < min)
      fail(n.pos, path, "expected an array of at least " + std::to_string(min) + " points [x, y, z], got " + describe(n));
    std::vector<Vec3d> v;
    v.reserve(n.items.size());
    for (std::size_t i = 0; i < n.items.size(); ++i) v.push_back(vec3(n.items[i], index_path(path, i)));
    return v;
  }

  // The object of a scene type: one registry shape (read_shape<S>, below the class, one
  // specialisation per shape; a shape without one fails to compile), or an alias.
  Object shape_object(const Node& n, const std::string& path, const std::string& id, const std::string& t) const;
  template <class S>
  Object read_shape(const Node& n, const std::string& path, const std::string& id) const {
    static_assert(sizeof(S) == 0, "a shape in the registry needs a SceneReader::read_shape specialisation");
    return {};
  }
  // `revolution_quadric`: x² + y² + a·z² + b·z + c = 0, read as a quadric
  Object revolution_quadric(const Node& n, const std::string& path, const std::string& id) const;
  // a cylinder's or cone's caps: zmin, zmax (default: uncapped, -inf and inf)
  std::pair<double, double> caps(const Node& n, const std::string& path, const std::string& what) const;

  // Runs a shape constructor; its InputError names a field below `path` (".vertices[1]"),
  // which we locate in the tree and prefix with that node's position.
  template <class Make>
  Shape shape(const Node& n, const std::string& path, Make&& make) const {
    try {
      Shape sh(make());
      if (check_) check_(sh, path);
      return sh;
    } catch (const InputError& e) {
      const std::string& f = e.field();
      fail(f.rfind(path, 0) == 0 ? resolve(n, std::string_view(f).substr(path.size())) : n.pos, f, bare_message(e));
    }
  }

  // The position of the deepest node that a relative path (".vertices[1]") reaches.
  static Pos resolve(const Node& from, std::string_view rel) {
    const Node* n = &from;
    while (!rel.empty()) {
      if (rel[0] == '.' && n->kind == Node::Kind::object) {
        const std::size_t end = std::min(rel.find_first_of(".[", 1), rel.size());
        const Member* m = find(*n, rel.substr(1, end - 1));
        if (!m) break;
        n = &m->value;
        rel.remove_prefix(end);
      } else if (rel[0] == '[' && n->kind == Node::Kind::array) {
        std::size_t i = 0;
        const auto r = std::from_chars(rel.data() + 1, rel.data() + rel.size(), i);
        if (r.ec != std::errc{} || r.ptr == rel.data() + rel.size() || *r.ptr != ']' || i >= n->items.size()) break;
        n = &n->items[i];
        rel.remove_prefix(static_cast<std::size_t>(r.ptr - rel.data()) + 1);
      } else {
        break;
      }
    }
    return n->pos;
  }

  const std::string& file_;
  const ShapeCheck& check_;
  bool float32_ = false;
  mutable std::map<std::string, std::string> ids_;  // id → the path that has it
  mutable std::vector<std::string> files_;  // OBJ files read, in order (the object readers are const)
};

// --- each shape as a scene object ---------------------------------------------------
template <>
Object SceneReader::read_shape<ParallelPlanes>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a parallel_planes";
  only_fields(n, path, {"id", "type", "normal", "d", "transform"}, what);
  const Vec3d normal = vec3_field(n, path, "normal");
  std::vector<double> d = numbers(field(n, path, "d"), key_path(path, "d"), "offsets");
  return make_object(id, shape(n, path, [&] { return make_parallel_planes(normal, d, path); }));
}

template <>
Object SceneReader::read_shape<ConvexPolyhedron>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a convex_polyhedron";
  only_fields(n, path, {"id", "type", "planes", "transform"}, what);
  const Node& ps = field(n, path, "planes");
  const std::string ppath = key_path(path, "planes");
  if (ps.kind != Node::Kind::array || ps.items.empty())
    fail(ps.pos, ppath, "expected a non-empty array of planes [a, b, c, d], got " + describe(ps));
  std::vector<HalfSpace> hs;
  for (std::size_t i = 0; i < ps.items.size(); ++i) {
    const Node& p = ps.items[i];
    const std::string ip = index_path(ppath, i);
    if (p.kind != Node::Kind::array || p.items.size() != 4)
      fail(p.pos, ip, "expected a plane [a, b, c, d] (a·x + b·y + c·z + d ≤ 0), got " + describe(p));
    HalfSpace h;
    for (std::size_t k = 0; k < 3; ++k) h.n[int(k)] = number(p.items[k], index_path(ip, k));
    h.d = number(p.items[3], index_path(ip, 3));
    hs.push_back(h);
  }
  return make_object(id, shape(n, path, [&] { return make_convex_polyhedron(hs, path); }));
}

Object SceneReader::revolution_quadric(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a revolution_quadric";
  only_fields(n, path, {"id", "type", "a", "b", "c", "transform"}, what);
  const double a = number(field(n, path, "a"), key_path(path, "a"));
  const double b = number(field(n, path, "b"), key_path(path, "b"));
  const double c = number(field(n, path, "c"), key_path(path, "c"));
  return make_object(id, shape(n, path, [&] { return make_revolution_quadric(a, b, c, path); }));
}

template <>
Object SceneReader::read_shape<Sphere>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a sphere";
  only_fields(n, path, {"id", "type", "center", "radius", "pole", "equator", "method", "transform"}, what);
  const Vec3d c = vec3_field(n, path, "center");
  const double radius = number(field(n, path, "radius"), key_path(path, "radius"));
  const Vec3d pole = find(n, "pole") ? vec3_field(n, path, "pole") : Vec3d{0, 0, 1};
  const Vec3d equator = find(n, "equator") ? vec3_field(n, path, "equator") : Vec3d{1, 0, 0};
  SphereMethod method = SphereMethod::algebraic;
  if (find(n, "method")) {
    const Node& m = string_field(n, path, "method");
    if (m.text == "geometric") method = SphereMethod::geometric;
    else if (m.text != "algebraic")
      fail(m.pos, key_path(path, "method"), "unknown method '" + shown(m.text) + "' (algebraic, geometric)");
  }
  return make_object(id, shape(n, path, [&] {
                       Sphere sp = make_sphere(c, radius, pole, equator, path);
                       sp.method = method;
                       return sp;
                     }));
}

std::pair<double, double> SceneReader::caps(const Node& n, const std::string& path, const std::string& what) const {
  // unit, in base position; zmin, zmax cut it (default: uncapped, -inf and inf)
  only_fields(n, path, {"id", "type", "zmin", "zmax", "transform"}, what);
  const double zmin = find(n, "zmin") ? number(field(n, path, "zmin"), key_path(path, "zmin"))
                                      : -std::numeric_limits<double>::infinity();
  const double zmax = find(n, "zmax") ? number(field(n, path, "zmax"), key_path(path, "zmax"))
                                      : std::numeric_limits<double>::infinity();
  return {zmin, zmax};
}

template <>
Object SceneReader::read_shape<Cylinder>(const Node& n, const std::string& path, const std::string& id) const {
  const auto [zmin, zmax] = caps(n, path, "a cylinder");
  return make_object(id, shape(n, path, [&] { return make_cylinder(zmin, zmax, path); }));
}

template <>
Object SceneReader::read_shape<Cone>(const Node& n, const std::string& path, const std::string& id) const {
  const auto [zmin, zmax] = caps(n, path, "a cone");
  return make_object(id, shape(n, path, [&] { return make_cone(zmin, zmax, path); }));
}

template <>
Object SceneReader::read_shape<Quadric>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a quadric";
  // q: the symmetric 4×4 matrix, 16 numbers row by row (or 4 rows of 4)
  only_fields(n, path, {"id", "type", "q", "transform"}, what);
  const Node& qn = field(n, path, "q");
  const std::string qpath = key_path(path, "q");
  std::array<double, 16> m{};
  std::array<Pos, 16> pos{};
  if (qn.kind == Node::Kind::array && qn.items.size() == 16) {
    for (std::size_t k = 0; k < 16; ++k) {
      m[k] = number(qn.items[k], index_path(qpath, k));
      pos[k] = qn.items[k].pos;
    }
  } else if (qn.kind == Node::Kind::array && qn.items.size() == 4) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Node& row = qn.items[i];
      if (row.kind != Node::Kind::array || row.items.size() != 4)
        fail(row.pos, index_path(qpath, i), "expected a row of 4 numbers, got " + describe(row));
      for (std::size_t j = 0; j < 4; ++j) {
        m[4 * i + j] = number(row.items[j], index_path(index_path(qpath, i), j));
        pos[4 * i + j] = row.items[j].pos;
      }
    }
  } else {
    fail(qn.pos, qpath, "expected a symmetric 4×4 matrix (16 numbers row by row, or 4 rows of 4), got " + describe(qn));
  }
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      if (m[4 * i + j] != m[4 * j + i])
        fail(pos[4 * j + i], qpath, "not symmetric: entry (" + std::to_string(j) + ", " + std::to_string(i) +
                                        ") differs from (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  const std::array<double, 10> q10{m[0], m[1], m[2], m[3], m[5], m[6], m[7], m[10], m[11], m[15]};
  return make_object(id, shape(n, path, [&] { return make_quadric(q10, path); }));
}

template <>
Object SceneReader::read_shape<Polygon>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a polygon";
  only_fields(n, path, {"id", "type", "vertices", "planarity_tolerance", "transform"}, what);
  const std::vector<Vec3d> vs = points(field(n, path, "vertices"), key_path(path, "vertices"), 3);
  double tol = default_planarity_tolerance;
  if (find(n, "planarity_tolerance"))
    tol = number(field(n, path, "planarity_tolerance"), key_path(path, "planarity_tolerance"));
  return make_object(id, shape(n, path, [&] { return make_polygon(vs, path, tol); }));
}

template <>
Object SceneReader::read_shape<Mesh>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a mesh";
  DegeneratePolicy degenerate = DegeneratePolicy::drop;
  if (find(n, "degenerate")) {
    const Node& d = string_field(n, path, "degenerate");
    if (d.text == "error") degenerate = DegeneratePolicy::error;
    else if (d.text != "drop")
      fail(d.pos, key_path(path, "degenerate"), "expected \"drop\" or \"error\", got " + describe(d));
  }
  const Member* obj = find(n, "obj");
  const Member* file = find(n, "file");
  if (obj && file) fail(file->value.pos, key_path(path, "file"), "give either 'file' or 'obj', not both");
  if (const Member* src = obj ? obj : file) {
    const std::string key = obj ? "obj" : "file";
    only_fields(n, path, {"id", "type", key, "degenerate", "transform"}, "a mesh from a file");
    if (src->value.kind != Node::Kind::string)
      fail(src->value.pos, key_path(path, key), "expected a file name, got " + describe(src->value));
    // relative to the scene file's folder
    std::filesystem::path f(src->value.text);
    if (f.is_relative()) f = std::filesystem::path(file_).parent_path() / f;
    if (file && !mesh_format_of(f.string()))
      fail(src->value.pos, key_path(path, key),
           "unknown mesh format of '" + src->value.text + "' (the extension must be .obj, .off, .ply or .stl)");
    try {
      files_.push_back(f.string());
      // moved, never copied: a large mesh is most of the memory
      Shape sh(read_mesh_in(f.string(), float32_ ? Precision::float32 : Precision::float64, degenerate, obj != nullptr));
      report_degenerate(std::get<Mesh>(sh), f.string());
      if (check_) check_(sh, path);
      return make_object(id, std::move(sh));
    } catch (const InputError& e) {
      fail(src->value.pos, key_path(path, key), e.what());
    }
  }
  only_fields(n, path, {"id", "type", "vertices", "triangles", "obj", "file", "degenerate", "transform"}, what);
  const std::vector<Vec3d> vs = points(field(n, path, "vertices"), key_path(path, "vertices"), 1);
  const Node& ts = field(n, path, "triangles");
  const std::string tpath2 = key_path(path, "triangles");
  if (ts.kind != Node::Kind::array || ts.items.empty())
    fail(ts.pos, tpath2, "expected a non-empty array of index triples [i, j, k], got " + describe(ts));
  std::vector<std::array<std::uint32_t, 3>> tri;
  tri.reserve(ts.items.size());
  for (std::size_t i = 0; i < ts.items.size(); ++i) {
    const Node& e = ts.items[i];
    const std::string ip = index_path(tpath2, i);
    if (e.kind != Node::Kind::array || e.items.size() != 3)
      fail(e.pos, ip, "expected 3 vertex indices [i, j, k], got " + describe(e));
    std::array<std::uint32_t, 3> idx{};
    for (std::size_t k = 0; k < 3; ++k) {
      const Node& x = e.items[k];
      if (x.kind != Node::Kind::number || !(x.number >= 0) || x.number != std::floor(x.number) ||
          x.number > 4294967295.0)
        fail(x.pos, index_path(ip, k), "expected a vertex index (an integer ≥ 0), got " + describe(x));
      idx[k] = std::uint32_t(x.number);
    }
    tri.push_back(idx);
  }
  Object o = make_object(id, shape(n, path, [&] { return make_mesh(vs, tri, path, degenerate); }));
  report_degenerate(std::get<Mesh>(o.shape), path);
  return o;
}

template <>
Object SceneReader::read_shape<Torus>(const Node& n, const std::string& path, const std::string& id) const {
  only_fields(n, path, {"id", "type", "major", "minor", "transform"}, "a torus");
  const double a = number(field(n, path, "major"), key_path(path, "major"));
  const double b = number(field(n, path, "minor"), key_path(path, "minor"));
  return make_object(id, shape(n, path, [&] { return make_torus(a, b, path); }));
}

template <>
Object SceneReader::read_shape<Algebraic>(const Node& n, const std::string& path, const std::string& id) const {
  only_fields(n, path, {"id", "type", "terms", "transform"}, "an algebraic surface");
  const Node& ts = field(n, path, "terms");
  const std::string tpath = key_path(path, "terms");
  if (ts.kind != Node::Kind::array || ts.items.empty())
    fail(ts.pos, tpath, "expected a non-empty array of terms [i, j, k, a] (a·x^i·y^j·z^k), got " + describe(ts));
  std::vector<AlgebraicTerm> terms;
  for (std::size_t m = 0; m < ts.items.size(); ++m) {
    const Node& e = ts.items[m];
    const std::string ip = index_path(tpath, m);
    if (e.kind != Node::Kind::array || e.items.size() != 4)
      fail(e.pos, ip, "expected a term [i, j, k, a] (a·x^i·y^j·z^k), got " + describe(e));
    int ex[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const Node& x = e.items[k];
      const double v = number(x, index_path(ip, k));
      if (!(v >= 0) || v != std::floor(v) || v > 16)
        fail(x.pos, index_path(ip, k), "expected an exponent (an integer from 0 to 16), got " + describe(x));
      ex[k] = int(v);
    }
    terms.push_back({ex[0], ex[1], ex[2], number(e.items[3], index_path(ip, 3))});
  }
  return make_object(id, shape(n, path, [&] { return make_algebraic(terms, path); }));
}

template <>
Object SceneReader::read_shape<Implicit>(const Node& n, const std::string& path, const std::string& id) const {
  only_fields(n, path, {"id", "type", "expr", "params", "bounds", "step", "transform"}, "an implicit surface");
  const Node& e = string_field(n, path, "expr");
  std::map<std::string, double> params;
  if (const Member* m = find(n, "params")) {
    const std::string ppath = key_path(path, "params");
    if (m->value.kind != Node::Kind::object)
      fail(m->value.pos, ppath, "expected an object of named numbers {\"a\": 0.5, …}, got " + describe(m->value));
    for (const Member& p : m->value.members) params[p.key] = number(p.value, key_path(ppath, p.key));
  }
  const Node& b = field(n, path, "bounds");
  const std::string bpath = key_path(path, "bounds");
  if (b.kind != Node::Kind::object)
    fail(b.pos, bpath, "expected the box {\"min\": [x, y, z], \"max\": [x, y, z]}, got " + describe(b));
  only_fields(b, bpath, {"min", "max"}, "bounds");
  const Vec3d lo = vec3_field(b, bpath, "min"), hi = vec3_field(b, bpath, "max");
  double step = 0;
  if (const Member* m = find(n, "step")) {
    step = number(m->value, key_path(path, "step"));
    if (!(step > 0)) fail(m->value.pos, key_path(path, "step"), "must be positive");
  }
  return make_object(id, shape(n, path, [&] { return make_implicit(e.text, params, lo, hi, step, path); }));
}

template <>
Object SceneReader::read_shape<SurfaceOfRevolution>(const Node& n, const std::string& path, const std::string& id) const {
  only_fields(n, path, {"id", "type", "profile", "transform"}, "a surface_of_revolution");
  const Node& ps = field(n, path, "profile");
  const std::string ppath = key_path(path, "profile");
  if (ps.kind != Node::Kind::array || ps.items.empty())
    fail(ps.pos, ppath, "expected an array of Bézier control points [r, z], got " + describe(ps));
  std::vector<std::array<double, 2>> pts;
  for (std::size_t i = 0; i < ps.items.size(); ++i) {
    const Node& e = ps.items[i];
    const std::string ip = index_path(ppath, i);
    if (e.kind != Node::Kind::array || e.items.size() != 2)
      fail(e.pos, ip, "expected a control point [r, z], got " + describe(e));
    pts.push_back({number(e.items[0], index_path(ip, 0)), number(e.items[1], index_path(ip, 1))});
  }
  return make_object(id, shape(n, path, [&] { return make_surface_of_revolution(pts, path); }));
}

template <>
Object SceneReader::read_shape<Box>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a box";
  only_fields(n, path, {"id", "type", "min", "max", "transform"}, what);
  const Vec3d lo = vec3_field(n, path, "min"), hi = vec3_field(n, path, "max");
  return make_object(id, shape(n, path, [&] { return make_box(lo, hi, path); }));
}

template <>
Object SceneReader::read_shape<Plane>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a plane";
  only_fields(n, path, {"id", "type", "normal", "d", "origin", "u", "v", "transform"}, what);
  const Vec3d normal = vec3_field(n, path, "normal");
  const double d = number(field(n, path, "d"), key_path(path, "d"));
  const int frame_fields = (find(n, "origin") != nullptr) + (find(n, "u") != nullptr) + (find(n, "v") != nullptr);
  std::optional<PlaneFrame> frame;
  if (frame_fields == 3) {
    frame = PlaneFrame{vec3_field(n, path, "origin"), vec3_field(n, path, "u"), vec3_field(n, path, "v")};
  } else if (frame_fields != 0) {
    std::string missing;
    for (const char* k : {"origin", "u", "v"})
      if (!find(n, k)) missing += (missing.empty() ? "" : ", ") + std::string(k);
    fail(n.pos, path, "a plane's [u,v] frame needs all of origin, u, v (missing " + missing + ")");
  }
  return make_object(id, shape(n, path, [&] { return make_plane(normal, d, frame, path); }));
}

template <>
Object SceneReader::read_shape<Triangle>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a triangle";
  only_fields(n, path, {"id", "type", "vertices", "transform"}, what);
  const Node& vs = field(n, path, "vertices");
  const std::string vpath = key_path(path, "vertices");
  if (vs.kind != Node::Kind::array || vs.items.size() != 3)
    fail(vs.pos, vpath, "expected 3 points [[x, y, z], [x, y, z], [x, y, z]], got " + describe(vs));
  Vec3d v[3];
  for (int i = 0; i < 3; ++i) v[i] = vec3(vs.items[i], index_path(vpath, i));
  return make_object(id, shape(n, path, [&] { return make_triangle(v[0], v[1], v[2], path); }));
}

template <>
Object SceneReader::read_shape<Parallelogram>(const Node& n, const std::string& path, const std::string& id) const {
  const std::string what = "a parallelogram";
  only_fields(n, path, {"id", "type", "origin", "u", "v", "transform"}, what);
  const Vec3d o = vec3_field(n, path, "origin"), u = vec3_field(n, path, "u"), v = vec3_field(n, path, "v");
  return make_object(id, shape(n, path, [&] { return make_parallelogram(o, u, v, path); }));
}

Object SceneReader::shape_object(const Node& n, const std::string& path, const std::string& id,
                                 const std::string& t) const {
  if (t == "revolution_quadric") return revolution_quadric(n, path, id);
  std::optional<Object> o;
  for_each_shape([&](auto type) {
    using S = typename decltype(type)::type;
    if (!o && t == ShapeTraits<S>::name) o = read_shape<S>(n, path, id);
  });
  if (!o) fail(n.pos, key_path(path, "type"), "unknown type '" + shown(t) + "'");  // object() checked it
  return std::move(*o);
}


}  // namespace

// ======================================================================================
// Public: scene
// ======================================================================================

Scene read_scene(std::istream& in, const std::string& filename, const ShapeCheck& check, Precision precision) {
  if (!in || in.rdbuf() == nullptr) throw InputError(filename, "cannot read the scene");
  Tracker tracker(in.rdbuf());
  TreeBuilder builder(tracker, filename);
  const bool ok = nlohmann::json::sax_parse(TrackingIterator(&tracker), TrackingIterator(), &builder);
  if (builder.failed()) builder.rethrow();
  if (!ok) throw InputError(filename, "cannot parse the scene");
  // nothing but white space after the document: no NUL byte, no second document
  if (const auto& p = tracker.nul()) throw InputError(location(filename, *p), "a NUL byte after the scene's JSON document");
  for (; !tracker.at_end(); tracker.consume()) {
    const int c = tracker.peek();
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
      throw InputError(location(filename, tracker.next_pos()), "unexpected content after the scene's JSON document");
  }
  return SceneReader(filename, check, precision).read(builder.root());
}

std::ifstream open_input(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  return f;
}

Scene scene_of_mesh_file(const std::string& path, const ShapeCheck& check, Precision precision) {
  Shape sh(read_mesh_in(path, precision, DegeneratePolicy::drop));
  report_degenerate(std::get<Mesh>(sh), path);
  if (check) check(sh, path);
  Scene s;
  s.objects.push_back(make_object("mesh", std::move(sh)));
  return s;
}

// ======================================================================================
// Public: rays
// ======================================================================================

std::string split_csv_row(std::string_view line, std::vector<std::string>& fields, std::size_t& count) {
  // a field may be quoted ("a,b", "" for a quote) within the line
  count = 0;
  std::size_t i = 0;
  const std::size_t n = line.size();
  for (;;) {
    if (fields.size() <= count) fields.emplace_back();
    std::string& f = fields[count++];
    f.clear();
    if (i < n && line[i] == '"') {
      for (++i;; ++i) {
        if (i >= n) return "unterminated quoted field " + std::to_string(count);
        if (line[i] == '"') {
          if (i + 1 < n && line[i + 1] == '"') {
            f += '"';
            ++i;
            continue;
          }
          ++i;
          break;
        }
        f += line[i];
      }
      if (i < n && line[i] != ',') return "text after the closing quote of field " + std::to_string(count);
    } else {
      const std::size_t j = std::min(line.find(',', i), n);
      f.assign(line, i, j - i);
      i = j;
    }
    if (i >= n) break;
    ++i;  // the comma
  }
  return {};
}

std::string read_csv_number(const std::string& s, double& out) {
  switch (parse_double(s, out)) {
    case NumberStatus::ok: return {};
    case NumberStatus::out_of_range: return "out of range '" + shown(s) + "'";
    case NumberStatus::invalid: break;
  }
  return "not a number '" + shown(s) + "'";
}

std::string shown_text(std::string_view s) { return shown(s); }

namespace {
constexpr std::string_view ray_columns[] = {"ray", "ox", "oy", "oz", "dx", "dy", "dz", "tmin", "tmax"};
constexpr std::size_t n_ray_columns = std::size(ray_columns);
}  // namespace

RayReader::RayReader(std::istream& in, std::string filename) : in_(in), file_(std::move(filename)) {
  if (!read_line()) {
    line_ = 1;
    fail("", "empty file; expected the header '" + std::string(header) + "'");
  }
  if (buf_.rfind("\xEF\xBB\xBF", 0) == 0) buf_.erase(0, 3);  // a UTF-8 byte order mark
  if (buf_ != header) fail("header", "expected '" + std::string(header) + "', got '" + shown(buf_) + "'");
}

bool RayReader::read_line() {
  if (!std::getline(in_, buf_)) {
    if (in_.bad()) fail("", "read error");
    return false;
  }
  ++line_;
  if (!buf_.empty() && buf_.back() == '\r') buf_.pop_back();
  return true;
}

void RayReader::fail(std::string_view column, const std::string& message) const {
  const std::string where = file_ + ":" + std::to_string(line_);
  throw InputError(column.empty() ? where : where + ": " + std::string(column), message);
}

bool RayReader::next(RayRow& row) {
  if (!read_line()) return false;
  if (buf_.empty()) fail("", "empty line; expected " + std::to_string(n_ray_columns) + " fields");

  std::size_t count = 0;
  if (const std::string err = split_csv_row(buf_, fields_, count); !err.empty()) fail("", err);
  if (count != n_ray_columns)
    fail("", "expected " + std::to_string(n_ray_columns) + " fields (" + std::string(header) + "), got " +
                 std::to_string(count));

  if (fields_[0].empty()) fail("ray", "empty ray id");
  double v[n_ray_columns] = {};
  for (std::size_t c = 1; c < n_ray_columns; ++c) {
    const std::string& s = fields_[c];
    const bool bound = c >= 7;
    if (s.empty()) {
      if (!bound) fail(ray_columns[c], "empty");
      v[c] = c == 7 ? 0.0 : std::numeric_limits<double>::infinity();
      continue;
    }
    switch (parse_double(s, v[c])) {
      case NumberStatus::ok: break;
      case NumberStatus::invalid: fail(ray_columns[c], "not a number '" + shown(s) + "'");
      case NumberStatus::out_of_range: fail(ray_columns[c], "out of range '" + shown(s) + "'");
    }
    if (!bound && !std::isfinite(v[c])) fail(ray_columns[c], "not finite '" + shown(s) + "'");
  }
  row.id = fields_[0];
  row.ray = Ray{{v[1], v[2], v[3]}, {v[4], v[5], v[6]}, v[7], v[8]};
  row.line = line_;
  try {
    validate(row.ray, "ray");
  } catch (const InputError& e) {
    const std::string& f = e.field();
    const std::string column = f == "ray.origin" ? "ox,oy,oz"
                               : f == "ray.dir"  ? "dx,dy,dz"
                               : f.rfind("ray.", 0) == 0 ? f.substr(4)
                                                         : f;
    fail(column, bare_message(e));
  }
  return true;
}

// ======================================================================================
// Public: writing
// ======================================================================================

void append_double(std::string& out, double d) {
  if (std::isnan(d)) {  // to_chars would write "-nan" for a NaN with its sign bit set
    out += "nan";
    return;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest round trip
  out.append(buf, r.ptr);
}

std::string format_double(double d) {
  std::string s;
  append_double(s, d);
  return s;
}

void append_csv_field(std::string& out, std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += s;
    return;
  }
  out += '"';
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

namespace {
void append_prim(std::string& out, long prim) {
  if (prim >= 0) out += std::to_string(prim);
}
}  // namespace

HitsWriter::HitsWriter(std::ostream& out, unsigned outputs) : out_(out), outputs_(outputs) {
  out_ << header << '\n';
}

void HitsWriter::write_miss(std::string_view ray) {
  row_.clear();
  append_csv_field(row_, ray);
  row_ += ",0,,,,,,,,,,,\n";
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

void HitsWriter::write_hit(std::string_view ray, const Hit& h, std::string_view object, long prim) {
  const auto given = [&](unsigned o) { return (outputs_ & o) != 0 && (h.has & o) != 0; };
  row_.clear();
  append_csv_field(row_, ray);
  row_ += h.undecided ? ",u," : ",1,";
  if (given(out::t)) append_double(row_, h.t);
  row_ += ',';
  append_csv_field(row_, object);
  row_ += ',';
  append_prim(row_, prim);
  for (const auto& [bit, vec] : {std::pair{out::point, &h.point}, std::pair{out::normal, &h.normal}})
    for (int i = 0; i < 3; ++i) {
      row_ += ',';
      if (given(bit)) append_double(row_, (*vec)[i]);
    }
  row_ += ',';
  if (given(out::uv)) append_double(row_, h.u);
  row_ += ',';
  if (given(out::uv)) append_double(row_, h.v);
  row_ += '\n';
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

EventsWriter::EventsWriter(std::ostream& out) : out_(out) { out_ << header << '\n'; }

void EventsWriter::write_inside(std::string_view ray, std::string_view object, bool inside) {
  row_.clear();
  append_csv_field(row_, ray);
  row_ += ",-1,,";
  append_csv_field(row_, object);
  row_ += inside ? ",,inside\n" : ",,outside\n";
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

void EventsWriter::write(std::string_view ray, long k, double t, std::string_view object, std::string_view kind,
                         long prim) {
  row_.clear();
  append_csv_field(row_, ray);
  row_ += ',';
  row_ += std::to_string(k);
  row_ += ',';
  append_double(row_, t);
  row_ += ',';
  append_csv_field(row_, object);
  row_ += ',';
  append_prim(row_, prim);
  row_ += ',';
  row_ += kind;
  row_ += '\n';
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

// --- object writer ---------------------------------------------------------------------

std::string hexfloat(double x) {
  if (std::isnan(x)) return "\"nan\"";
  if (std::isinf(x)) return x > 0 ? "\"inf\"" : "\"-inf\"";
  char buf[64];
  std::snprintf(buf, sizeof buf, "\"%a\"", x);
  return buf;
}

namespace {
std::string vec_json(const Vec3d& v) { return "[" + hexfloat(v.x) + ", " + hexfloat(v.y) + ", " + hexfloat(v.z) + "]"; }
std::string list_json(const std::vector<Vec3d>& vs) {
  std::string s = "[";
  for (std::size_t i = 0; i < vs.size(); ++i) s += (i ? ", " : "") + vec_json(vs[i]);
  return s + "]";
}
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
}  // namespace

void JsonFields::key(std::string_view k) {
  out_ += ", \"";
  out_ += k;
  out_ += "\": ";
}
void JsonFields::number(std::string_view k, double x) {
  key(k);
  out_ += hexfloat(x);
}
void JsonFields::numbers(std::string_view k, const std::vector<double>& xs) {
  key(k);
  out_ += "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out_ += (i ? ", " : "") + hexfloat(xs[i]);
  out_ += "]";
}
void JsonFields::vec(std::string_view k, const Vec3d& v) {
  key(k);
  out_ += vec_json(v);
}
void JsonFields::vecs(std::string_view k, const std::vector<Vec3d>& vs) {
  key(k);
  out_ += list_json(vs);
}
void JsonFields::rows(std::string_view k, const std::vector<std::vector<double>>& rows) {
  key(k);
  out_ += "[";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out_ += i ? ", [" : "[";
    for (std::size_t j = 0; j < rows[i].size(); ++j) out_ += (j ? ", " : "") + hexfloat(rows[i][j]);
    out_ += "]";
  }
  out_ += "]";
}
void JsonFields::text(std::string_view k, const std::string& t) {
  key(k);
  out_ += quoted(t);
}
void JsonFields::named_numbers(std::string_view k, const std::map<std::string, double>& xs) {
  key(k);
  out_ += "{";
  bool first = true;
  for (const auto& [name, x] : xs) {
    out_ += (first ? "" : ", ") + quoted(name) + ": " + hexfloat(x);
    first = false;
  }
  out_ += "}";
}
void JsonFields::vec_pair(std::string_view k, std::string_view k1, const Vec3d& a, std::string_view k2, const Vec3d& b) {
  key(k);
  out_ += "{\"" + std::string(k1) + "\": " + vec_json(a) + ", \"" + std::string(k2) + "\": " + vec_json(b) + "}";
}
void JsonFields::index_triples(std::string_view k, const std::vector<std::array<std::uint32_t, 3>>& t) {
  key(k);
  out_ += "[";
  for (std::size_t i = 0; i < t.size(); ++i)
    out_ += std::string(i ? ", " : "") + "[" + std::to_string(t[i][0]) + ", " + std::to_string(t[i][1]) + ", " +
            std::to_string(t[i][2]) + "]";
  out_ += "]";
}

std::string object_json(const Object& o) {
  if (o.is_csg()) {
    std::string s = "{\"id\": " + quoted(o.id) + ", \"type\": \"csg\", \"op\": \"" + csg_op_name(o.csg->op) +
                    "\", \"children\": [";
    for (std::size_t i = 0; i < o.csg->children.size(); ++i) s += (i ? ", " : "") + object_json(o.csg->children[i]);
    return s + "]}";
  }
  std::string s = "{\"id\": " + quoted(o.id) + ", \"type\": \"" + shape_type_name(o.shape) + "\"";
  JsonFields w(s);
  std::visit([&](const auto& sh) { ShapeTraits<std::decay_t<decltype(sh)>>::write_json(sh, w); }, o.shape);
  if (o.transform) {
    s += ", \"transform\": [";
    for (int i = 0; i < 16; ++i) s += (i ? ", " : "") + hexfloat(o.transform->m[std::size_t(i)]);
    s += "]";
  }
  return s + "}";
}

}  // namespace raycert
