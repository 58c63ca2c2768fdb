#!/usr/bin/env python3
"""Validate a NumPy ray-sphere intersector with raycert.

The intersector is the textbook one (the quadratic a t^2 + 2 b t + c = 0 with
a = d.d, b = d.(o - C), c = |o - C|^2 - r^2, t = (-b - sqrt(b^2 - a c)) / a), run in
float64 and in float32 on rays that hit, miss and graze a sphere. raycert judges every
ray against the exact answer and prints the verdicts; --check also confirms, from the
exact tier, that the rays judged misclassified are the ones the formula got wrong.

  PYTHONPATH=build/release/python python3 examples/python_validate/numpy_sphere.py
"""
import argparse
import json
import os
import sys
import tempfile

import numpy as np

import raycert


def textbook_sphere(o, d, center, radius):
    """First hit t >= 0 of each ray, or NaN: every operation in the arrays' dtype."""
    oc = o - center
    a = np.einsum("ij,ij->i", d, d)
    b = np.einsum("ij,ij->i", d, oc)
    c = np.einsum("ij,ij->i", oc, oc) - radius * radius
    disc = b * b - a * c
    with np.errstate(invalid="ignore"):
        s = np.sqrt(disc)
        t0, t1 = (-b - s) / a, (-b + s) / a
    t = np.where(t0 >= 0, t0, t1)
    hit = (disc >= 0) & (t >= 0)
    return hit, np.where(hit, t, np.nan)


def rays(n, center, radius, rng):
    """A third aimed at the sphere, a third passing beside it, a third grazing its silhouette
    (passing the centre at 1 ± 10^-6 radii)."""
    o = center + rng.normal(size=(n, 3)) * 4 * radius
    o += np.sign(o - center) * 2 * radius  # start outside
    to_c = center - o
    dist = np.linalg.norm(to_c, axis=1, keepdims=True)
    u = to_c / dist
    side = np.cross(u, rng.normal(size=(n, 3)))
    side /= np.linalg.norm(side, axis=1, keepdims=True)
    kind = np.arange(n) % 3
    # how far from the centre the ray passes, in radii: inside, outside, or at the silhouette
    off = np.where(kind == 0, rng.uniform(0, 0.9, n), np.where(kind == 1, rng.uniform(1.1, 3, n),
                                                              1 + rng.uniform(-1, 1, n) * 1e-6))
    sin_a = (off * radius / dist[:, 0])[:, None]  # the angle between the ray and the centre line
    return o, u * np.sqrt(1 - sin_a * sin_a) + side * sin_a

def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rays", type=int, default=30000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--check", action="store_true", help="confirm the verdicts from the exact tier (exit 1 if not)")
    args = ap.parse_args()
    center, radius = np.array([0.3, -1.7, 2.9]), 1.3
    work = tempfile.mkdtemp()
    path = os.path.join(work, "sphere.json")
    with open(path, "w") as f:
        json.dump({"raycert_scene": 1, "objects": [{"id": "ball", "type": "sphere", "center": list(center),
                                                       "radius": radius}]}, f)
    scene = raycert.load_scene(path)
    rng = np.random.default_rng(args.seed)
    o, d = rays(args.rays, center, radius, rng)
    names = np.array(raycert.verdict_names)
    failures = 0
    for dtype, precision in ((np.float64, "float64"), (np.float32, "float32")):
        oo, dd = o.astype(dtype), d.astype(dtype)
        hit, t = textbook_sphere(oo, dd, center.astype(dtype), dtype(radius))
        v = raycert.validate(scene, oo, dd, hit, t, precision=precision)
        s = v["summary"]
        print(f"\n{precision}: {s['rays']} rays, {s['disagreements']} not in agreement "
              f"(exact answers for the inputs rounded to {precision}: against='seen')")
        print("| verdict | rays |\n|---|---:|")
        for k in raycert.verdict_names:
            if s[k]:
                print(f"| {k} | {s[k]} |")
        u = v["t_ulp"][~np.isnan(v["t_ulp"])]
        print(f"t: {len(u)} hits judged, ulp p50 {np.percentile(u, 50):g}, p99 {np.percentile(u, 99):g}, max {u.max():g}")
        if args.check:
            # the formula's hit/miss against the exact tier's, on the same (rounded) inputs
            seen = raycert.load_scene(path, precision=precision)
            e = raycert.trace(seen, oo.astype(np.float64), dd.astype(np.float64), tier="exact")
            wrong = hit != e["hit"]
            judged = np.isin(names[v["verdict"]], ["false_hit", "false_miss", "degenerate_differs"])
            if not np.array_equal(wrong, judged & wrong) or not np.array_equal(judged, wrong):
                print(f"CHECK FAILED: {wrong.sum()} misclassified by the formula, {judged.sum()} judged so")
                failures += 1
            if len(v["verdict"]) != len(o):
                print("CHECK FAILED: not one verdict per ray")
                failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
