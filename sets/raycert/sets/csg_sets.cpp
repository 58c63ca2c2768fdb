#include "raycert/sets/csg_sets.h"

#include <cmath>

#include "raycert/sets/rng.h"
#include "raycert/shapes/box.h"
#include "raycert/shapes/cylinder.h"
#include "raycert/shapes/sphere.h"

namespace raycert::sets {
namespace {

constexpr double kHoleRadius = 0.375;
constexpr int kHolesPerAxis = 6;
double hole_centre(int k) { return -2.5 + k; }

// The unit cylinder about z, scaled to the hole's radius, its axis turned onto `axis` and
// moved to (c, −c) in the other two coordinates (in cyclic order after the axis).
Transform hole_transform(int axis, double c) {
  std::array<double, 16> m{};
  m[15] = 1;
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // the object's x and y go to these
  m[std::size_t(4 * a + 0)] = kHoleRadius;
  m[std::size_t(4 * b + 1)] = kHoleRadius;
  m[std::size_t(4 * axis + 2)] = 1;
  m[std::size_t(4 * a + 3)] = c;
  m[std::size_t(4 * b + 3)] = -c;
  return make_transform(m);
}

Object drilled_block() {
  std::vector<Object> cut = {make_object("block", make_box({-4, -4, -4}, {4, 4, 4}))};
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < kHolesPerAxis; ++k)
      cut.push_back(make_object("hole" + std::to_string(axis) + std::to_string(k), make_cylinder(-INFINITY, INFINITY),
                                hole_transform(axis, hole_centre(k))));
  std::vector<Object> part = {make_csg("drilled", CsgOp::difference, std::move(cut)),
                              make_object("knob", make_sphere({4, 4, 4}, 1.5))};
  return make_csg("part", CsgOp::union_, std::move(part));
}

Object shared_faces() {
  std::vector<Object> ab = {make_object("a", make_box({0, 0, 0}, {1, 1, 1})),
                            make_object("b", make_box({1, 0, 0}, {2, 1, 1}))};
  std::vector<Object> all = {make_csg("ab", CsgOp::union_, std::move(ab)),
                             make_object("c", make_box({0.5, 0.25, -1}, {1.5, 0.75, 2}))};
  return make_csg("part", CsgOp::difference, std::move(all));
}

ObjectSet uniform(CsgKind k, std::uint64_t seed, long n) {
  ObjectSet o;
  o.objects.push_back(csg_object(k));
  Rng rng(seed);
  const double lo = k == CsgKind::drilled ? -4 : -0.25, hi = k == CsgKind::drilled ? 5.5 : 2.25;
  for (long i = 0; i < n; ++i) {
    const Vec3d a = rng.in_box(-9, 9), target = rng.in_box(lo, hi);
    o.items.push_back({0, Ray{a, target - a}});
  }
  return o;
}

double ulp_aside(Rng& rng, double x) {
  switch (rng.integer(0, 2)) {
    case 0: return x;
    case 1: return std::nextafter(x, INFINITY);
    default: return std::nextafter(x, -INFINITY);
  }
}

// along a hole's wall, or across the hole tangent to it, at a random hole; a third exact,
// the others 1 ulp aside
ObjectSet grazing(CsgKind k, std::uint64_t seed, long n) {
  ObjectSet o;
  o.objects.push_back(csg_object(k));
  Rng rng(seed);
  for (long i = 0; i < n; ++i) {
    const int axis = rng.integer(0, 2), a = (axis + 1) % 3, b = (axis + 2) % 3;
    const double c = hole_centre(rng.integer(0, kHolesPerAxis - 1));
    Vec3d p{}, d{};
    const double s = rng.integer(0, 1) ? 1.0 : -1.0;
    if (rng.integer(0, 1) == 0) {
      // along the wall: the line of points at distance r from the axis, at a = c ± r
      p[a] = c + s * kHoleRadius;
      p[b] = -c;
      p[axis] = -9;
      d[axis] = 1;
    } else {
      // across the hole, touching its wall at one point: along b at a = c ± r
      p[a] = c + s * kHoleRadius;
      p[b] = -9;
      p[axis] = rng.uniform(-5, 5);
      d[b] = 1;
    }
    p[a] = ulp_aside(rng, p[a]);
    o.items.push_back({0, Ray{p, d}});
  }
  return o;
}

// through dyadic points of the shared face, of C's faces inside A ∪ B, and of their edges
ObjectSet through_faces(CsgKind k, std::uint64_t seed, long n) {
  ObjectSet o;
  o.objects.push_back(csg_object(k));
  Rng rng(seed);
  const auto dyadic = [&](double lo, double hi) { return lo + (hi - lo) * rng.integer(0, 64) / 64.0; };
  for (long i = 0; i < n; ++i) {
    Vec3d p;
    switch (rng.integer(0, 3)) {
      case 0: p = {1, dyadic(0, 1), dyadic(0, 1)}; break;                    // the shared face
      case 1: p = {dyadic(0.5, 1.5), rng.integer(0, 1) ? 0.25 : 0.75, dyadic(0, 1)}; break;  // C's y faces
      case 2: p = {rng.integer(0, 1) ? 0.5 : 1.5, dyadic(0.25, 0.75), dyadic(0, 1)}; break;  // C's x faces
      default: p = {1, rng.integer(0, 1) ? 0.25 : 0.75, dyadic(0, 1)}; break;              // their edges
    }
    Vec3d d = rng.in_box(-1, 1);
    if (rng.integer(0, 3) == 0) d = {rng.integer(0, 1) ? 1.0 : -1.0, 0, 0};  // across x = 1, head on
    o.items.push_back({0, Ray{p - 3 * d, d}});
  }
  return o;
}

bool always(CsgKind) { return true; }
bool drilled_only(CsgKind k) { return k == CsgKind::drilled; }
bool shared_only(CsgKind k) { return k == CsgKind::shared; }

}  // namespace

const char* csg_kind_name(CsgKind k) {
  switch (k) {
    case CsgKind::drilled: return "drilled block";
    case CsgKind::shared: return "shared faces";
  }
  return "?";
}

Object csg_object(CsgKind k) { return k == CsgKind::drilled ? drilled_block() : shared_faces(); }

const std::vector<NamedCsgSet>& csg_sets() {
  static const std::vector<NamedCsgSet> s = {
      {"uniform", uniform, always}, {"grazing", grazing, drilled_only}, {"through-faces", through_faces, shared_only}};
  return s;
}

}  // namespace raycert::sets
