#include "raycert/scene/transform.h"

#include <cmath>
#include <optional>

#include "raycert/core/fp_constants.h"
#include "raycert/core/dd.h"
#include "raycert/core/error.h"
#include "raycert/core/expansion.h"

namespace raycert {
namespace {

// Exact sign of the 3×3 determinant of doubles: the six triple products, each an exact
// expansion of four doubles (two_prod of a two_prod), summed exactly.
// Empty optional when a product leaves the range where TwoProduct is exact.
std::optional<int> exact_sign_det3(const Transform& t) {
  double terms[24];
  int n = 0;
  bool in_range = true;
  // TwoProduct of non-zero doubles is exact only away from overflow and underflow
  auto exact = [](double p) { return fp::two_product_exact(p); };
  auto add = [&](double x, double y, double z, double s) {
    const DD p = two_prod(x, y);
    const DD a = two_prod(p.hi, z), b = two_prod(p.lo, z);
    if (x != 0 && y != 0 && z != 0 && (!exact(p.hi) || !exact(a.hi) || (p.lo != 0 && !exact(b.hi)))) in_range = false;
    terms[n++] = s * a.hi;
    terms[n++] = s * a.lo;
    terms[n++] = s * b.hi;
    terms[n++] = s * b.lo;
  };
  add(t.a(0, 0), t.a(1, 1), t.a(2, 2), 1);
  add(t.a(0, 1), t.a(1, 2), t.a(2, 0), 1);
  add(t.a(0, 2), t.a(1, 0), t.a(2, 1), 1);
  add(t.a(0, 2), t.a(1, 1), t.a(2, 0), -1);
  add(t.a(0, 0), t.a(1, 2), t.a(2, 1), -1);
  add(t.a(0, 1), t.a(1, 0), t.a(2, 2), -1);
  if (!in_range) return std::nullopt;
  return exact_sign_of_sum(terms, terms + n);
}

}  // namespace

Transform compose(const Transform& outer, const Transform& inner) {
  std::array<double, 16> m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      CompensatedDot d;
      for (int k = 0; k < 4; ++k) d.add(outer.a(i, k), inner.a(k, j));
      m[std::size_t(4 * i + j)] = d.value();
    }
  return make_transform(m, "transform");
}

Transform make_transform(const std::array<double, 16>& m, const std::string& field) {
  Transform t;
  t.m = m;
  for (std::size_t k = 0; k < 16; ++k)
    if (!std::isfinite(m[k])) throw InputError(field + "[" + std::to_string(k) + "]", "not finite");
  for (std::size_t k = 12; k < 16; ++k)
    if (m[k] != (k == 15 ? 1.0 : 0.0))
      throw InputError(field + "[" + std::to_string(k) + "]",
                       "the last row of an affine transform must be 0 0 0 1");
  const auto sd = exact_sign_det3(t);
  if (!sd)
    throw InputError(field, "products of the matrix entries overflow or underflow (entries beyond about 2^330 "
                            "or below 2^-320 in one product are not supported)");
  if (*sd == 0) throw InputError(field, "singular matrix (its 3×3 part has determinant 0)");
  // M⁻¹ = adj(A)/det(A) for the 3×3 part A; translation −M⁻¹·b. Cofactors in long double.
  using L = long double;
  L c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[i][j] = L(t.a(i1, j1)) * t.a(i2, j2) - L(t.a(i1, j2)) * t.a(i2, j1);
    }
  const L det = L(t.a(0, 0)) * c[0][0] + L(t.a(0, 1)) * c[0][1] + L(t.a(0, 2)) * c[0][2];
  L inv[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inv[i][j] = c[j][i] / det;  // adj = Cᵀ
  for (int i = 0; i < 3; ++i) {
    L tr = 0;
    for (int j = 0; j < 3; ++j) {
      t.inv[std::size_t(4 * i + j)] = double(inv[i][j]);
      tr -= inv[i][j] * t.a(j, 3);
    }
    t.inv[std::size_t(4 * i + 3)] = double(tr);
  }
  if (!std::isfinite(t.inv[0] + t.inv[5] + t.inv[10]))
    throw InputError(field, "the inverse is not representable in doubles");
  // the same in double-double with bounds: cofactors, determinant, adj/det, −M⁻¹·b
  using B = Bounded;
  B cb[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      cb[i][j] = B::exact(t.a(i1, j1)) * B::exact(t.a(i2, j2)) - B::exact(t.a(i1, j2)) * B::exact(t.a(i2, j1));
    }
  const B detb = B::exact(t.a(0, 0)) * cb[0][0] + B::exact(t.a(0, 1)) * cb[0][1] + B::exact(t.a(0, 2)) * cb[0][2];
  for (int i = 0; i < 3; ++i) {
    B tr = B::exact(0.0);
    for (int j = 0; j < 3; ++j) {
      const B v = cb[j][i] / detb;
      t.inv_b[std::size_t(4 * i + j)] = v;
      tr = tr - v * t.a(j, 3);
    }
    t.inv_b[std::size_t(4 * i + 3)] = tr;
  }
  return t;
}

