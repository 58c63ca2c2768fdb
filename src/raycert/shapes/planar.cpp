// The constructors of the planar shapes (shapes/plane.h, triangle.h, parallelogram.h),
// which share the validation and the double-double normal of shapes/patch.h.
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/triangle.h"

#include <algorithm>
#include <cmath>

#include "raycert/core/fp_constants.h"
#include "raycert/core/dd.h"
#include "raycert/core/error.h"
#include "raycert/shapes/validate_impl.h"
#include "raycert/core/expansion.h"

// The double-double normal is most of a patch's construction, and a mesh derives it for
// every triangle a ray hits in robust (trusted_normal). With std::fma a library call (the
// default build) it costs about twice what it costs with the instruction (measured: ~180
// against ~90 ns), so with GCC on x86-64 its component (cross_component) is compiled twice
// and the FMA version is chosen when the program loads, if the CPU has it. std::fma rounds
// correctly either way: the same bits (test MeshStorage.TrustedTriangleIsMakeTriangleBitForBit).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__FMA__)
#define RAYCERT_FMA_CLONES __attribute__((target_clones("fma", "default")))
#else
#define RAYCERT_FMA_CLONES
#endif

namespace raycert {
using detail::require_finite;
using detail::unit;
namespace {

// One component of a × b where a = p − q, b = r − s are taken exactly:
// (a_j b_k − a_k b_j) as an expansion of products of two-term differences.
struct CrossComponent {
  double value, lo;  // a double-double, value = fl(value + lo)
  double err;        // bound on |exact − (value + lo)|
  int sign;          // exact sign
};

// TwoProduct of two non-zero doubles is exact only when the product neither overflows nor
// comes near underflow; outside, the expansion's sign would be wrong (or NaN): the shape
// is refused.
bool product_exact(double p) { return fp::two_product_exact(p); }

// `in_range` null: the products are known to be in range (a trusted shape), and the
// exact sign is needed only where the double-double value's bound does not decide it.
RAYCERT_FMA_CLONES CrossComponent cross_component(DD aj, DD bk, DD ak, DD bj, bool* in_range) {
  const Bounded v = Bounded::exact(aj) * Bounded::exact(bk) - Bounded::exact(ak) * Bounded::exact(bj);
  if (!in_range) {
    if (v.is_exact_zero()) return {0, 0, 0, 0};
    if (const int s = v.sign(); s != 0) return {v.v.hi, v.v.lo, v.err, s};
  }
  double terms[16];
  int n = 0;
  auto add_product = [&](DD x, DD y, double s) {
    const double xs[2] = {x.hi, x.lo}, ys[2] = {y.hi, y.lo};
    for (double a : xs)
      for (double b : ys) {
        const DD p = two_prod(a, b);
        if (in_range && a != 0 && b != 0 && !product_exact(p.hi)) *in_range = false;
        terms[n++] = s * p.hi;
        terms[n++] = s * p.lo;
      }
  };
  add_product(aj, bk, 1.0);
  add_product(ak, bj, -1.0);
  if (in_range && !*in_range) return {0, 0, 0, 0};
  const int sign = exact_sign_of_sum(terms, terms + n);
  if (sign == 0) return {0, 0, 0, 0};
  return {v.v.hi, v.v.lo, v.err, sign};
}

void prepare_projection(const Vec3d& n, const Vec3d& e2, int& px, int& py, bool& v_on_x) {
  const int k = largest_axis(n);
  px = (k + 1) % 3;
  py = (k + 2) % 3;
  v_on_x = std::abs(e2[px]) >= std::abs(e2[py]);
}

// `field` null: a trusted patch (accepted before), built without the checks.
PlanarPatch make_patch(const Vec3d& v0, const Vec3d& p1, const Vec3d& p2, bool edges_given,
                       const std::string* field, const char* degenerate_msg) {
  PlanarPatch s;
  s.v0 = v0;
  DD e1[3], e2[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = edges_given ? DD{p1[i], 0} : two_sum(p1[i], -v0[i]);
    e2[i] = edges_given ? DD{p2[i], 0} : two_sum(p2[i], -v0[i]);
    if (field && (!std::isfinite(e1[i].hi) || !std::isfinite(e2[i].hi))) throw InputError(*field, "edge overflows");
    s.e1[i] = e1[i].hi;
    s.e2[i] = e2[i].hi;
  }
  s.v1 = edges_given ? Vec3d{} : p1;
  s.v2 = edges_given ? Vec3d{} : p2;
  bool zero = true, in_range = true;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const CrossComponent c = cross_component(e1[j], e2[k], e1[k], e2[j], field ? &in_range : nullptr);
    if (!in_range)
      throw InputError(*field, "products of the edge coordinates overflow or underflow (edges beyond about "
                               "2^500 or below 2^-480 are not supported: scale the scene)");
    s.n[i] = c.value;
    s.n_lo[i] = c.lo;
    s.n_err[i] = c.err;
    zero = zero && c.sign == 0;
  }
  if (zero && field) throw InputError(*field, degenerate_msg);
  s.unit_normal = unit(s.n);
  s.d = -dot(s.n, s.v0);
  prepare_projection(s.n, s.e2, s.proj_x, s.proj_y, s.solve_v_on_x);
  return s;
}

}  // namespace

