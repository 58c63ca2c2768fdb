// Traces one ray at one triangle in the robust tier (raycert::raycert) and in the exact
// and certified tiers (raycert::exact); exits 0 only if all agree on the hit at t = 2.
#include <raycert/exact/certified.h>
#include <raycert/exact/intersect.h>
#include <raycert/intersect/triangle.h>

#include <cstdio>

int main() {
  using namespace raycert;
  const Triangle tri = make_triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0});
  const Ray ray{{1, 1, 4}, {0, 0, -2}};
  const auto r = robust::intersect(tri, ray, Query{});
  const auto e = exact::intersect(tri, ray, Query{});
  certified::Stats st;
  const auto c = certified::intersect(tri, ray, Query{}, &st);
  std::printf("robust %g, exact %g, certified %g\n", r ? r->t : -1, e ? e->t : -1, c ? c->t : -1);
  return (r && e && c && r->t == 2 && e->t == 2 && c->t == 2) ? 0 : 1;
}
