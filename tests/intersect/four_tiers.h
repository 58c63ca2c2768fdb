// One typed test body over the four tiers, for every primitive's own test file
// (tests/intersect/P_test.cpp): rays whose first hit is known exactly before any tier
// runs, and rays known to miss — on the shape in base position and in an exact pose
// (exact_pose: the transformed paths of every tier).
//
// A known hit is built from a point P on the shape with dyadic coordinates and the
// outward direction n there (a surface: either side): a direction d with d·n < 0, well
// away from grazing (d·n ≤ −0.3·|d|·|n|), and t = 2^k; the origin O = P − t·d is checked
// to be exact in double (a TwoSum residual of 0), so the ray O + t·d reaches P at exactly
// t. For a convex solid, or a surface the ray's line meets once, nothing is met before P:
// the first hit is (t, P), independently of every tier. A known miss starts at P + s·n
// and runs along n, leaving the supporting plane at P behind (a convex shape lies in
// n·(X − P) ≤ 0; a plane, triangle or polygon in n·(X − P) = 0). A non-convex shape
// qualifies at points of its convex hull's boundary (the torus's outer half), whose
// tangent plane supports it.
//
// What each tier must do (capability flags of the tier types below):
//   exact, certified  the hit, t and the point bit for bit; mode any hits; mode all
//                     gives the shape's number of events, the first at t and of the
//                     expected kind, none inside at tmin; the unit normal along the
//                     known one in modes first and all; every miss a miss (all modes)
//   robust            the hit, |t̂ − t| ≤ the t_err it reports; every miss a miss
//   fast              the hit, |t̂ − t| ≤ 2^-30·t on these well-conditioned rays
//                     (measured, not promised elsewhere); every miss a miss
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/exact/trace.h"

