// The certified mesh walk's line test (src/raycert/intersect/line_filter.h) against the
// exact tier: `miss` only where the exact line misses the closed triangle, `inside` only
// where it crosses the interior, and neither on lines exactly through a vertex or an edge
// point (where every exact edge function that is not zero is of one sign, and one is zero).
#include <gtest/gtest.h>

#include <cmath>

#include "raycert/core/dd.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/line_filter.h"
#include "raycert/sets/rng.h"

namespace raycert {
namespace {

using detail::LineVerdict;

// The exact answer for the whole line (t from −2^400, no end): true with the hit's
// boundary flag when the line meets the closed triangle.
std::optional<bool> exact_line(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Ray& r) {
  exact::ExactRay e = exact::exact_ray(r);
  e.tmin = -mpq_class(mpz_class(1) << 400);
  e.tmax.reset();
  const auto h = exact::intersect_exact_triangle(a, b, c, e, Query{Mode::first, out::t});
  if (!h) return std::nullopt;
  return h->hit.boundary;
}

// x + y when every component's sum is exact (TwoSum's error term zero), else empty.
std::optional<Vec3d> exact_sum(const Vec3d& x, const Vec3d& y) {
  Vec3d s;
  for (int i = 0; i < 3; ++i) {
    const DD d = two_sum(x[i], y[i]);
    if (d.lo != 0) return std::nullopt;
    s[i] = d.hi;
  }
  return s;
}

struct Counts {
  long miss = 0, inside = 0, undecided = 0;
};

// One triangle and ray: the verdict agrees with exact; the counts say how often each came.
void check(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Ray& r, Counts& n) {
  const detail::LineFrame f(r, true);
  const LineVerdict v = detail::line_verdict(f, a, b, c);
  const std::optional<bool> x = exact_line(a, b, c, r);
  switch (v) {
    case LineVerdict::miss:
      ++n.miss;
      EXPECT_FALSE(x.has_value()) << "miss, but the exact line meets the triangle";
      break;
    case LineVerdict::inside:
      ++n.inside;
      EXPECT_TRUE(x.has_value() && !*x) << "inside, but the exact line " << (x ? "meets its boundary" : "misses");
      break;
    case LineVerdict::undecided: ++n.undecided; break;
  }
}

// Triangles with unrounded-looking corners (no dyadic structure), and rays aimed exactly at
// a corner or at an edge point (the corner or an exactly representable midpoint, with
// p1 = target − P0 exact), or at random points near the triangle.
TEST(LineFilter, AgreesWithExactAndLeavesEdgesAndVerticesUndecided) {
  sets::Rng rng(2026);
  Counts random, degenerate;
  long aimed = 0;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, int(rng.integer(-20, 20)));
    const Vec3d a = scale * rng.in_box(-1, 1), b = scale * rng.in_box(-1, 1), c = scale * rng.in_box(-1, 1);
    const Vec3d o = scale * rng.in_box(-4, 4);
    // near the triangle: barycentric weights slightly outside [0, 1] too
    const double u = rng.uniform(-0.2, 1.2), v = rng.uniform(-0.2, 1.2);
    const Vec3d p = a + u * (b - a) + v * (c - a);
    check(a, b, c, Ray{o, p - o, 0, INFINITY}, random);
    // exactly at a corner or an edge midpoint
    const Vec3d corners[3] = {a, b, c};
    const int k = int(rng.integer(0, 5));
    Vec3d t = corners[k % 3];
    if (k >= 3) {
      const auto sum = exact_sum(t, corners[(k + 1) % 3]);
      if (!sum) continue;  // the midpoint would round: draw again
      t = 0.5 * *sum;
    }
    const auto dd = exact_sum(t, -o);
    if (!dd) continue;  // p1 = target − P0 would round
    const Vec3d d = *dd;
    ++aimed;
    const LineVerdict lv = detail::line_verdict(detail::LineFrame(Ray{o, d, 0, INFINITY}, true), a, b, c);
    EXPECT_EQ(lv, LineVerdict::undecided) << "a line exactly through a corner or an edge point, i = " << i;
    check(a, b, c, Ray{o, d, 0, INFINITY}, degenerate);
  }
  // the test has teeth: the filter decides most random rays, and some aimed rays ran
  EXPECT_GT(random.miss, 2000);
  EXPECT_GT(random.inside, 2000);
  EXPECT_LT(random.undecided, 200);
  EXPECT_GT(aimed, 2000);
  EXPECT_EQ(degenerate.undecided, aimed);
}

// A ray outside the certified range, or with a zero direction, decides nothing here.
TEST(LineFilter, AnUnusableFrameDecidesNothing) {
  const Vec3d a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(detail::line_verdict(detail::LineFrame(Ray{{0.2, 0.2, 1}, {0, 0, -1}, 0, INFINITY}, false), a, b, c),
            LineVerdict::undecided);
  EXPECT_EQ(detail::line_verdict(detail::LineFrame(Ray{{0.2, 0.2, 1}, {0, 0, 0}, 0, INFINITY}, true), a, b, c),
            LineVerdict::undecided);
  EXPECT_EQ(detail::line_verdict(detail::LineFrame(Ray{{0.2, 0.2, 1}, {0, 0, -1}, 0, INFINITY}, true), a, b, c),
            LineVerdict::inside);
  EXPECT_EQ(detail::line_verdict(detail::LineFrame(Ray{{2, 2, 1}, {0, 0, -1}, 0, INFINITY}, true), a, b, c),
            LineVerdict::miss);
}

}  // namespace
}  // namespace raycert
