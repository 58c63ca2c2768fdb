#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer targets to fuzz/corpus/<target>/.

Each seed is a small hand-made input in the layout of decode_shapes.h and fuzz_input.h:
bytes for choices, doubles as 8 little-endian bytes. The shapes have exactly
representable coordinates so that the rays really pass through edges and vertices, are
really tangent or lie in a surface; a few use subnormal, huge or odd bit patterns.
Run from anywhere: python3 fuzz/targets/make_corpus.py (it replaces the seeds it writes
and leaves other files, e.g. saved findings, alone).
"""

import pathlib
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent / "corpus"
INF = float("inf")


def u8(b):
    return bytes([b & 0xFF])


def f64(x):
    return struct.pack("<d", x)


def vec(x, y, z):
    return f64(x) + f64(y) + f64(z)


def ray(o, d, tmin=None, tmax=None):
    """Control byte (bit 0: tmin given, bit 1: tmax given), origin, direction, bounds."""
    control = (1 if tmin is not None else 0) | (2 if tmax is not None else 0)
    out = u8(control) + vec(*o) + vec(*d)
    if tmin is not None:
        out += f64(tmin)
    if tmax is not None:
        out += f64(tmax)
    return out


def rays(*rs):
    return b"".join(ray(*r) for r in rs)


# --- shapes, in the layouts of decode_shapes.h ------------------------------------------

def plane(n, d, frame=None):
    out = u8(0) + vec(*n) + f64(d)
    if frame is None:
        return out + u8(0)
    return out + u8(1) + b"".join(vec(*p) for p in frame)


def triangle(v0, v1, v2):
    return u8(1) + vec(*v0) + vec(*v1) + vec(*v2)


def parallelogram(o, u, v):
    return u8(2) + vec(*o) + vec(*u) + vec(*v)


def polygon_raw(vs, exact=False):
    return u8(len(vs) - 3) + u8(0) + u8(1 if exact else 0) + b"".join(vec(*v) for v in vs)


def polygon_z(z, xys, exact=False):
    return u8(len(xys) - 3) + u8(1) + u8(1 if exact else 0) + f64(z) + b"".join(f64(x) + f64(y) for x, y in xys)


def polygon_tilted(a, b, c, xys, exact=False):
    return (u8(len(xys) - 3) + u8(2) + u8(1 if exact else 0) + f64(a) + f64(b) + f64(c)
            + b"".join(f64(x) + f64(y) for x, y in xys))


def parallel_planes(n, ds):
    return u8(0) + vec(*n) + u8(len(ds) - 1) + b"".join(f64(d) for d in ds)


def polyhedron(planes):
    return u8(1) + u8(len(planes) - 1) + b"".join(vec(a, b, c) + f64(d) for a, b, c, d in planes)


def box(lo, hi):
    return u8(2) + vec(*lo) + vec(*hi)


def mesh(vs, tris, grid):
    out = u8(len(vs) - 3) + u8(len(tris) - 1) + u8(1 if grid else 0)
    for v in vs:
        out += bytes(c & 0xFF for c in v) if grid else vec(*v)
    for t in tris:
        out += bytes(t)
    return out


def quadric(q):
    return u8(0) + b"".join(f64(x) for x in q)


def revolution(a, b, c):
    return u8(1) + f64(a) + f64(b) + f64(c)


def sphere(c, r, pole=None, equator=None):
    out = u8(2) + vec(*c) + f64(r)
    if pole is None:
        return out + u8(0)
    return out + u8(1) + vec(*pole) + vec(*equator)


def capped(kind, zmin=None, zmax=None):
    flags = (1 if zmin is not None else 0) | (2 if zmax is not None else 0)
    out = u8(3 if kind == "cylinder" else 4) + u8(flags)
    if zmin is not None:
        out += f64(zmin)
    if zmax is not None:
        out += f64(zmax)
    return out


def torus(a, b):
    return f64(a) + f64(b)


def algebraic(terms):
    """terms: (i, j, k, a), exponents 0..8."""
    out = u8(len(terms) - 1)
    for i, j, k, a in terms:
        out += u8(i) + u8(j) + u8(k) + f64(a)
    return out


def surface_of_revolution(points, grid=False):
    """points: 3n + 1 (r, z); grid: signed bytes /4."""
    n = (len(points) - 1) // 3
    out = u8(n - 1) + u8(1 if grid else 0)
    for r, z in points:
        out += (u8(int(r * 4)) + u8(int(z * 4))) if grid else (f64(r) + f64(z))
    return out


def transform(rows, raw_last_row=False):
    """rows: 3 rows of 4 (the last row 0 0 0 1 implied), or 4 rows with raw_last_row."""
    out = u8(1 if raw_last_row else 0)
    for r in rows:
        out += b"".join(f64(x) for x in r)
    return out


FAMILY = {"planar": 0, "polygon": 1, "polyhedral": 2, "mesh": 3, "quadric": 4}

# --- the seeds ------------------------------------------------------------------------

down = (0, 0, -1)
SUB = 2.0 ** -1070  # subnormal
SMALL = 2.0 ** -520  # its products are subnormal
TINY = 5e-324       # the smallest subnormal

ALGEBRAIC_TORUS = [(4, 0, 0, 1), (0, 4, 0, 1), (0, 0, 4, 1), (2, 2, 0, 2), (2, 0, 2, 2), (0, 2, 2, 2),
                   (2, 0, 0, -2 * 15.625), (0, 2, 0, -2 * 15.625), (0, 0, 2, -2 * 15.625 + 4 * 3.75 ** 2),
                   (0, 0, 0, 15.625 ** 2 - 4 * 3.75 ** 2 * 1.25 ** 2)]

seeds = {
    "torus": {
        "equators_top_axis": torus(3.75, 1.25) + rays(
            ((11, -2, 0), (-4, 3, 0)),        # tangent to the outer equator at (3, 4, 0)
            ((8.25, -1.5, 1.25), (-3, 2.25, 0)),  # along the top circle: a fourth-order contact
            ((9.5, -4, 0), (-4, 3, 0)),       # tangent to the inner equator from inside the tube
            ((2.5, 0, 10), down),             # vertically onto the inner equator
            ((0, 0, 10), down),               # down the axis, through the hole
            ((-10, 0, 0), (1, 0, 0)),         # through the centre: four events
            ((2.0 ** 50, 0, 0), (-1, 0, 0))),  # from 2^50 away
        "spindle": torus(1.25, 3.75) + rays(
            ((-10, 0, 0), (1, 0, 0)),
            ((0, 0, 10), down),
            ((0, 0, 0), (1, 1, 0))),          # from the lens, which is outside
        "tiny_huge_bad": torus(2.0 ** -13 * 3.75, 2.0 ** -13 * 1.25) + rays(
            ((-1, 0, 0), (1, 0, 0)),
            ((2.0 ** -13 * 2.5, 0, 1), down)),
    },
    "revolution": {
        "capsule_poles_silhouette": surface_of_revolution([(0, -1), (1.5, -1), (1.5, 1), (0, 1)]) + rays(
            ((0, 0, 5), down),                # through both poles
            ((-5, 1.125, 0), (1, 0, 0)),      # the silhouette at the widest circle
            ((-5, 0, 0), (1, 0, 0)),          # horizontally through the centre
            ((-3.65625, 0, -5.1875), (2.25, 0, 2.25))),  # along the meridian at s = 1/4
        "vase_cusp_rim": surface_of_revolution([(0, 0), (0.5, 0), (1, 0), (1, 0), (0.5, 1), (0.5, 2), (1, 3)]) + rays(
            ((1, 0, 5), down),                # the rim, then the cusp joint (a touch)
            ((2, 0, -1), (-0.5, 0, 0.5)),     # through the cusp edge
            ((-5, 0, 0), (1, 0, 0))),         # in the plane of the flat bottom
        "grid_can": surface_of_revolution([(1, 0), (1, 1), (1, 2), (1, 3)], grid=True) + rays(
            ((1, 0, 5), down),                # lies in the cylinder
            ((0, 0, 5), down)),
    },
    "algebraic": {
        "torus_written_out": algebraic(ALGEBRAIC_TORUS) + rays(
            ((11, -2, 0), (-4, 3, 0)),
            ((8.25, -1.5, 1.25), (-3, 2.25, 0)),
            ((0, 0, 10), down)),
        "monkey_saddle_line": algebraic([(3, 0, 0, 1), (1, 2, 0, -3), (0, 0, 1, -1)]) + rays(
            ((0, -2, 0), (0, 1, 0)),          # lies in the surface: degenerate
            ((0, -2, 2.0 ** -60), (0, 1, 0)),
            ((1, 1, 5), down)),
        "degree8_contact": algebraic([(8, 0, 0, 1), (0, 8, 0, 1), (0, 0, 8, 1), (0, 0, 0, -2)]) + rays(
            ((1, 1, -2), (0, 0, 1)),          # an eighth-order contact
            ((0, 0, 0), (1, 0.5, 0.25)),
            ((3, 3, 3), (-1, -1, -1))),
        "degree_too_high": algebraic([(8, 8, 8, 1)]) + rays(((0, 0, 5), down),),
    },
    "planar": {
        "triangle_inside_edge_vertex_miss": triangle((0, 0, 0), (4, 0, 0), (0, 4, 0)) + rays(
            ((1, 1, 4), (0, 0, -2)),        # inside, t = 2
            ((2, 0, 4), down),              # on edge v0-v1
            ((2, 2, 4), down),              # on the hypotenuse
            ((0, 0, 1), down),              # through vertex v0
            ((5, 5, 4), down),              # miss
            ((1, 1, 4), (0, 0, -2), 0, 1)), # hit beyond tmax
        "triangle_in_plane_and_behind": triangle((0, 0, 0), (4, 0, 0), (0, 4, 0)) + rays(
            ((-1, 1, 0), (1, 0, 0)),        # lies in the plane: degenerate
            ((1, 1, -4), down),             # triangle behind the origin
            ((1, 1, 4), (0, 0, -2), 2, 2),  # tmin = tmax = t
            ((1, 1, 4), (0, 0, -3))),       # t = 4/3 is not a double
        "parallelogram_corners": parallelogram((0, 0, 0), (2, 0, 0), (0, 3, 0)) + rays(
            ((2, 3, 1), down),              # far corner origin + u + v
            ((1, 1.5, 1), down),
            ((2, 1, 1), down),              # on edge origin+u … origin+u+v
            ((2.5, 1, 1), down),            # miss
            ((0, 0, 1), (1, 1, -1))),
        "plane_frame": plane((0, 0, 1), -1, ((0, 0, 1), (1, 0, 0), (0, 1, 0))) + rays(
            ((0, 0, 0), (0, 0, 1)),         # t = 1
            ((0, 0, 0), (1, 0, 0)),         # parallel: miss
            ((0, 0, 1), (1, 1, 0)),         # lies in the plane
            ((3, 3, 5), (0.1, 0.2, -0.3), -100, 100)),
        "plane_tilted": plane((1, 2, 3), 0.5) + rays(
            ((1, 1, 1), (-1, -1, -1)),
            ((1, 1, 1), (-2, 1, 0)),        # parallel to the plane
            ((1e10, -3e-5, 7), (-0.3, 0.7, 0.1))),
        "triangle_tiny": triangle((0, 0, 0), (SMALL, 0, 0), (0, SMALL, 0)) + rays(
            ((SMALL / 4, SMALL / 4, 1), down),
            ((TINY, 0, 1), down),           # the smallest subnormal
            ((SMALL / 2, SMALL / 2, SUB), (0, 0, -SUB)),
            ((SMALL, SMALL, 1), down)),
        "triangle_subnormal_rejected": triangle((0, 0, 0), (SUB, 0, 0), (0, SUB, 0)) + rays(
            ((SUB / 4, SUB / 4, 1), down),),
        "triangle_huge": triangle((1e300, 0, 0), (0, 1e300, 0), (0, 0, 1e300)) + rays(
            ((0, 0, 0), (1, 1, 1)),
            ((0, 0, 0), (1e-300, 1e-300, 1e-300)),
            ((-1e300, -1e300, -1e300), (1, 1, 1))),
    },
    "polygon": {
        "square_vertices_edges": polygon_z(0, [(0, 0), (2, 0), (2, 2), (0, 2)]) + rays(
            ((1, 1, 3), down),
            ((2, 2, 3), down),              # vertex
            ((2, 1, 3), down),              # edge
            ((3, 1, 3), down),              # miss
            ((-1, 1, 0), (1, 0, 0))),       # lies in the plane
        "star_concave": polygon_z(1, [(0, 4), (1, 1), (4, 0), (1, -1), (0, -4), (-1, -1), (-4, 0), (-1, 1)])
        + rays(
            ((1, 1, 5), down),              # reflex vertex
            ((2, 2, 5), down),              # in the notch: miss
            ((0.5, 0.5, 5), down),
            ((0, 4, 5), down),              # tip
            ((-5, 0, 1), (1, 0, 0))),       # in the plane, crossing the star
        "tilted_exact": polygon_tilted(0.5, 0.25, 1, [(0, 0), (4, 0), (4, 4), (2, 6), (0, 4)], exact=True) + rays(
            ((1, 1, 10), down),
            ((4, 4, 10), down),             # vertex
            ((2, 0, 10), (0, 0, -3)),       # edge, t = 3
            ((9, 9, 10), down)),
        "raw_skew_plane": polygon_raw([(0, 0, 0), (1, 0, 1), (1, 1, 1), (0, 1, 0)]) + rays(
            ((0.5, 0.5, 3), down),
            ((1, 1, 3), down),
            ((0, 0.5, -1), (1, 0, 1))),     # lies in the plane z = x
        "tilted_rounded": polygon_tilted(0.1, 0.3, -2, [(0, 0), (3, 0), (3, 1), (1, 1), (1, 3), (0, 3)]) + rays(
            ((0.5, 0.5, 5), down),
            ((1, 1, 5), down),
            ((2, 2, 5), down)),
        "nonplanar_rejected": polygon_raw([(0, 0, 0), (1, 0, 0), (1, 1, 1), (0, 1, 0)], exact=True) + rays(
            ((0.5, 0.5, 3), down),),
    },
    "polyhedral": {
        "box_faces_edges_corners": box((0, 0, 0), (1, 1, 1)) + rays(
            ((0.5, 0.5, 3), down),          # face
            ((1, 0.5, 3), down),            # edge
            ((1, 1, 3), down),              # corner
            ((0.5, 0.5, 0.5), (1, 2, 3)),   # from inside: the exit
            ((2, 2, 3), down),              # miss
            ((0, 0.5, -1), (0, 0, 1))),     # in the face plane x = 0
        "octahedron_vertices": polyhedron([(sx, sy, sz, -1) for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)])
        + rays(
            ((0, 0, 2), down),              # vertex
            ((0.5, 0, 2), down),            # edge
            ((0.25, 0.25, 2), down),        # face
            ((0, 0, 0), (1, 1, 1)),         # from the centre
            ((2, 0, 2), down)),             # miss
        "half_space": polyhedron([(0, 0, 1, 0)]) + rays(
            ((0, 0, 5), down),
            ((0, 0, -5), down),             # inside, going away: no exit
            ((0, 0, 0), (1, 0, 0))),        # in the boundary plane
        "parallel_planes": parallel_planes((0, 0, 1), [0, -1, -2, -0.5]) + rays(
            ((0, 0, 5), down),
            ((0, 0, 1), (1, 0, 0)),         # lies in plane 1
            ((0, 0, 1.5), down, 0, 0.25),
            ((3, 4, -7), (1e-20, 0, 1))),
        "box_tiny": box((0, 0, 0), (SMALL, SMALL, SMALL)) + rays(
            ((SMALL / 2, SMALL / 2, 1), down),
            ((SMALL, SMALL, 1), (0, 0, -SMALL)),
            ((TINY, TINY, TINY), (1, 1, 1))),
        "box_subnormal": box((0, 0, 0), (SUB, SUB, SUB)) + rays(
            ((SUB / 2, SUB / 2, 1), down),
            ((SUB, SUB, 1), down),
            ((TINY, TINY, TINY), (1, 1, 1))),
        "empty_polyhedron_rejected": polyhedron([(0, 0, 1, 1), (0, 0, -1, 1)]) + rays(((0, 0, 5), down),),
    },
    "mesh": {
        "square_shared_diagonal": mesh([(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)], [(0, 1, 2), (0, 2, 3)], True)
        + rays(
            ((2, 2, 3), down),              # on the shared edge
            ((0, 0, 3), down),              # shared vertex
            ((3, 1, 3), down),
            ((5, 5, 3), down),              # miss
            ((-1, 2, 0), (1, 0, 0))),       # lies in the plane
        "tetrahedron": mesh([(0, 0, 0), (4, 0, 0), (0, 4, 0), (0, 0, 4)],
                            [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)], True) + rays(
            ((1, 1, 10), down),
            ((0, 0, 10), down),             # along an edge of the mesh
            ((1, 1, 1), (1, 1, 1)),         # from inside through the slanted face
            ((-3, -3, -3), (1, 1, 1))),     # through the vertex at the origin
        "raw_fan": mesh([(0.1, 0.2, 0.3), (1.7, 0.2, 0.3), (1.7, 1.9, 0.3), (0.1, 1.9, 0.7), (0.9, 1.0, 2.5)],
                        [(0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)], False) + rays(
            ((0.9, 1.0, 5), down),          # the apex
            ((1.0, 1.0, 5), down),
            ((-1, -1, -1), (1, 1, 1))),
        "degenerate_rejected": mesh([(0, 0, 0), (1, 1, 1), (2, 2, 2)], [(0, 1, 2)], True) + rays(((0, 0, 5), down),),
    },
    "quadric": {
        "sphere_hit_tangent_inside": sphere((0, 0, 0), 1) + rays(
            ((0, 0, 5), down),              # t = 4
            ((1, 0, 5), down),              # tangent
            ((2, 0, 5), down),              # miss
            ((0, 0, 0), (1, 1, 1)),         # from the centre: the exit
            ((0, 0, 5), down, 0, 3)),       # tmax before the surface
        "sphere_frame": sphere((0.5, 0.25, 0), 2, (0, 1, 0), (0, 0, 3)) + rays(
            ((0.5, 0.25, 7), down),
            ((2.5, 0.25, 7), down),         # tangent
            ((0.5, 0.25, 0), (0, 1e-10, 1))),
        "ellipsoid_quadric": quadric([1, 0, 0, 0, 2, 0, 0, 3, 0, -1]) + rays(
            ((0, 0, 5), down),
            ((1, 0, 5), down),              # tangent at (1, 0, 0)
            ((0, 0, 0), (1, 0, 0))),
        "hyperboloid_revolution": revolution(-1, 0, -1) + rays(
            ((0, 0, 0), (1, 0, 0)),         # t = 1
            ((1, 0, 0), (0, 0, 1)),         # tangent line? touches at z = 0
            ((-5, 0, 5), (1, 0, -1))),
        "cylinder_rim_axis": capped("cylinder", -1, 1) + rays(
            ((0, 0, 5), down),              # along the axis onto the cap
            ((1, 0, 5), down),              # on the rim line
            ((-5, 1, 0), (1, 0, 0)),        # tangent to the side
            ((-5, 0, 1), (1, 0, 0)),        # in the cap's plane
            ((0, 0, 0), (1, 0, 0.5))),      # from inside
        "cone_apex_generator": capped("cone") + rays(
            ((0, 0, 5), down),              # through the apex along the axis
            ((-1, 0, -1), (1, 0, 1)),       # lies on the surface (a generator)
            ((5, 0, 0), (-1, 0, 0)),        # through the apex across
            ((0, 3, 1), (0, -1, 0))),
        "cone_one_nappe": capped("cone", 0, 2) + rays(
            ((0, 0, -5), (0, 0, 1)),
            ((2, 0, 5), down),              # rim
            ((0.5, 0, 5), down)),
        "cylinder_uncapped_huge": capped("cylinder") + rays(
            ((-1e300, 0.5, 0), (1, 0, 0)),
            ((0, 0, 0), (SUB, 1, 0))),
    },
    "transformed": {
        "triangle_scaled_moved": u8(FAMILY["planar"]) + triangle((0, 0, 0), (2, 0, 0), (0, 2, 0))
        + transform([(1, 0, 0, 10), (0, 0.5, 0, 10), (0, 0, 1, 12)]) + rays(
            ((10.5, 10.25, 20), down),
            ((12, 10, 20), down),           # vertex
            ((11, 10.5, 20), down)),        # hypotenuse
        "box_rotated": u8(FAMILY["polyhedral"]) + box((-1, -1, -1), (1, 1, 1))
        + transform([(0, -1, 0, 3), (1, 0, 0, 0), (0, 0, 1, 0)]) + rays(
            ((3, 0, 5), down),
            ((4, 1, 5), down),              # corner
            ((3, 0, 0), (1, 2, 3))),        # from inside
        "box_sheared": u8(FAMILY["polyhedral"]) + box((-1, -1, -1), (1, 1, 1))
        + transform([(2, 0.5, 0, -8), (0, 1, 0, 0), (0, 0, 3, 6)]) + rays(
            ((-8, 0, 20), down),
            ((-5.5, 1, 20), down)),         # an edge
        "sphere_to_ellipsoid": u8(FAMILY["quadric"]) + sphere((0, 0, 0), 1)
        + transform([(2, 0, 0, 0), (0, 3, 0, 0), (0, 0, 0.5, 1)]) + rays(
            ((0, 0, 5), down),
            ((2, 0, 5), down),              # tangent
            ((0, 3, -5), (0, 0, 1))),       # tangent
        "cylinder_sheared": u8(FAMILY["quadric"]) + capped("cylinder", 0, 1)
        + transform([(1, 0, 1, 0), (0, 1, 0, 0), (0, 0, 1, 0)]) + rays(
            ((0.5, 0, 5), down),
            ((2, 0, 5), down),              # the upper rim
            ((0, 0, 0.5), (1, 0, 0))),
        "mesh_mirrored": u8(FAMILY["mesh"])
        + mesh([(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)], [(0, 1, 2), (0, 2, 3)], True)
        + transform([(-1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 2)]) + rays(
            ((-2, 2, 5), down),
            ((0, 0, 5), down)),
        "polygon_raw_last_row": u8(FAMILY["polygon"]) + polygon_z(0, [(0, 0), (2, 0), (2, 2), (0, 2)])
        + transform([(1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)], raw_last_row=True) + rays(
            ((1, 5, 1), (0, -1, 0)),
            ((2, 5, 2), (0, -1, 0))),
        "singular_rejected": u8(FAMILY["planar"]) + triangle((0, 0, 0), (1, 0, 0), (0, 1, 0))
        + transform([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0)]) + rays(((0.25, 0.25, 1), down),),
    },
}

SMALL_SCENE = b"""{
  "raycert_scene": 1,
  "objects": [
    {"id": "floor", "type": "plane", "normal": [0, 0, 1], "d": 0,
     "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0]},
    {"id": "tri", "type": "triangle", "vertices": [[0, 0, 1], [4, 0, 1], [0, 4, 1]]},
    {"id": "quad", "type": "parallelogram", "origin": ["0x1p+1", 0, 2], "u": [1, 0, 0], "v": [0, 1, 0]}
  ]
}
"""

SOLIDS_SCENE = b"""{"raycert_scene": 1, "objects": [
 {"id": "b", "type": "box", "min": [-1, -1, -1], "max": [1, 1, 1],
  "transform": [[2, 0.5, 0, -8], [0, 1, 0, 0], [0, 0, 3, 6], [0, 0, 0, 1]]},
 {"id": "s", "type": "sphere", "center": [0, 0, 0], "radius": 1, "pole": [0, 1, 0], "equator": [1, 0, 0]},
 {"id": "c", "type": "cylinder", "zmin": -1, "zmax": "inf"},
 {"id": "k", "type": "cone", "zmin": 0, "zmax": 2, "transform": [1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
 {"id": "p", "type": "convex_polyhedron", "planes": [[1, 0, 0, -9], [-1, 0, 0, 5], [0, 1, 0, -2], [0, -1, 0, -2]]},
 {"id": "q", "type": "quadric", "q": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, -1]]},
 {"id": "r", "type": "revolution_quadric", "a": 2, "b": 0, "c": -4}
]}"""

SURFACES_SCENE = b"""{"raycert_scene": 1, "objects": [
 {"id": "L", "type": "polygon", "vertices": [[0, 0, 10], [4, 0, 10], [4, 1, 10], [1, 1, 10], [1, 3, 10], [0, 3, 10]],
  "planarity_tolerance": 0},
 {"id": "slabs", "type": "parallel_planes", "normal": [0, 0, 1], "d": [-20, -21, "-0x1.6p+4"]},
 {"id": "tetra", "type": "mesh", "vertices": [[20, 0, 0], [24, 0, 0], [20, 4, 0], [20, 0, 4]],
  "triangles": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]},
 {"id": "t2", "type": "triangle", "vertices": [[0, 0, 10], [4, 0, 10], [0, 4, 10]]}
]}"""

RAYS = b"""ray,ox,oy,oz,dx,dy,dz,tmin,tmax
a,1,1,5,0,0,-1,,
b,2.5,0.5,5,0,0,-1,0,inf
edge,2,2,5,0,0,-1,,
hex,0x1p-1,0x1.8p+0,50,0,0,-0x1p+0,-1,1e300
"""

ODD_RAYS = b"""\xef\xbb\xbfray,ox,oy,oz,dx,dy,dz,tmin,tmax\r
"q,1",1,1,5,0,0,-1,,\r
z,1,1,5,0,0,0,,\r
"""

seeds["scene"] = {
    "small_with_rays": SMALL_SCENE + b"\0" + RAYS,
    "solids_with_rays": SOLIDS_SCENE + b"\0" + RAYS,
    "surfaces_with_rays": SURFACES_SCENE + b"\0" + b"ray,ox,oy,oz,dx,dy,dz,tmin,tmax\n"
    b"in_L,0.5,0.5,50,0,0,-1,,\nreflex,1,1,50,0,0,-1,,\ntetra,21,1,9,0,0,-1,,\nslab,0,0,-30,0,0,1,,\n",
    "bom_crlf_quoted_zero_dir": SMALL_SCENE + b"\0" + ODD_RAYS,
    "duplicate_key": b'{"raycert_scene": 1, "objects": [{"id": "p", "type": "plane", "normal": [0, 0, 1], "d": 0, "d": 1}]}',
    "bad_vector": b'{"raycert_scene": 1, "objects": [{"id": "t", "type": "triangle", "vertices": [[0, 0], [1, 0, 0], [0, 1, 0]]}]}',
    "unsupported_and_nan": b'{"raycert_scene": 1, "objects": [{"id": "t", "type": "torus"}, '
    b'{"id": "s", "type": "sphere", "center": ["nan", 0, 0], "radius": 1}]}',
    "rays_only": RAYS + b"bad,1,2,3,abc,0,0,,\n",
    "truncated": SOLIDS_SCENE[:200],
}

# implicit_expr: formulas as text (params a = 1/2, c = 3/10)
seeds["implicit_expr"] = {
    "seed_example": b"(c - cos(a*x))*cos(z) + (y + a*sin(a*x))*sin(z) + cos(a*(x + z))",
    "gyroid": b"sin(x)*cos(y) + sin(y)*cos(z) + sin(z)*cos(x)",
    "sphere_polynomial": b"x^2 + y^2 + z^2 - 1",
    "torus_polynomial": b"(x^2 + y^2 + z^2 - 15.625)^2 - 56.25*(1.5625 - z^2)",
    "powers": b"-x^2 + 2^3^2*y^-2 + abs(z)^0.5 - x^(1/3)",
    "poles_and_domains": b"tan(x) - log(y) + sqrt(z) / (x - x) + exp(1e3*x)",
    "unclosed": b"sin(x + (y",
    "unknown_name": b"sinh(x) + q",
    "bad_number": b"1e999 + 0x1p3 + 1..2",
    "deep": b"(" * 300 + b"x" + b")" * 300,
    "binary": bytes(range(256)),
}


def main():
    for target, files in seeds.items():
        d = ROOT / target
        d.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (d / name).write_bytes(data)
        print(f"{target}: {len(files)} seeds in {d}")


if __name__ == "__main__":
    main()
