#!/usr/bin/env python3
"""Converts a triangle OBJ (v and f lines; texture and normal indices dropped)
to a binary little-endian PLY (float x y z, uchar/int face lists), the form
large scans and CAD exports are usually shared in. Each coordinate is rounded
once, from its decimal text to the nearest float. Polygons are refused (a PLY
of them would go through assimp, not gooch's PLY reader).

  tools/obj-to-ply.py IN.obj OUT.ply
"""
import struct
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    vertices, faces = [], []
    with open(sys.argv[1]) as f:
        for number, line in enumerate(f, 1):
            words = line.split()
            if not words:
                continue
            if words[0] == "v":
                vertices.append(tuple(float(w) for w in words[1:4]))
            elif words[0] == "f":
                if len(words) != 4:
                    sys.exit("%s:%d: a face of %d corners; only triangles" % (sys.argv[1], number, len(words) - 1))
                idx = []
                for w in words[1:]:
                    i = int(w.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(vertices) + i)
                faces.append(idx)
    with open(sys.argv[2], "wb") as out:
        out.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                   "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                   % (len(vertices), len(faces))).encode())
        out.write(b"".join(struct.pack("<3f", *v) for v in vertices))
        out.write(b"".join(struct.pack("<B3i", 3, *f) for f in faces))


if __name__ == "__main__":
    main()
