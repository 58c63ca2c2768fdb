/* The raycert plug-in ABI, version 1: how `raycert fuzz --plugin lib.so` judges a user's
 * own intersector against the exact tier, ray by ray, like our tiers.
 *
 * C only (no C++ types cross it). A plug-in is a shared library exporting:
 *
 *   int raycert_plugin_abi(void);
 *       returns RAYCERT_PLUGIN_ABI (the command refuses any other value)
 *   const char* raycert_plugin_name(void);
 *       a short name for reports, e.g. "naive"
 *   int raycert_plugin_supports(const raycert_shape* shape);
 *       1 if the plug-in intersects this shape (with its transform), else 0; the fuzzer
 *       sends it only the families whose shapes it supports
 *   int raycert_plugin_intersect(const raycert_shape* shape, const raycert_ray* ray,
 *                                raycert_hit* hit);
 *       the first hit at or after tmin, up to tmax: returns 1 and fills hit->t (and what
 *       else it computes, with the RAYCERT_HAS_* bits in hit->has), or 0 for a miss; a
 *       negative value is an error (counted in the class `error`)
 *
 * Conventions are the library's (docs/guarantees.md): closed shapes, t in world units of
 * the unnormalised direction, solids hit from inside at the exit, normals not flipped.
 * The functions must be thread-safe (the fuzzer calls them from several threads).
 */
#ifndef RAYCERT_PLUGIN_H
#define RAYCERT_PLUGIN_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RAYCERT_PLUGIN_ABI 1

enum raycert_shape_type {
  RAYCERT_PLANE = 1,        /* params: nx ny nz d  (n·X + d = 0) */
  RAYCERT_TRIANGLE,         /* v0 v1 v2 (9) */
  RAYCERT_PARALLELOGRAM,    /* origin u v (9): origin + a·u + b·v, a, b ∈ [0, 1] */
  RAYCERT_POLYGON,          /* x y z per vertex (3M) */
  RAYCERT_PARALLEL_PLANES,  /* nx ny nz d0 d1 …  (n·X + d_k = 0) */
  RAYCERT_CONVEX_POLYHEDRON,/* a b c d per plane (4K): the solid a·x + b·y + c·z + d ≤ 0 */
  RAYCERT_BOX,              /* min (3) max (3) */
  RAYCERT_MESH,             /* 9 per triangle: its three vertices */
  RAYCERT_QUADRIC,          /* the 16 entries of the symmetric Q, row-major (x·Q·xᵀ = 0) */
  RAYCERT_SPHERE,           /* cx cy cz radius */
  RAYCERT_CYLINDER,         /* zmin zmax (±inf: uncapped), the unit solid x² + y² ≤ 1 */
  RAYCERT_CONE,             /* zmin zmax, the unit double cone x² + y² ≤ z² */
  RAYCERT_TORUS,            /* major minor, about z, centred at the origin */
  RAYCERT_ALGEBRAIC,        /* i j k a per term: Σ a·x^i·y^j·z^k = 0 */
  RAYCERT_SURFACE_OF_REVOLUTION, /* r z per Bézier control point (3n + 1), about z */
  RAYCERT_IMPLICIT              /* min x y z, max x y z, step; the formula is in `json` ("expr", "params") */
};

typedef struct raycert_shape {
  int type;                /* enum raycert_shape_type */
  const char* type_name;   /* as in scene files: "sphere", … */
  const double* params;    /* per type, above */
  size_t n_params;
  const double* transform; /* 16 numbers, row-major, object → world; NULL: the identity */
  const char* json;        /* the whole object as a scene file writes it */
} raycert_shape;

typedef struct raycert_ray {
  double origin[3], dir[3];
  double tmin, tmax;
} raycert_ray;

#define RAYCERT_HAS_T 1u
#define RAYCERT_HAS_POINT 2u
#define RAYCERT_HAS_NORMAL 4u
#define RAYCERT_HAS_UV 8u

typedef struct raycert_hit {
  double t;
  double point[3];
  double normal[3];
  double u, v;
  unsigned has; /* RAYCERT_HAS_* bits */
} raycert_hit;

typedef int (*raycert_plugin_abi_fn)(void);
typedef const char* (*raycert_plugin_name_fn)(void);
typedef int (*raycert_plugin_supports_fn)(const raycert_shape*);
typedef int (*raycert_plugin_intersect_fn)(const raycert_shape*, const raycert_ray*, raycert_hit*);

#ifdef __cplusplus
}
#endif

#endif
