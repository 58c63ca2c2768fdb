// The logic the cylinder and the cone share in every tier.
//
// Along the ray, the solid is the set of t where the side's F(t) = A·t² + 2B·t + C ≤ 0
// (cylinder F = x² + y² − 1, cone F = x² + y² − z²) and zmin ≤ z0 + t·z1 ≤ zmax. Each
// tier classifies the side's set (SideSet) and the slab's (SlabSet) with its own
// arithmetic; `combine` intersects them and `events` lists the boundary points in
// [tmin, tmax], written once over the tier's number type and comparison (a kernel):
//   K::N                                  the tier's number (double, a double with a
//                                         bound, a bounded double-double, an exact root)
//   std::optional<int> K::cmp(a, b)       sign(a − b); empty when the tier cannot decide
//   void K::widen(N& chosen, const N& o)  called when `chosen` was picked as the larger
//                                         (or smaller) of chosen and o: robust widens
//                                         its bound when the two are within their bounds
// A tie between the side and a cap is the rim: the cap is reported, boundary = true.
#pragma once

#include <cstdint>
#include <optional>

#include "raycert/core/query.h"

namespace raycert::detail {

// A list of at most Cap elements without allocation (pieces ≤ 2, events ≤ 6).
template <class T, int Cap>
struct Few {
  T v[Cap];
  int n = 0;
  void push_back(const T& x) { v[n++] = x; }
  [[nodiscard]] bool empty() const { return n == 0; }
  [[nodiscard]] int size() const { return n; }
  const T& front() const { return v[0]; }
  const T& operator[](int i) const { return v[i]; }
  const T* begin() const { return v; }
  const T* end() const { return v + n; }
};

enum class Surf : std::uint8_t { side, lo, hi, apex };

// {t : F(t) ≤ 0}: none, all t, [r0, r1], (−∞, r0] ∪ [r1, ∞), (−∞, r0], [r0, ∞), the single
// point r0 (a double root: tangency), or all t with the ray lying in the surface.
// outside with `double_root` is (−∞, r0] ∪ [r0, ∞): all t, touching at r0 (the cone's
// apex passed through from inside).
template <class N>
struct SideSet {
  enum Kind : std::uint8_t { none, all, between, outside, below, above, point, on_surface };
  Kind kind = none;
  N r0{}, r1{};
  bool double_root = false;
};

// {t : zmin ≤ z(t) ≤ zmax}: none, all t, all t in the plane of a cap (in_lo, in_hi), or
// [c0, c1] with c0 on surface s0 and c1 on s1 (an empty end is infinite).
template <class N>
struct SlabSet {
  enum Kind : std::uint8_t { none, all, in_lo, in_hi, between };
  Kind kind = all;
  std::optional<N> c0, c1;
  Surf s0 = Surf::lo, s1 = Surf::hi;
};

// [c0, c1] from the caps' t (empty: that cap is absent) in the order of the ray's z1
// (rising: zmin's cap first).
template <class N>
void order_caps(SlabSet<N>& z, const std::optional<N>& tlo, const std::optional<N>& thi, bool rising) {
  z.kind = SlabSet<N>::between;
  z.c0 = rising ? tlo : thi;
  z.c1 = rising ? thi : tlo;
  z.s0 = rising ? Surf::lo : Surf::hi;
  z.s1 = rising ? Surf::hi : Surf::lo;
}

template <class N>
struct End {
  std::optional<N> t;  // empty: infinite
  Surf surf = Surf::side;
  bool boundary = false;  // the rim
  bool tangent = false;   // a double root of the side lies here
};

// One interval of the ray inside the closed solid.
template <class N>
struct Piece {
  End<N> a, b;
  bool point = false;       // a = b: the ray only touches the solid
  bool degenerate = false;  // the ray lies in the surface (side or a cap's plane) throughout
  Surf dsurf = Surf::side;  // degenerate: the surface it lies in
  std::optional<N> pinch;   // a double root strictly inside: a touch (the cone's apex)
};

template <class N>
struct CEvent {
  N t;
  Surf surf = Surf::side;
  EventKind kind = EventKind::enter;
  bool boundary = false, tangent = false, degenerate = false;
};

template <class K>
struct Capped {
  using N = typename K::N;

  // the larger (want_max) or smaller of two ends; a tie goes to the cap b (the rim)
  static std::optional<End<N>> pick(const K& k, const End<N>& side, const End<N>& cap, bool want_max) {
    if (!side.t) return cap;
    if (!cap.t) return side;
    const auto c = k.cmp(*side.t, *cap.t);
    if (!c) return std::nullopt;
    const bool chose_side = *c != 0 && ((*c > 0) == want_max);
    End<N> out = chose_side ? side : cap;
    if (*c == 0) {
      out.boundary = true;
      out.tangent = side.tangent || cap.tangent;
    }
    k.widen(*out.t, chose_side ? *cap.t : *side.t);
    return out;
  }

