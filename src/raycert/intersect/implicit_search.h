// Every root of F*(t) = F(O + t·D) on a t interval, by interval Newton with bisection, on
// any interval type I (Interval in robust and certified, MPFI at a given precision in
// exact). Ops<I> (an object: it may carry a precision) supplies point(), hull(), meet(),
// empty(), has_zero(), positive() (every point > 0), unbounded() (an infinite end), mid(),
// splittable(), split(), inside() (strictly inside the interior), shrank(), near_floor(),
// touch(), inflate() and overlap().
//
// The method (Moore; Hansen & Walster, "Global Optimization Using Interval Analysis", ch. 9;
// the ε-inflation of Rump, Acta Numerica 19, 2010, §13):
//   - X is dropped when F(X) excludes 0 (no root there), or is empty (F undefined on X), or,
//     where F is smooth on X, when the mean-value form F(m) + F'(X)·(X − m) excludes 0;
//   - where F'(X) excludes 0 and F is smooth on X (ImplicitAlong::smooth_on: no pole, no
//     domain boundary inside X), F is monotone on X: the Newton operator
//     N(X) = m − F(m)/F'(X) encloses every root in X, so X ∩ N(X) = ∅ proves there is none,
//     and N(X) ⊂ int X proves exactly one (a simple root); X ← X ∩ N(X) is repeated while it
//     shrinks;
//   - where Newton stalls on a monotone X, X is split only if F has a sign at its centre
//     (else X is as narrow as F's evaluation allows: an unproved monotone piece);
//   - otherwise X is split in two, left half first, so items come out in increasing t;
//   - an X that cannot be split further (Ops::splittable: the floor of the type) and is not
//     decided is an unresolved region: a possible tangency, or roots too close to separate;
//   - a run of unproved monotone pieces that touch (a root on a split point) is tried once
//     more as one, inflated by its own width; an unproved run stays unresolved;
//   - a work limit (evaluations of F and F' on an interval) ends the search with the rest
//     of the range as one unresolved region.
// Nothing in the range is ever dropped without a proof that it holds no root, so every root
// lies in an isolated item or in an unresolved one (given rigorous Ops and functions).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "raycert/core/dual.h"
#include "raycert/core/query.h"
#include "raycert/shapes/expr.h"

namespace raycert {

// The most evaluations of F and F' on an interval per ray; past it the rest of the range is
// one unresolved region (hit.undecided), named in the trace's note.
inline constexpr long implicit_work_limit = 20000;

template <class I>
struct RootItem {
  I enc;                  // encloses the root (isolated) or every root of the region
  bool isolated = false;  // exactly one root, simple, proved in enc
};

template <class I>
struct RootSearch {
  std::vector<RootItem<I>> items;  // increasing, disjoint
  bool work_limit = false;         // the last item is the unsearched rest of the range
  long work = 0;
};

// F* and its derivative along the ray on I.
template <class I>
struct ImplicitAlong {
  const Expr& f;
  std::array<I, 3> o, d;
  std::vector<Dual<I, 1>> scratch1;
  std::vector<I> scratch0;
  ImplicitAlong(const Expr& e, std::array<I, 3> origin, std::array<I, 3> dir)
      : f(e), o(std::move(origin)), d(std::move(dir)) {}
  // F(O + T·D) and its t-derivative on T; `continuous` says whether F is defined and
  // continuously differentiable on all of T (see smooth_on)
  template <class Ops>
  Dual<I, 1> both(const I& T, const Ops& ops) {
    std::array<Dual<I, 1>, 3> x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = Dual<I, 1>(I(o[k] + T * d[k]), {d[k]});
    Dual<I, 1> r = eval(f, x[0], x[1], x[2], scratch1);
    continuous = smooth_on(ops);
    return r;
  }
  bool continuous = false;

