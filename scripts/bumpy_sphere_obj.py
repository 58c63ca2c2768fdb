#!/usr/bin/env python3
"""Writes a closed bumpy sphere as a Wavefront OBJ, for measuring memory on large meshes.

A latitude/longitude grid of `lat` rings and `lon` segments (2·lat·lon − 2·lon
triangles: the pole caps are fans), radius 1 + 0.05·sin(7θ)·cos(5φ); every coordinate
is written with repr (shortest round-trip decimal). With `compact`, as many exporters
write: 6 significant digits and the grid as quads (the reader fans each into two
triangles), about half the bytes for the same triangles.

  python3 scripts/bumpy_sphere_obj.py 500 1000 /tmp/bumpy.obj           # ~1M triangles, 53 MB
  python3 scripts/bumpy_sphere_obj.py 500 1000 /tmp/bumpy_q.obj compact  # the same, 30 MB
"""
import math
import sys


def main() -> None:
    lat, lon, path = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    compact = len(sys.argv) > 4 and sys.argv[4] == "compact"
    num = (lambda x: "%.6g" % x) if compact else repr
    with open(path, "w") as f:
        f.write("# bumpy sphere %d x %d\nv 0 0 1.05\n" % (lat, lon))
        for i in range(1, lat):
            th = math.pi * i / lat
            for j in range(lon):
                ph = 2 * math.pi * j / lon
                r = 1 + 0.05 * math.sin(7 * th) * math.cos(5 * ph)
                f.write("v %s %s %s\n" % (num(r * math.sin(th) * math.cos(ph)), num(r * math.sin(th) * math.sin(ph)),
                                          num(r * math.cos(th))))
        f.write("v 0 0 -1.05\n")
        south = 2 + (lat - 1) * lon  # OBJ indices start at 1

        def ring(i, j):  # vertex of ring i (1 … lat−1), segment j
            return 2 + (i - 1) * lon + j % lon

        for j in range(lon):
            f.write("f 1 %d %d\n" % (ring(1, j), ring(1, j + 1)))
        for i in range(1, lat - 1):
            for j in range(lon):
                a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
                if compact:
                    f.write("f %d %d %d %d\n" % (a, c, d, b))  # fanned into (a, c, d), (a, d, b)
                else:
                    f.write("f %d %d %d\nf %d %d %d\n" % (a, c, d, a, d, b))
        for j in range(lon):
            f.write("f %d %d %d\n" % (south, ring(lat - 1, j + 1), ring(lat - 1, j)))


if __name__ == "__main__":
    main()