certified::BRay to_object_bounded(const Transform& t, const Ray& r) {
  certified::BRay o;
  o.tmin = r.tmin;
  o.tmax = r.tmax;
  for (int i = 0; i < 3; ++i) {
    const auto& m = t.inv_b;
    const std::size_t k = std::size_t(4 * i);
    o.o[i] = m[k] * r.origin.x + m[k + 1] * r.origin.y + m[k + 2] * r.origin.z + m[k + 3];
    o.d[i] = m[k] * r.dir.x + m[k + 1] * r.dir.y + m[k + 2] * r.dir.z;
  }
  return o;
}

Ray to_object(const Transform& t, const Ray& r) { return map_ray(t.inv, r); }

Vec3d normal_to_world(const Transform& t, const Vec3d& n) {
  Vec3d w;
  for (int i = 0; i < 3; ++i) w[i] = t.ai(0, i) * n.x + t.ai(1, i) * n.y + t.ai(2, i) * n.z;  // (M⁻¹)ᵀ n
  const double len = std::sqrt(dot(w, w));
  return (1 / len) * w;
}

Vec3d normal_to_world(const Transform& t, const Vec3d& n, NormalMap map) {
  if (map == NormalMap::inverse_transpose) return normal_to_world(t, n);
  // nu = e_k × n for the axis e_k of n's smallest component, nv = n × nu: then
  // nu × nv = |nu|²·n, along n
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) < std::abs(n[k])) k = i;
  Vec3d axis{0, 0, 0};
  axis[k] = 1;
  const Vec3d nu = cross(axis, n), nv = cross(n, nu);  // nu × nv = |nu|²·n, along n
  const auto map_vector = [&](const Vec3d& v) {
    Vec3d w;
    for (int i = 0; i < 3; ++i) w[i] = t.a(i, 0) * v.x + t.a(i, 1) * v.y + t.a(i, 2) * v.z;
    return w;
  };
  Vec3d w = cross(map_vector(nu), map_vector(nv));
  // det M's sign: exact where TwoProduct is (make_transform refused 0), else in double
  const auto sign = exact_sign_det3(t);
  const auto det = [&] {
    return t.a(0, 0) * (t.a(1, 1) * t.a(2, 2) - t.a(1, 2) * t.a(2, 1)) -
           t.a(0, 1) * (t.a(1, 0) * t.a(2, 2) - t.a(1, 2) * t.a(2, 0)) +
           t.a(0, 2) * (t.a(1, 0) * t.a(2, 1) - t.a(1, 1) * t.a(2, 0));
  };
  if (sign ? *sign < 0 : det() < 0) w = -w;
  const double len = std::sqrt(dot(w, w));
  return (1 / len) * w;
}

}  // namespace raycert
