// A formula F(x, y, z) of an implicit surface (SEED-NOTES §8): + − * / ^, unary minus,
// parentheses, sin cos tan exp log sqrt abs, numbers and named parameters. Parsed once
// into a flat expression tree (operands before their operators, the root last) and
// evaluated by one template on any number type T: double (fast), Interval (robust's
// search), Dual<T, N> (forward-mode derivatives: F' along the ray, the gradient), MPFI
// intervals at any precision (exact), polynomials in t with rational coefficients (exact,
// where F is a polynomial).
//
// Meaning: every number and parameter is the double it is written as (the literal 0.1 is
// the double nearest 0.1, exactly), and the operations are the real ones: the surface is
// the real zero set of that formula, which exact decides and the floating tiers
// approximate. Where F is undefined (log or sqrt of a negative, a division by zero) the
// point is not on the surface. `a ^ b` with b an integer constant (a literal, possibly
// signed or in parentheses) is a power by repeated multiplication, defined for every a;
// otherwise it is exp(b·log a), defined for a > 0. `^` binds tighter than unary minus
// and is right-associative: −x^2 = −(x^2), 2^3^2 = 2^9.
//
// Hostile input: the parser counts nesting (at most max_expr_depth) and nodes (at most
// max_expr_nodes) and names the column of every error (1-based, in bytes).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "raycert/core/dual.h"

namespace raycert {

enum class ExprOp : std::uint8_t { constant, x, y, z, add, sub, mul, div, neg, pow_int, pow, sin, cos, tan, exp, log, sqrt, abs };

struct ExprNode {
  ExprOp op = ExprOp::constant;
  std::int32_t a = -1, b = -1;  // operands (indices of earlier nodes)
  double value = 0;             // constant
  int n = 0;                    // pow_int's exponent
};

struct Expr {
  std::vector<ExprNode> nodes;  // operands before their operators; the root is the last
  // F's degree when it is a polynomial in x, y, z with rational coefficients (only + − *,
  // ^n with n ≥ 0, division by a subformula without variables or functions), at most
  // max_polynomial_degree; else −1. exact hands a polynomial F to the algebraic machinery.
  int poly_degree = -1;
  [[nodiscard]] bool polynomial() const { return poly_degree >= 0; }
};

inline constexpr int max_expr_depth = 200;
inline constexpr int max_expr_nodes = 10000;
inline constexpr int max_expr_power = 1024;  // |n| of an integer power
inline constexpr int max_polynomial_degree = 16;

// Throws InputError(field, "column c: …"): a syntax error, an unknown name, a number out of
// the double range, nesting deeper than max_expr_depth, more than max_expr_nodes nodes.
[[nodiscard]] Expr parse_expr(std::string_view text, const std::map<std::string, double>& params,
                              const std::string& field = "expr");

// The name a function node is written with ("sin", …), for messages and printing.
[[nodiscard]] const char* expr_op_name(ExprOp op);

// F(x, y, z) on T. `scratch` holds one value per node (reused across calls). T supports
// T(double), + − * / and unary −, and, found by argument-dependent lookup or for double in
// std, sin cos tan exp log sqrt abs, ipow(T, int) and pow(T, T).
template <class T>
[[nodiscard]] T eval(const Expr& e, const T& x, const T& y, const T& z, std::vector<T>& scratch) {
  using std::abs, std::cos, std::exp, std::log, std::pow, std::sin, std::sqrt, std::tan;
  if (scratch.size() < e.nodes.size()) scratch.resize(e.nodes.size(), T(0.0));
  for (std::size_t i = 0; i < e.nodes.size(); ++i) {
    const ExprNode& nd = e.nodes[i];
    const auto A = [&]() -> const T& { return scratch[std::size_t(nd.a)]; };
    const auto B = [&]() -> const T& { return scratch[std::size_t(nd.b)]; };
    T& out = scratch[i];
    switch (nd.op) {
      case ExprOp::constant: out = T(nd.value); break;
      case ExprOp::x: out = x; break;
      case ExprOp::y: out = y; break;
      case ExprOp::z: out = z; break;
      case ExprOp::add: out = A() + B(); break;
      case ExprOp::sub: out = A() - B(); break;
      case ExprOp::mul: out = A() * B(); break;
      case ExprOp::div: out = A() / B(); break;
      case ExprOp::neg: out = -A(); break;
      case ExprOp::pow_int: out = ipow(A(), nd.n); break;
      case ExprOp::pow: out = pow(A(), B()); break;
      case ExprOp::sin: out = sin(A()); break;
      case ExprOp::cos: out = cos(A()); break;
      case ExprOp::tan: out = tan(A()); break;
      case ExprOp::exp: out = exp(A()); break;
      case ExprOp::log: out = log(A()); break;
      case ExprOp::sqrt: out = sqrt(A()); break;
      case ExprOp::abs: out = abs(A()); break;
    }
  }
  return scratch[e.nodes.size() - 1];
}

}  // namespace raycert