  // The pieces of the ray inside the solid, in increasing t; empty optional: undecided.
  static std::optional<Few<Piece<N>, 2>> combine(const K& k, const SideSet<N>& s, const SlabSet<N>& z) {
    Few<Piece<N>, 2> sv, out;
    const End<N> inf{};
    auto end_at = [](const N& t, bool tangent = false) { return End<N>{t, Surf::side, false, tangent}; };
    auto piece = [](const End<N>& a, const End<N>& b, bool point = false, bool degenerate = false) {
      Piece<N> p;
      p.a = a;
      p.b = b;
      p.point = point;
      p.degenerate = degenerate;
      return p;
    };
    switch (s.kind) {
      case SideSet<N>::none: return out;
      case SideSet<N>::all: sv.push_back(piece(inf, inf)); break;
      case SideSet<N>::on_surface: sv.push_back(piece(inf, inf, false, true)); break;
      case SideSet<N>::between: sv.push_back(piece(end_at(s.r0), end_at(s.r1))); break;
      case SideSet<N>::point: sv.push_back(piece(end_at(s.r0, true), end_at(s.r0, true), true)); break;
      case SideSet<N>::below: sv.push_back(piece(inf, end_at(s.r0))); break;
      case SideSet<N>::above: sv.push_back(piece(end_at(s.r0), inf)); break;
      case SideSet<N>::outside:
        if (s.double_root) {
          Piece<N> p = piece(inf, inf);
          p.pinch = s.r0;
          sv.push_back(p);
        } else {
          sv.push_back(piece(inf, end_at(s.r0)));
          sv.push_back(piece(end_at(s.r1), inf));
        }
        break;
    }
    if (z.kind == SlabSet<N>::none) return out;
    End<N> za{}, zb{};
    za.surf = Surf::lo;
    zb.surf = Surf::hi;
    const bool zdeg = z.kind == SlabSet<N>::in_lo || z.kind == SlabSet<N>::in_hi;
    if (z.kind == SlabSet<N>::between) {
      za = {z.c0, z.s0};
      zb = {z.c1, z.s1};
    }
    for (const Piece<N>& p : sv) {
      const auto a = pick(k, p.a, za, true);
      const auto b = pick(k, p.b, zb, false);
      if (!a || !b) return std::nullopt;
      Piece<N> q = piece(*a, *b, p.point, p.degenerate || zdeg);
      q.dsurf = p.dsurf;
      if (zdeg) q.dsurf = z.kind == SlabSet<N>::in_lo ? Surf::lo : Surf::hi;
      if (q.a.t && q.b.t) {
        const auto c = k.cmp(*q.a.t, *q.b.t);
        if (!c) return std::nullopt;
        if (*c > 0) continue;  // empty
        if (*c == 0) q.point = true;
      }
      if (p.pinch && !q.point) {
        // inside [a, b]: a touch; on an end: that end is a tangent point
        const auto ca = q.a.t ? k.cmp(*p.pinch, *q.a.t) : std::optional<int>(1);
        const auto cb = q.b.t ? k.cmp(*p.pinch, *q.b.t) : std::optional<int>(-1);
        if (!ca || !cb) return std::nullopt;
        if (q.a.t) k.widen(*q.a.t, *p.pinch);
        if (q.b.t) k.widen(*q.b.t, *p.pinch);
        if (*ca == 0) q.a.tangent = true;
        else if (*cb == 0) q.b.tangent = true;
        else if (*ca > 0 && *cb < 0) q.pinch = p.pinch;
      }
      out.push_back(q);
    }
    return out;
  }

  // The boundary points in [tmin, tmax] (tmax empty: +∞), in increasing t, and whether
  // P(tmin) lies in the closed solid. A degenerate piece gives one touch at the first t
  // of its overlap with [tmin, tmax]. Empty optional: undecided.
  static std::optional<Few<CEvent<N>, 6>> events(const K& k, const Few<Piece<N>, 2>& pieces, const N& tmin,
                                                      const std::optional<N>& tmax, bool* inside_at_tmin) {
    Few<CEvent<N>, 6> out;
    bool inside = false;
    // -1: t < tmin, 0: in range, 1: t > tmax; empty: undecided
    auto where = [&](const N& t) -> std::optional<int> {
      const auto c0 = k.cmp(t, tmin);
      if (!c0) return std::nullopt;
      if (*c0 < 0) return -1;
      if (!tmax) return 0;
      const auto c1 = k.cmp(t, *tmax);
      if (!c1) return std::nullopt;
      return *c1 > 0 ? 1 : 0;
    };
    for (const Piece<N>& p : pieces) {
      std::optional<int> wa = -1, wb = 1;  // infinite ends
      if (p.a.t) wa = where(*p.a.t);
      if (p.b.t) wb = where(*p.b.t);
      if (!wa || !wb) return std::nullopt;
      bool a_le = true, b_ge = true;  // a ≤ tmin ≤ b: P(tmin) inside
      if (p.a.t) {
        const auto c = k.cmp(*p.a.t, tmin);
        if (!c) return std::nullopt;
        a_le = *c <= 0;
      }
      if (p.b.t) {
        const auto c = k.cmp(*p.b.t, tmin);
        if (!c) return std::nullopt;
        b_ge = *c >= 0;
      }
      if (a_le && b_ge) inside = true;
      if (p.degenerate) {
        if (*wb < 0 || *wa > 0) continue;
        CEvent<N> e{*wa == 0 ? *p.a.t : tmin, p.dsurf, EventKind::touch, true, false, true};
        out.push_back(e);
        continue;
      }
      auto push = [&](const End<N>& x, EventKind kind) {
        out.push_back({*x.t, x.surf, kind, x.boundary, x.tangent, false});
      };
      if (p.point) {
        if (*wa == 0) push(p.a, EventKind::touch);
        continue;
      }
      if (p.a.t && *wa == 0) push(p.a, EventKind::enter);
      if (p.pinch) {
        const auto w = where(*p.pinch);
        if (!w) return std::nullopt;
        if (*w == 0) out.push_back({*p.pinch, Surf::side, EventKind::touch, false, true, false});
      }
      if (p.b.t && *wb == 0) push(p.b, EventKind::leave);
    }
    if (inside_at_tmin) *inside_at_tmin = inside;
    return out;
  }
};

}  // namespace raycert::detail