namespace raycert::test {

struct FastTier {
  static constexpr Tier tier = Tier::fast;
  static constexpr bool exact_answers = false, bounded = false;
};
struct RobustTier {
  static constexpr Tier tier = Tier::robust;
  static constexpr bool exact_answers = false, bounded = true;
};
struct CertifiedTier {
  static constexpr Tier tier = Tier::certified;
  static constexpr bool exact_answers = true, bounded = true;
};
struct ExactTier {
  static constexpr Tier tier = Tier::exact;
  static constexpr bool exact_answers = true, bounded = true;
};
using FourTiers = ::testing::Types<FastTier, RobustTier, CertifiedTier, ExactTier>;

// A point on the shape with dyadic coordinates and the outward direction there.
struct SurfacePoint {
  Vec3d p, n;
};

struct KnownHit {
  Ray ray;
  double t;
  Vec3d point;
  Vec3d normal;  // the outward direction at the point (any length)
};

struct KnownRays {
  std::vector<KnownHit> hits;
  std::vector<Ray> misses;
};

// a − b when it is exact in double (the TwoSum residual is 0)
inline bool exact_difference(double a, double b, double& out) {
  const double s = a - b, bb = s - a;
  out = s;
  return (a - (s - bb)) + (-b - bb) == 0 && std::isfinite(s);
}

// `count` known hits and as many misses from the given points (asserted: a point list that
// yields no usable direction fails instead of looping).
inline KnownRays known_rays(Rng& rng, const std::vector<SurfacePoint>& points, int count) {
  KnownRays out;
  for (long tries = 0; int(out.hits.size()) < count && tries < 1000L * count; ++tries) {
    const SurfacePoint& sp = points[rng.integer<std::size_t>(0, points.size() - 1)];
    // a direction of small dyadic components, entering well away from grazing
    Vec3d d;
    for (int i = 0; i < 3; ++i) d[i] = double(rng.integer(-8, 8)) / 4;
    const double dn = dot(d, sp.n);
    if (!(dn < -0.3 * std::sqrt(dot(d, d) * dot(sp.n, sp.n)))) continue;
    const double t = std::ldexp(1.0, rng.integer(-3, 6));
    Vec3d o;
    bool exact = true;
    for (int i = 0; i < 3; ++i) exact = exact && exact_difference(sp.p[i], t * d[i], o[i]);
    if (!exact) continue;
    out.hits.push_back({Ray{o, d}, t, sp.p, sp.n});
    // the miss: from beyond P along n
    const double s = std::ldexp(1.0, rng.integer(-4, 3));
    out.misses.push_back(Ray{sp.p + s * sp.n, sp.n});
  }
  EXPECT_EQ(int(out.hits.size()), count) << "the surface points gave too few usable rays";
  return out;
}

// What mode all must give on a known hit in exact and certified: the number of events
// (a convex solid: enter and leave; a family of planes: one per plane; a surface met once:
// one) and the first one's kind. at_least: count is a minimum and the number is even (a
// non-convex solid met at a point of its convex hull, the torus: one or two passes
// through the tube).
struct AllEvents {
  std::size_t count;
  EventKind first;
  bool at_least = false;
};

// The object's pose for the transformed variant: an axis permutation with power-of-two
// scales and a dyadic translation, X' = (2y + 1, z/2 − 2, x + 1/2), so that every point,
// normal and mapped ray stays exact and the known answers carry over.
inline Transform exact_pose() {
  return make_transform({0, 2, 0, 1, 0, 0, 0.5, -2, 1, 0, 0, 0.5, 0, 0, 0, 1});
}
inline std::vector<SurfacePoint> posed(const std::vector<SurfacePoint>& pts) {
  std::vector<SurfacePoint> out;
  for (const SurfacePoint& sp : pts)
    // the point by M, the normal by (M⁻¹)ᵀ
    out.push_back({{2 * sp.p.y + 1, 0.5 * sp.p.z - 2, sp.p.x + 0.5}, {0.5 * sp.n.y, 2 * sp.n.z, sp.n.x}});
  return out;
}

// The typed body: every known ray through `o` in tier T (flags above).
template <class T>
void expect_known_rays(const Object& o, const KnownRays& k, AllEvents all_events) {
  const Query first{Mode::first, out::t | out::point}, any{Mode::any, out::t}, all{Mode::all, out::t};
  certified::Stats st;
  for (const KnownHit& c : k.hits) {
    const auto h = intersect(o, c.ray, first, T::tier, &st);
    ASSERT_TRUE(h) << tier_name(T::tier) << " misses a known hit: " << describe(c.ray);
    if constexpr (T::exact_answers) {
      EXPECT_TRUE(same_bits(h->t, c.t)) << std::hexfloat << h->t << " vs " << c.t << " " << describe(c.ray);
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(h->point[i], c.point[i])) << describe(c.ray);
      EXPECT_TRUE(intersect(o, c.ray, any, T::tier, &st)) << describe(c.ray);
      const Crossings x = crossings(o, c.ray, all, T::tier, &st);
      if (all_events.at_least) {
        ASSERT_GE(x.events.size(), all_events.count) << describe(c.ray);
        EXPECT_EQ(x.events.size() % 2, 0u) << describe(c.ray);
      } else {
        ASSERT_EQ(x.events.size(), all_events.count) << describe(c.ray);
      }
      EXPECT_TRUE(same_bits(x.events.front().hit.t, c.t)) << describe(c.ray);
      EXPECT_EQ(int(x.events.front().kind), int(all_events.first)) << describe(c.ray);
      EXPECT_FALSE(x.inside_at_tmin) << describe(c.ray);
      // the unit normal, in modes first and all, along the known normal (either sign: a
      // surface's own orientation, a mesh's winding)
      const Vec3d n = (1 / std::sqrt(dot(c.normal, c.normal))) * c.normal;
      const auto hn = intersect(o, c.ray, Query{Mode::first, out::t | out::normal}, T::tier, &st);
      ASSERT_TRUE(hn && (hn->has & out::normal)) << describe(c.ray);
      EXPECT_NEAR(std::abs(dot(hn->normal, n)), 1.0, 1e-14) << describe(c.ray);
      const Crossings xn = crossings(o, c.ray, Query{Mode::all, out::t | out::normal}, T::tier, &st);
      ASSERT_FALSE(xn.events.empty()) << describe(c.ray);
      EXPECT_TRUE(xn.events.front().hit.has & out::normal) << describe(c.ray);
      EXPECT_NEAR(std::abs(dot(xn.events.front().hit.normal, n)), 1.0, 1e-14) << describe(c.ray);
    } else if constexpr (T::bounded) {
      EXPECT_LE(std::abs(h->t - c.t), h->t_err) << std::hexfloat << h->t << " vs " << c.t << " " << describe(c.ray);
    } else {
      EXPECT_LE(std::abs(h->t - c.t), 0x1p-30 * c.t) << std::hexfloat << h->t << " vs " << c.t << " " << describe(c.ray);
    }
  }
  for (const Ray& r : k.misses) {
    EXPECT_FALSE(intersect(o, r, first, T::tier, &st)) << tier_name(T::tier) << " hits a known miss: " << describe(r);
    if constexpr (T::exact_answers) {
      EXPECT_FALSE(intersect(o, r, any, T::tier, &st)) << describe(r);
      EXPECT_TRUE(crossings(o, r, all, T::tier, &st).events.empty()) << describe(r);
    }
  }
  // certified counted every ray it was asked
  if constexpr (T::tier == Tier::certified) {
    EXPECT_GT(st.rays, 0);
  }
}

// Shorthand: `count` known rays of each kind through the object made from `shape`, in
// base position and in the exact pose.
template <class T, class S>
void expect_known_rays(const S& shape, const std::vector<SurfacePoint>& points, AllEvents all_events,
                       std::uint64_t seed, int count = 200) {
  Rng rng(seed);
  {
    SCOPED_TRACE("in base position");
    expect_known_rays<T>(make_object("shape", shape), known_rays(rng, points, count), all_events);
  }
  {
    SCOPED_TRACE("transformed");
    expect_known_rays<T>(make_object("shape", shape, exact_pose()), known_rays(rng, posed(points), count), all_events);
  }
}

}  // namespace raycert::test