  // Whether every operation of the last `both` ran inside the open domain where it is
  // smooth: no divisor that may be 0, no tan near a pole (an unbounded result), no sqrt,
  // log or real power at an argument that may be ≤ 0. Interval Newton's proofs (a root, or
  // none) rest on the mean value theorem, so they are taken only where this holds.
  template <class Ops>
  bool smooth_on(const Ops& ops) const {
    for (std::size_t i = 0; i < f.nodes.size(); ++i) {
      const ExprNode& n = f.nodes[i];
      switch (n.op) {
        case ExprOp::div:
          if (ops.has_zero(scratch1[std::size_t(n.b)].v)) return false;
          break;
        case ExprOp::pow_int:
          if (n.n < 0 && ops.has_zero(scratch1[std::size_t(n.a)].v)) return false;
          break;
        case ExprOp::tan:
          if (ops.unbounded(scratch1[i].v)) return false;
          break;
        case ExprOp::sqrt:
        case ExprOp::log:
        case ExprOp::pow:
          if (!ops.positive(scratch1[std::size_t(n.a)].v)) return false;
          break;
        default: break;
      }
    }
    return true;
  }
  I value(const I& T) { return eval(f, I(o[0] + T * d[0]), I(o[1] + T * d[1]), I(o[2] + T * d[2]), scratch0); }
};

namespace detail {

enum class NewtonResult { none, proved, stuck };

// Interval Newton on X where F'(X) (dx) excludes 0; X is narrowed in place.
template <class I, class Ops>
NewtonResult newton(ImplicitAlong<I>& F, const Ops& ops, I& X, I dx, long& work, long limit) {
  bool proved = false;
  for (int iter = 0; iter < 80; ++iter) {
    const I m = ops.mid(X);
    const I fm = F.value(m);
    if (ops.empty(fm)) return NewtonResult::stuck;  // F undefined at m: leave it to splitting
    const I N = m - fm / dx;
    const I Xn = ops.meet(X, N);
    if (ops.empty(Xn)) return proved ? NewtonResult::proved : NewtonResult::none;
    if (!proved && ops.inside(N, X)) proved = true;
    const bool shrank = ops.shrank(Xn, X);
    X = Xn;
    if (!shrank || !ops.splittable(X)) break;
    if (++work > limit) break;
    const Dual<I, 1> b = F.both(X, ops);  // a tighter F' on the narrower X
    if (ops.has_zero(b.d[0]) || !F.continuous) break;  // cannot happen on a subset; kept for safety
    dx = b.d[0];
  }
  return proved ? NewtonResult::proved : NewtonResult::stuck;
}

}  // namespace detail

// The roots of F* on `range` (an interval of t). mode first: stops at the first isolated
// root with nothing unresolved before it.
template <class I, class Ops>
[[nodiscard]] RootSearch<I> find_roots(ImplicitAlong<I>& F, const Ops& ops, const I& range, Mode mode,
                                       long limit = implicit_work_limit) {
  struct Piece {
    I enc;   // where its roots are (narrowed by Newton)
    I tile;  // the piece of the bisection it came from: tiles of neighbours touch
    int kind;  // 0 isolated, 1 stuck monotone, 2 unresolved
  };
  RootSearch<I> out;
  std::vector<Piece> pieces;
  std::vector<I> stack{range};
  auto done_first = [&] {
    return mode != Mode::all && !pieces.empty() && pieces.back().kind == 0 &&
           std::all_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.kind == 0; });
  };
  while (!stack.empty() && !done_first()) {
    I X = stack.back();
    stack.pop_back();
    if (++out.work > limit) {
      // the rest of the range, from X on, is one unresolved region
      I rest = X;
      for (const I& s : stack) rest = ops.hull(rest, s);
      pieces.push_back({rest, rest, 2});
      out.work_limit = true;
      stack.clear();
      break;
    }
    const Dual<I, 1> b = F.both(X, ops);
    if (ops.empty(b.v) || !ops.has_zero(b.v)) continue;  // no root on X
    // the mean-value form F(m) + F'(X)·(X − m) encloses F on X where F is smooth, and is far
    // tighter than F(X) on narrow X (the natural extension overestimates a formula whose
    // terms nearly cancel, e.g. along a grazing ray): no root where it excludes 0
    if (F.continuous && ops.splittable(X)) {
      const I fd = b.d[0];
      const I m = ops.mid(X);
      const I centred = F.value(m) + fd * (X - m);
      if (!ops.has_zero(centred)) continue;
    }
    if (!ops.has_zero(b.d[0]) && F.continuous) {
      I Y = X;
      const auto r = detail::newton(F, ops, Y, b.d[0], out.work, limit);
      if (r == detail::NewtonResult::none) continue;
      if (r == detail::NewtonResult::proved) {
        pieces.push_back({Y, X, 0});
        continue;
      }
      // Newton stalled: split X only where F at the centre of Y has a sign (the halves
      // can then be told apart); where it has none, the piece is as narrow as F's
      // evaluation allows (a near-tangency, or a root on a split point) and stays an
      // unproved piece. X, not the narrowed Y, is what is split, and each piece keeps its
      // tile X, so that pieces whose tiles touch are found as one run (a root on a split
      // point leaves one narrow unproved piece on either side of it).
      if (ops.splittable(Y) && !ops.near_floor(Y) && !ops.has_zero(F.value(ops.mid(Y)))) {
        ++out.work;
        auto [l, h] = ops.split(X);
        stack.push_back(h);
        stack.push_back(l);
      } else {
        pieces.push_back({Y, X, 1});
      }
      continue;
    }
    if (ops.splittable(X)) {
      auto [l, h] = ops.split(X);
      stack.push_back(h);
      stack.push_back(l);
    } else {
      pieces.push_back({X, X, 2});
    }
  }
  // Runs of unproved pieces that touch become one; a monotone run is tried once more.
  for (std::size_t i = 0; i < pieces.size();) {
    if (pieces[i].kind == 0) {
      out.items.push_back({pieces[i].enc, true});
      ++i;
      continue;
    }
    I H = pieces[i].enc, T = pieces[i].tile;
    bool monotone = pieces[i].kind == 1;
    std::size_t j = i + 1;
    while (j < pieces.size() && pieces[j].kind != 0 && ops.touch(T, pieces[j].tile)) {
      H = ops.hull(H, pieces[j].enc);
      T = ops.hull(T, pieces[j].tile);
      monotone = monotone && pieces[j].kind == 1;
      ++j;
    }
    bool resolved = false;
    if (monotone && !(out.work_limit && j == pieces.size())) {
      I Y = ops.inflate(H);
      const Dual<I, 1> b = F.both(Y, ops);
      ++out.work;
      if (!ops.empty(b.v) && !ops.has_zero(b.d[0]) && F.continuous) {
        const auto r = detail::newton(F, ops, Y, b.d[0], out.work, limit + 64);
        if (r == detail::NewtonResult::none) resolved = true;  // no root after all
        else if (r == detail::NewtonResult::proved) {
          // one root in the inflated box: an isolated neighbour overlapping it is the same root
          const bool same_as_prev = !out.items.empty() && out.items.back().isolated && ops.overlap(out.items.back().enc, Y);
          const bool same_as_next = j < pieces.size() && pieces[j].kind == 0 && ops.overlap(pieces[j].enc, Y);
          if (!same_as_prev && !same_as_next) out.items.push_back({Y, true});
          resolved = true;
        }
      }
    }
    if (!resolved) out.items.push_back({H, false});
    i = j;
  }
  return out;
}

}  // namespace raycert
