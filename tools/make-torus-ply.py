#!/usr/bin/env python3
"""Writes a torus as an indexed binary little-endian PLY (float x y z, uchar/int
face lists), for the large-mesh benchmark (README, "CAD-sized meshes").

  tools/make-torus-ply.py OUT.ply [--major N] [--minor M]

The default, 2000 x 8 x 160, is the 5.12M-triangle faceted torus of the
benchmark: 2.56M vertices on an octagonal tube (8 flat facets, each cut into
160 strips, so triangles are near-isotropic: about 0.003 x 0.002 units), whose
8 facet lines at 45 degrees are creases (above the default 40-degree
threshold) and everything else smooth. `--major 320000 --subdiv 1` gives the
same counts as slivers (0.27 x 0.00003 units, every edge along the tube a
crease): a worst case for rasterisers and line counts.
`--major 1600 --minor 1600 --subdiv 1` is a smooth torus with the same counts.
Deterministic: the same arguments give the same bytes.
"""
import argparse
import math
import struct
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--major", type=int, default=2000)
    ap.add_argument("--minor", type=int, default=8, help="facets of the tube's polygon")
    ap.add_argument("--subdiv", type=int, default=160, help="strips each facet is cut into")
    ap.add_argument("--major-radius", type=float, default=1.0)
    ap.add_argument("--minor-radius", type=float, default=0.35)
    a = ap.parse_args()
    if a.major < 3 or a.minor < 3 or a.subdiv < 1:
        sys.exit("major and minor must be at least 3, subdiv at least 1")
    corners = [(a.major_radius + a.minor_radius * math.cos(2.0 * math.pi * j / a.minor),
                a.minor_radius * math.sin(2.0 * math.pi * j / a.minor)) for j in range(a.minor)]
    ring = []  # points along the polygon's sides: the facets stay flat
    for j in range(a.minor):
        (r0, z0), (r1, z1) = corners[j], corners[(j + 1) % a.minor]
        for k in range(a.subdiv):
            t = k / a.subdiv
            ring.append((r0 + t * (r1 - r0), z0 + t * (z1 - z0)))
    n, m = a.major, len(ring)
    with open(a.out, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\ncomment gooch tools/make-torus-ply.py --major %d --minor %d --subdiv %d\n"
                 "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (a.major, a.minor, a.subdiv, n * m, 2 * n * m)).encode())
        pack3 = struct.Struct("<3f").pack
        buf = []
        for i in range(n):
            theta = 2.0 * math.pi * i / n
            c, s = math.cos(theta), math.sin(theta)
            for r, z in ring:
                buf.append(pack3(r * c, r * s, z))
            if len(buf) > 65536:
                f.write(b"".join(buf))
                buf = []
        f.write(b"".join(buf))
        buf = []
        face = struct.Struct("<B3i").pack
        for i in range(n):
            i1 = (i + 1) % n
            for j in range(m):
                j1 = (j + 1) % m
                a0, b0, c0, d0 = i * m + j, i1 * m + j, i1 * m + j1, i * m + j1
                # counter-clockwise seen from outside
                buf.append(face(3, a0, b0, c0))
                buf.append(face(3, a0, c0, d0))
            if len(buf) > 65536:
                f.write(b"".join(buf))
                buf = []
        f.write(b"".join(buf))


if __name__ == "__main__":
    main()
