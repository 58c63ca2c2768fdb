// The formula parser of expr.h: recursive descent over the grammar
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?          (right-associative: the exponent is a unary)
//   primary := number | name | function '(' sum ')' | '(' sum ')'
// with a depth counter on every recursion and a node counter (docs/notes.md says why a
// parser of our own rather than Boost.Spirit).
#include "raycert/shapes/expr.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "raycert/core/error.h"

namespace raycert {

const char* expr_op_name(ExprOp op) {
  switch (op) {
    case ExprOp::constant: return "constant";
    case ExprOp::x: return "x";
    case ExprOp::y: return "y";
    case ExprOp::z: return "z";
    case ExprOp::add: return "+";
    case ExprOp::sub: return "-";
    case ExprOp::mul: return "*";
    case ExprOp::div: return "/";
    case ExprOp::neg: return "unary -";
    case ExprOp::pow_int:
    case ExprOp::pow: return "^";
    case ExprOp::sin: return "sin";
    case ExprOp::cos: return "cos";
    case ExprOp::tan: return "tan";
    case ExprOp::exp: return "exp";
    case ExprOp::log: return "log";
    case ExprOp::sqrt: return "sqrt";
    case ExprOp::abs: return "abs";
  }
  return "?";
}

namespace {

constexpr struct {
  std::string_view name;
  ExprOp op;
} functions[] = {{"sin", ExprOp::sin}, {"cos", ExprOp::cos},   {"tan", ExprOp::tan}, {"exp", ExprOp::exp},
                 {"log", ExprOp::log}, {"sqrt", ExprOp::sqrt}, {"abs", ExprOp::abs}};

bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Parser {
 public:
  Parser(std::string_view text, const std::map<std::string, double>& params, const std::string& field)
      : s_(text), params_(params), field_(field) {}

  Expr run() {
    if (s_.size() > std::size_t(max_expr_nodes) * 64)
      fail(1, "the formula is " + std::to_string(s_.size()) + " characters long; at most " +
                  std::to_string(max_expr_nodes * 64) + " are read");
    skip();
    if (at_end()) fail(pos_, "expected a formula, got nothing");
    const int root = sum();
    skip();
    if (!at_end()) fail(pos_, std::string("expected an operator or the end, got '") + s_[pos_] + "'");
    (void)root;
    Expr e;
    e.nodes = std::move(nodes_);
    e.poly_degree = degree_.back() <= max_polynomial_degree ? degree_.back() : -1;
    return e;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(field_, "column " + std::to_string(at + 1) + ": " + what);
  }
  [[nodiscard]] bool at_end() const { return pos_ >= s_.size(); }
  void skip() {
    while (!at_end() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (!at_end() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  // Nesting guard: every recursive rule holds one while it runs.
  struct Depth {
    Parser& p;
    explicit Depth(Parser& q, std::size_t at) : p(q) {
      if (++p.depth_ > max_expr_depth)
        p.fail(at, "nested deeper than " + std::to_string(max_expr_depth) + " levels");
    }
    ~Depth() { --p.depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;
  };

  // Appends a node; its polynomial degree (−1: not a polynomial) from its operands'.
  int node(ExprNode n, std::size_t at) {
    if (int(nodes_.size()) >= max_expr_nodes)
      fail(at, "more than " + std::to_string(max_expr_nodes) + " operations and operands");
    const auto da = n.a >= 0 ? degree_[std::size_t(n.a)] : 0;
    const auto db = n.b >= 0 ? degree_[std::size_t(n.b)] : 0;
    long long d = -1;
    const bool both = da >= 0 && db >= 0;
    switch (n.op) {
      case ExprOp::constant: d = 0; break;
      case ExprOp::x:
      case ExprOp::y:
      case ExprOp::z: d = 1; break;
      case ExprOp::add:
      case ExprOp::sub: d = both ? std::max(da, db) : -1; break;
      case ExprOp::mul: d = both ? da + db : -1; break;
      case ExprOp::div: d = both && db == 0 && constant_[std::size_t(n.b)] ? da : -1; break;
      case ExprOp::neg: d = da; break;
      case ExprOp::pow_int: d = (da >= 0 && n.n >= 0) ? (long long)da * n.n : -1; break;
      default: d = -1;  // pow, the functions: not a polynomial (a constant like sin(1) is not rational)
    }
    bool constant = false;  // no variables and no functions: a rational in exact
    if (n.op == ExprOp::constant) constant = true;
    else if (n.op == ExprOp::add || n.op == ExprOp::sub || n.op == ExprOp::mul || n.op == ExprOp::div)
      constant = constant_[std::size_t(n.a)] && constant_[std::size_t(n.b)];
    else if (n.op == ExprOp::neg || n.op == ExprOp::pow_int)
      constant = constant_[std::size_t(n.a)];
    nodes_.push_back(n);
    degree_.push_back(d > max_polynomial_degree ? max_polynomial_degree + 1 : int(d));
    constant_.push_back(constant);
    return int(nodes_.size()) - 1;
  }

  int sum() {
    int left = product();
    for (;;) {
      skip();
      const std::size_t at = pos_;
      if (eat('+')) left = node({ExprOp::add, left, product()}, at);
      else if (eat('-')) left = node({ExprOp::sub, left, product()}, at);
      else return left;
    }
  }

  int product() {
    int left = unary();
    for (;;) {
      skip();
      const std::size_t at = pos_;
      if (eat('*')) left = node({ExprOp::mul, left, unary()}, at);
      else if (eat('/')) left = node({ExprOp::div, left, unary()}, at);
      else return left;
    }
  }

  int unary() {
    skip();
    const std::size_t at = pos_;
    if (eat('-')) {
      const Depth guard(*this, at);
      return node({ExprOp::neg, unary()}, at);
    }
    if (eat('+')) {
      const Depth guard(*this, at);
      return unary();
    }
    return power();
  }

  // The integer an exponent subformula denotes, when it is a constant integer: a literal,
  // possibly negated or parenthesised (parentheses add no node).
  std::optional<int> integer_exponent(int e) const {
    const ExprNode& n = nodes_[std::size_t(e)];
    double v;
    if (n.op == ExprOp::constant) v = n.value;
    else if (n.op == ExprOp::neg && nodes_[std::size_t(n.a)].op == ExprOp::constant) v = -nodes_[std::size_t(n.a)].value;
    else return std::nullopt;
    if (v != std::floor(v) || std::fabs(v) > max_expr_power) return std::nullopt;
    return int(v);
  }

  int power() {
    const int base = primary();
    skip();
    const std::size_t at = pos_;
    if (!eat('^')) return base;
    const Depth guard(*this, at);
    const int ex = unary();
    if (const auto n = integer_exponent(ex)) {
      ExprNode p{ExprOp::pow_int, base};
      p.n = *n;
      return node(p, at);
    }
    return node({ExprOp::pow, base, ex}, at);
  }

  int primary() {
    skip();
    const std::size_t at = pos_;
    if (at_end()) fail(at, "expected a number, a name or '(', got the end of the formula");
    const char c = s_[pos_];
    if (c == '(') {
      const Depth guard(*this, at);
      ++pos_;
      const int inner = sum();
      if (!eat(')')) fail(pos_, "expected ')' to close the '(' at column " + std::to_string(at + 1));
      return inner;
    }
    if (is_digit(c) || c == '.') return number();
    if (is_name_start(c)) {
      std::size_t end = pos_;
      while (end < s_.size() && is_name_char(s_[end])) ++end;
      const std::string name(s_.substr(pos_, end - pos_));
      pos_ = end;
      for (const auto& f : functions)
        if (f.name == name) {
          if (!eat('(')) fail(pos_, "expected '(' after the function " + name);
          const Depth guard(*this, at);
          const int arg = sum();
          if (!eat(')')) fail(pos_, "expected ')' to close " + name + "( at column " + std::to_string(at + 1));
          return node({f.op, arg}, at);
        }
      if (name == "x") return node({ExprOp::x}, at);
      if (name == "y") return node({ExprOp::y}, at);
      if (name == "z") return node({ExprOp::z}, at);
      if (const auto it = params_.find(name); it != params_.end()) {
        ExprNode k{ExprOp::constant};
        k.value = it->second;
        return node(k, at);
      }
      std::string known;
      for (const auto& [p, v] : params_) known += (known.empty() ? "" : ", ") + p;
      fail(at, "unknown name '" + name + "' (the variables are x, y, z; the functions sin cos tan exp log sqrt abs" +
                   (known.empty() ? std::string("; no params") : "; the params " + known) + ")");
    }
    fail(at, std::string("expected a number, a name or '(', got '") + c + "'");
  }

  int number() {
    const std::size_t at = pos_;
    std::size_t end = pos_;
    while (end < s_.size() && (is_digit(s_[end]) || s_[end] == '.')) ++end;
    if (end < s_.size() && (s_[end] == 'e' || s_[end] == 'E')) {
      std::size_t k = end + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && is_digit(s_[k])) {
        while (k < s_.size() && is_digit(s_[k])) ++k;
        end = k;
      }
    }
    double v = 0;
    const auto r = std::from_chars(s_.data() + at, s_.data() + end, v, std::chars_format::general);
    if (r.ec == std::errc::result_out_of_range) fail(at, "the number '" + std::string(s_.substr(at, end - at)) + "' is out of the double range");
    if (r.ec != std::errc() || r.ptr != s_.data() + end)
      fail(at, "malformed number '" + std::string(s_.substr(at, end - at)) + "'");
    pos_ = end;
    ExprNode k{ExprOp::constant};
    k.value = v;
    return node(k, at);
  }

  std::string_view s_;
  const std::map<std::string, double>& params_;
  const std::string& field_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::vector<ExprNode> nodes_;
  std::vector<int> degree_;
  std::vector<bool> constant_;
};

}  // namespace

Expr parse_expr(std::string_view text, const std::map<std::string, double>& params, const std::string& field) {
  for (const auto& [name, v] : params) {
    if (name.empty() || !is_name_start(name[0]))
      throw InputError(field, "parameter name '" + name + "' is not a name (a letter or _, then letters, digits, _)");
    for (const char c : name)
      if (!is_name_char(c)) throw InputError(field, "parameter name '" + name + "' is not a name");
    if (name == "x" || name == "y" || name == "z")
      throw InputError(field, "parameter '" + name + "' would hide the variable of that name");
    for (const auto& f : functions)
      if (f.name == name) throw InputError(field, "parameter '" + name + "' would hide the function of that name");
    if (!std::isfinite(v)) throw InputError(field, "parameter '" + name + "' must be finite");
  }
  return Parser(text, params, field).run();
}

}  // namespace raycert

