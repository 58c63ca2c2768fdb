/* A deliberately naive plug-in (src/raycert/plugin.h): the textbook formulas in single
 * precision with a fixed epsilon, the way a quick renderer might write them. `raycert fuzz
 * --plugin` catches it: false hits and misses near edges and tangents, and t far from the
 * exact root on far-away and near-parallel rays.
 *   plane     t = −(n·P0 + d)/(n·p1), rejected when |n·p1| < 1e-6
 *   triangle  Möller–Trumbore with |det| < 1e-6 as parallel, u, v in [0, 1]
 *   sphere    the algebraic quadratic, the smaller root first
 * Other shapes and transformed objects are not supported. */
#include <math.h>

#include "raycert/plugin.h"

int raycert_plugin_abi(void) { return RAYCERT_PLUGIN_ABI; }
const char* raycert_plugin_name(void) { return "naive"; }

int raycert_plugin_supports(const raycert_shape* s) {
  if (s->transform) return 0;
  return s->type == RAYCERT_PLANE || s->type == RAYCERT_TRIANGLE || s->type == RAYCERT_SPHERE;
}

static int accept(float t, const raycert_ray* r, raycert_hit* h) {
  if (!(t >= (float)r->tmin && t <= (float)r->tmax)) return 0;
  h->t = t;
  for (int i = 0; i < 3; ++i) h->point[i] = (float)r->origin[i] + t * (float)r->dir[i];
  h->has = RAYCERT_HAS_T | RAYCERT_HAS_POINT;
  return 1;
}

int raycert_plugin_intersect(const raycert_shape* s, const raycert_ray* r, raycert_hit* h) {
  const double* p = s->params;
  float o[3], d[3];
  for (int i = 0; i < 3; ++i) o[i] = (float)r->origin[i], d[i] = (float)r->dir[i];
  if (s->type == RAYCERT_PLANE) {
    const float den = (float)p[0] * d[0] + (float)p[1] * d[1] + (float)p[2] * d[2];
    if (fabsf(den) < 1e-6f) return 0;
    const float num = (float)p[0] * o[0] + (float)p[1] * o[1] + (float)p[2] * o[2] + (float)p[3];
    return accept(-num / den, r, h);
  }
  if (s->type == RAYCERT_TRIANGLE) {
    float e1[3], e2[3], pv[3], tv[3], qv[3];
    for (int i = 0; i < 3; ++i) e1[i] = (float)(p[3 + i] - p[i]), e2[i] = (float)(p[6 + i] - p[i]);
    pv[0] = d[1] * e2[2] - d[2] * e2[1];
    pv[1] = d[2] * e2[0] - d[0] * e2[2];
    pv[2] = d[0] * e2[1] - d[1] * e2[0];
    const float det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
    if (fabsf(det) < 1e-6f) return 0;
    const float inv = 1.0f / det;
    for (int i = 0; i < 3; ++i) tv[i] = o[i] - (float)p[i];
    const float u = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) * inv;
    if (u < 0.0f || u > 1.0f) return 0;
    qv[0] = tv[1] * e1[2] - tv[2] * e1[1];
    qv[1] = tv[2] * e1[0] - tv[0] * e1[2];
    qv[2] = tv[0] * e1[1] - tv[1] * e1[0];
    const float v = (d[0] * qv[0] + d[1] * qv[1] + d[2] * qv[2]) * inv;
    if (v < 0.0f || u + v > 1.0f) return 0;
    return accept((e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) * inv, r, h);
  }
  if (s->type == RAYCERT_SPHERE) {
    float f[3];
    for (int i = 0; i < 3; ++i) f[i] = o[i] - (float)p[i];
    const float a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const float b = 2 * (f[0] * d[0] + f[1] * d[1] + f[2] * d[2]);
    const float c = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - (float)(p[3] * p[3]);
    const float disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    const float sq = sqrtf(disc);
    if (accept((-b - sq) / (2 * a), r, h)) return 1;
    return accept((-b + sq) / (2 * a), r, h);
  }
  return -1;
}
