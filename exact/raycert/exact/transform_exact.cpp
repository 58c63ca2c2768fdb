// Exact inverse of an affine transform in rationals (GMP), and the exact mapping of rays
// and normals. No CGAL here: gmpxx is enough.

#include "raycert/exact/exact.h"
#include "raycert/exact/algebraic.h"
#include "raycert/exact/rounding.h"

namespace raycert::exact {

ExactInverse exact_inverse(const Transform& t) {
  mpq_class a[3][3], b[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[i][j] = t.a(i, j);
    b[i] = t.a(i, 3);
  }
  // cofactors C[i][j]; adj(A) = Cᵀ; A⁻¹ = Cᵀ/det; (A⁻¹)ᵀ = C/det
  mpq_class c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
    }
  const mpq_class det = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2];
  ExactInverse e;
  for (int i = 0; i < 3; ++i) {
    mpq_class tr = 0;
    for (int j = 0; j < 3; ++j) {
      const mpq_class v = c[j][i] / det;
      e.inv[std::size_t(4 * i + j)] = v;
      e.normal[std::size_t(3 * i + j)] = c[i][j] / det;
      tr -= v * b[j];
    }
    e.inv[std::size_t(4 * i + 3)] = tr;
  }
  return e;
}

ExactRay to_object(const ExactInverse& t, const Ray& world) {
  ExactRay r;
  const mpq_class o[3] = {world.origin.x, world.origin.y, world.origin.z};
  const mpq_class d[3] = {world.dir.x, world.dir.y, world.dir.z};
  for (std::size_t i = 0; i < 3; ++i) {
    r.origin[i] = t.inv[4 * i + 3];
    r.dir[i] = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      r.origin[i] += t.inv[4 * i + j] * o[j];
      r.dir[i] += t.inv[4 * i + j] * d[j];
    }
  }
  r.tmin = world.tmin;
  if (!std::isinf(world.tmax)) r.tmax = mpq_class(world.tmax);
  // world axis e_j in object space: column j of A⁻¹
  std::array<std::array<mpq_class, 3>, 3> axes;
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 3; ++i) axes[j][i] = t.inv[4 * i + j];
  r.world_axes = std::move(axes);
  return r;
}

std::array<mpq_class, 3> normal_to_world(const ExactInverse& t, const std::array<mpq_class, 3>& n) {
  std::array<mpq_class, 3> w;
  for (std::size_t i = 0; i < 3; ++i) w[i] = t.normal[3 * i] * n[0] + t.normal[3 * i + 1] * n[1] + t.normal[3 * i + 2] * n[2];
  return w;
}

Vec3d point_on(const Ray& r, const mpq_class& t) {
  Vec3d p;
  for (int i = 0; i < 3; ++i) p[i] = nearest_double(mpq_class(r.origin[i]) + t * mpq_class(r.dir[i]));
  return p;
}

std::array<QuadNum, 3> normal_to_world(const ExactInverse& t, const std::array<QuadNum, 3>& n) {
  // polynomials in one algebraic root (or rationals): (M⁻¹)ᵀ acts on the coefficients
  std::shared_ptr<const RealRoot> root;
  for (const QuadNum& c : n)
    if (c.root) root = c.root;
  if (root) {
    std::array<QuadNum, 3> w;
    for (std::size_t i = 0; i < 3; ++i) {
      QPoly g;
      for (std::size_t j = 0; j < 3; ++j)
        g = add(g, scale(n[j].root ? n[j].c : QPoly{n[j].p}, t.normal[3 * i + j]));
      w[i] = on_root(root, std::move(g));
    }
    return w;
  }
  // the components share one radicand d (or are rational): (M⁻¹)ᵀ acts on p and q apart
  mpq_class d = 0;
  for (const QuadNum& c : n)
    if (!c.is_rational()) d = c.d;
  std::array<QuadNum, 3> w;
  for (std::size_t i = 0; i < 3; ++i) {
    w[i].d = d;
    for (std::size_t j = 0; j < 3; ++j) {
      w[i].p += t.normal[3 * i + j] * n[j].p;
      if (!n[j].is_rational()) w[i].q += t.normal[3 * i + j] * n[j].q;
    }
  }
  return w;
}

Vec3d point_on(const Ray& r, const QuadNum& t) {
  if (t.is_rational()) return point_on(r, t.p);
  Vec3d p;
  for (int i = 0; i < 3; ++i) p[i] = nearest_double(affine(mpq_class(r.origin[i]), mpq_class(r.dir[i]), t));
  return p;
}

Crossings single_event(std::optional<ExactHit> e, std::vector<QuadNum>* ts,
                       std::vector<std::array<QuadNum, 3>>* normals) {
  Crossings x;
  if (!e) return x;
  x.events.push_back({e->hit, e->hit.degenerate ? EventKind::touch : EventKind::cross, -1});
  if (ts) ts->push_back(std::move(e->t));
  if (normals) normals->push_back(std::move(e->normal_exact));
  return x;
}

// intersect.h: the exact tier in doubles
#define RAYCERT_EXACT_IN_DOUBLES(S)                                                       \
  std::optional<Hit> intersect(const S& s, const Ray& r, Query q, long* prim) {           \
    auto e = intersect_exact(s, r, q, prim);                                              \
    if (!e) return std::nullopt;                                                          \
    return e->hit;                                                                        \
  }                                                                                       \
  Crossings crossings(const S& s, const Ray& r, Query q) { return crossings(s, exact_ray(r), q); }
RAYCERT_FOR_EACH_SHAPE(RAYCERT_EXACT_IN_DOUBLES)
#undef RAYCERT_EXACT_IN_DOUBLES

}  // namespace raycert::exact