PatchNormal trusted_normal(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2) {
  // make_patch's normal, trusted: the same operations, so the same bits
  DD e1[3], e2[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = two_sum(v1[i], -v0[i]);
    e2[i] = two_sum(v2[i], -v0[i]);
  }
  PatchNormal pn;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const CrossComponent c = cross_component(e1[j], e2[k], e1[k], e2[j], nullptr);
    pn.n[i] = c.value;
    pn.n_lo[i] = c.lo;
    pn.n_err[i] = c.err;
  }
  return pn;
}

Plane make_plane(const Vec3d& normal, double d, std::optional<PlaneFrame> frame, const std::string& field) {
  require_finite(normal, field + ".normal");
  if (!std::isfinite(d)) throw InputError(field + ".d", "is not finite");
  if (normal.x == 0 && normal.y == 0 && normal.z == 0) throw InputError(field + ".normal", "zero normal");
  Plane p;
  p.normal = normal;
  p.d = d;
  p.unit_normal = unit(normal);
  if (frame) {
    require_finite(frame->origin, field + ".origin");
    require_finite(frame->u, field + ".u");
    require_finite(frame->v, field + ".v");
    const std::string f_field = field + ".u";
    const PlanarPatch f = make_patch(frame->origin, frame->u, frame->v, true, &f_field,
                                     "frame vectors u and v are parallel");
    p.frame = frame;
    p.proj_x = f.proj_x;
    p.proj_y = f.proj_y;
    p.solve_v_on_x = f.solve_v_on_x;
  }
  return p;
}

Triangle make_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const std::string& field) {
  require_finite(v0, field + ".vertices[0]");
  require_finite(v1, field + ".vertices[1]");
  require_finite(v2, field + ".vertices[2]");
  Triangle t;
  const std::string v_field = field + ".vertices";
  static_cast<PlanarPatch&>(t) = make_patch(v0, v1, v2, false, &v_field, "the three vertices are collinear (zero area)");
  return t;
}

bool exactly_collinear(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2) {
  // make_patch's edges and normal signs, with its range checks: out of range is no verdict
  DD e1[3], e2[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = two_sum(v1[i], -v0[i]);
    e2[i] = two_sum(v2[i], -v0[i]);
    if (!std::isfinite(e1[i].hi) || !std::isfinite(e2[i].hi)) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    bool in_range = true;
    const CrossComponent c = cross_component(e1[j], e2[k], e1[k], e2[j], &in_range);
    if (!in_range || c.sign != 0) return false;
  }
  return true;
}

Triangle trusted_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2) {
  Triangle t;
  static_cast<PlanarPatch&>(t) = make_patch(v0, v1, v2, false, nullptr, nullptr);
  return t;
}

Vec3d unit_normal_of(const Vec3d& n) { return unit(n); }

Parallelogram make_parallelogram(const Vec3d& origin, const Vec3d& u, const Vec3d& v, const std::string& field) {
  require_finite(origin, field + ".origin");
  require_finite(u, field + ".u");
  require_finite(v, field + ".v");
  Parallelogram p;
  const std::string u_field = field + ".u";
  static_cast<PlanarPatch&>(p) = make_patch(origin, u, v, true, &u_field, "u and v are parallel (zero area)");
  return p;
}

}  // namespace raycert
