// The constructors of parallel planes, the convex polyhedron and the box
// (shapes/parallel_planes.h, convex_polyhedron.h, box.h).
#include "raycert/shapes/box.h"
#include "raycert/shapes/convex_polyhedron.h"
#include "raycert/shapes/parallel_planes.h"

#include <algorithm>
#include <cmath>

#include "raycert/core/error.h"
#include "raycert/shapes/validate_impl.h"

namespace raycert {
using detail::require_finite;
using detail::unit;
namespace {

bool is_zero(const Vec3d& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

}  // namespace

ParallelPlanes make_parallel_planes(const Vec3d& normal, std::vector<double> d, const std::string& field) {
  require_finite(normal, field + ".normal");
  if (is_zero(normal)) throw InputError(field + ".normal", "zero normal");
  if (d.empty()) throw InputError(field + ".d", "no offsets");
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!std::isfinite(d[i])) throw InputError(field + ".d[" + std::to_string(i) + "]", "is not finite");
  return {normal, std::move(d), unit(normal)};
}

ConvexPolyhedron make_convex_polyhedron(std::vector<HalfSpace> planes, const std::string& field) {
  if (planes.empty()) throw InputError(field + ".planes", "no planes: the polyhedron would be all of space");
  ConvexPolyhedron p;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const std::string f = field + ".planes[" + std::to_string(i) + "]";
    require_finite(planes[i].n, f);
    if (!std::isfinite(planes[i].d)) throw InputError(f, "d is not finite");
    if (is_zero(planes[i].n)) throw InputError(f, "zero normal");
    p.unit_normals.push_back(unit(planes[i].n));
  }
  p.planes = std::move(planes);
  return p;
}

Box make_box(const Vec3d& min, const Vec3d& max, const std::string& field) {
  require_finite(min, field + ".min");
  require_finite(max, field + ".max");
  for (int i = 0; i < 3; ++i)
    if (min[i] > max[i]) throw InputError(field + ".min", "min[" + std::to_string(i) + "] > max[" + std::to_string(i) + "]: empty box");
  return {min, max, box_planes(min, max)};
}

ConvexPolyhedron box_planes(const Vec3d& bmin, const Vec3d& bmax) {
  std::vector<HalfSpace> h;
  for (int i = 0; i < 3; ++i) {
    Vec3d n{};
    n[i] = 1;
    h.push_back({n, -bmax[i]});  // x_i − max_i ≤ 0
    n[i] = -1;
    h.push_back({n, bmin[i]});  // −x_i + min_i ≤ 0
  }
  return make_convex_polyhedron(std::move(h));
}

}  // namespace raycert
